#include "cgnp/thesis_networks.h"

#include <stdexcept>

namespace cgnp {

const std::vector<ThesisNetwork>& ThesisNetworks() {
  static const std::vector<ThesisNetwork> networks = {
      {"appendix_a_pursuit", "Appendix A (pursuit)", "thesis/appendix_a_target_pursuit.xml"},
      {"appendix_b_rotation", "Appendix B (rotation)", "thesis/appendix_b_target_rotation.xml"},
      {"appendix_c_defending", "Appendix C (defending)", "thesis/appendix_c_goal_defending.xml"},
      {"appendix_d_as_saved", "Appendix D as saved", "thesis/appendix_d_goal_keeper.xml"},
      {"appendix_d_with_targets", "Appendix D with targets", "networks/appendix_d_goal_keeper.textproto"},
      {"appendix_d_reduced", "Appendix D reduced", "networks/appendix_d_reduced.textproto"},
  };
  return networks;
}

const ThesisNetwork& ThesisNetworkOf(const std::string& key) {
  for (const ThesisNetwork& n : ThesisNetworks())
    if (n.key == key) return n;
  throw std::out_of_range("no thesis network '" + key + "'");
}

}  // namespace cgnp
