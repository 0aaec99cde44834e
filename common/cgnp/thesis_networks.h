#ifndef CGNP_CGNP_THESIS_NETWORKS_H_
#define CGNP_CGNP_THESIS_NETWORKS_H_

#include <string>
#include <vector>

namespace cgnp {

// The thesis's own networks (Appendices A-D) as this repository keeps them, the one list that
// `cgnp-worker calibrate` and the stage reports' held-out evaluation load them from. `path` is
// relative to the configs folder and loads with LoadNetwork (the appendix XML as saved, or a
// network file that nests it). docs/CALIBRATION.md says why the keeper is kept three ways.
struct ThesisNetwork {
  std::string key;    // "appendix_c_defending", "appendix_d_reduced", ...
  std::string name;   // "Appendix C (defending)", as the calibration prints it
  std::string path;   // "thesis/appendix_c_goal_defending.xml"
};

// Appendix A (pursuit), B (rotation), C (defending), then D as saved, with the thesis's
// targets, and reduced (Figure 7.19).
const std::vector<ThesisNetwork>& ThesisNetworks();

// The network of `key`; throws std::out_of_range for a key not in the list.
const ThesisNetwork& ThesisNetworkOf(const std::string& key);

}  // namespace cgnp

#endif  // CGNP_CGNP_THESIS_NETWORKS_H_
