#ifndef CGNP_TESTS_COMMON_NETWORK_BUILDER_H_
#define CGNP_TESTS_COMMON_NETWORK_BUILDER_H_

#include <memory>
#include <string>
#include <vector>

#include "cgnp/network_io.h"
#include "cgnp/trace.h"

namespace cgnp::testing {

// Builds a network from text format, as a file named "test.textproto" in CGNP_SOURCE_DIR.
inline std::unique_ptr<Network> NetworkFromText(const std::string& text) {
  return BuildNetwork(ParseNetworkText(text, "test.textproto"),
                      BuildContext{"test.textproto", "", CGNP_SOURCE_DIR, 0});
}

inline std::string SourcePath(const std::string& relative) {
  return std::string(CGNP_SOURCE_DIR) + "/" + relative;
}

struct TraceRow {
  TraceAction action;
  int layer, node, repeats_left;
  Ticks time_left;
};

// Keeps every trace row.
class RecordingTrace : public TraceSink {
 public:
  void Step(TraceAction action, int layer, int node, int repeats_left, Ticks time_left) override {
    rows.push_back({action, layer, node, repeats_left, time_left});
  }
  int Count(TraceAction action, int layer = 0) const {
    int n = 0;
    for (const auto& row : rows) n += row.action == action && (layer == 0 || row.layer == layer);
    return n;
  }
  std::vector<TraceRow> rows;
};

}  // namespace cgnp::testing

#endif  // CGNP_TESTS_COMMON_NETWORK_BUILDER_H_
