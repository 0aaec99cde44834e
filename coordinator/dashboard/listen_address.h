#ifndef CGNP_COORDINATOR_DASHBOARD_LISTEN_ADDRESS_H_
#define CGNP_COORDINATOR_DASHBOARD_LISTEN_ADDRESS_H_

#include <string>

namespace cgnp {

// Where the dashboard listens: --listen ADDR:PORT, an IPv4 address as digits (a host name
// could resolve to any interface, so none is taken) or [IPv6], and a port, 0 for one the
// system picks (which the dashboard prints).
inline constexpr char kDefaultListen[] = "127.0.0.1:8416";

struct ListenAddress {
  std::string host;   // without brackets
  int port = 0;
  bool loopback = false;   // 127.0.0.0/8 or ::1: only this machine can connect
};

// Throws InputError "--listen TEXT: why" for anything else.
ListenAddress ParseListenAddress(const std::string& text);

// The rule of the token: a dashboard reachable from other machines serves only requests
// that carry it. Throws InputError naming --listen and --token when `address` is not
// loopback and `token` is empty, or "--token: why" when a token given is too short to
// guess at (16 characters) or has characters a URL would need to escape.
void CheckToken(const ListenAddress& address, const std::string& token);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_LISTEN_ADDRESS_H_
