#ifndef CGNP_CGNP_TRACE_H_
#define CGNP_CGNP_TRACE_H_

#include <ostream>
#include <string_view>

#include "cgnp/time_cost.h"

namespace cgnp {

// The steps of an execution, as in the thesis's Tables 6.1-6.6.
enum class TraceAction { kBegin, kJudge, kProcess, kNewLayer, kTransition };

std::string_view TraceActionName(TraceAction action);

// Receives every step the executor takes. Steps are numbered from 1 in each execution of the
// top network; an execution starts at its Begin row. Layers are numbered from 1 at the top.
class TraceSink {
 public:
  virtual ~TraceSink() = default;
  // `node` is the node the row is about in `layer`; `repeats_left` its remaining count;
  // `time_left` the allowance left in that layer.
  virtual void Step(TraceAction action, int layer, int node, int repeats_left, Ticks time_left) = 0;
};

// Writes the trace as CSV with the header execution,step,action,layer,node,re,time; times as
// printf's %g; LF line ends.
class CsvTraceWriter : public TraceSink {
 public:
  explicit CsvTraceWriter(std::ostream& out);
  void Step(TraceAction action, int layer, int node, int repeats_left, Ticks time_left) override;

 private:
  std::ostream& out_;
  int execution_ = 0;
  int step_ = 0;
};

}  // namespace cgnp

#endif  // CGNP_CGNP_TRACE_H_
