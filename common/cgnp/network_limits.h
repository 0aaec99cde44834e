#ifndef CGNP_CGNP_NETWORK_LIMITS_H_
#define CGNP_CGNP_NETWORK_LIMITS_H_

#include <cstddef>
#include <string>

#include "util/input_error.h"

namespace cgnp {

// The limits of one network, with every nested network and file reference counted, checked
// while it is built (BuildNetwork), so that the coordinator loading a file and a worker
// building the run definition accept exactly the same networks, and no file can make a
// load crash, hang or fill memory.

// Sub-networks nested inside each other, inline or through files. Protobuf's binary parser
// refuses messages nested deeper than 100 (util/message_checks.h), and the run definition
// workers parse holds the network one level down, every sub-network costing three levels
// (Network, Node, SubNetwork) and a node's deepest part two more (IfStatement, AlleleSet):
// 1 + 3 x 32 + 3 = 100. A deeper network could be loaded but never sent.
inline constexpr int kMaxNetworkNesting = 32;

// Nodes in all (every nested network's counted, each time it is used), and bytes of every
// file read for one network (its own, nested networks', fuzzy engines'): a fan-out of file
// references is refused instead of loading exponentially many copies.
inline constexpr int kMaxNetworkNodes = 20000;
inline constexpr std::size_t kMaxNetworkBytes = std::size_t{64} << 20;

// What one load has used so far. Shared by every nested build of one network.
class LoadBudget {
 public:
  // Throws InputError ("WHERE: ...") once more than kMaxNetworkNodes nodes are counted.
  void AddNodes(int n, const std::string& where) {
    nodes_ += n;
    if (nodes_ > kMaxNetworkNodes)
      throw InputError(where + ": the network has more than " + std::to_string(kMaxNetworkNodes) +
                       " nodes in all, counting every nested network and file reference");
  }
  // Throws InputError ("WHERE: ...") once more than kMaxNetworkBytes bytes are counted.
  void AddBytes(std::size_t n, const std::string& where) {
    bytes_ += n;
    if (bytes_ > kMaxNetworkBytes)
      throw InputError(where + ": the network's files hold more than " + std::to_string(kMaxNetworkBytes >> 20) +
                       " MiB in all, counting every file reference");
  }

 private:
  int nodes_ = 0;
  std::size_t bytes_ = 0;
};

}  // namespace cgnp

#endif  // CGNP_CGNP_NETWORK_LIMITS_H_
