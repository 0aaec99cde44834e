#include "dashboard/listen_address.h"

#include <arpa/inet.h>

#include <algorithm>
#include <cctype>
#include <charconv>

#include "util/input_error.h"

namespace cgnp {
namespace {

constexpr std::size_t kMinTokenLength = 16;

InputError Refused(const std::string& text, const std::string& why) {
  return InputError("--listen " + text + ": " + why + " (ADDR:PORT, e.g. " + kDefaultListen + ")");
}

int ParsePort(const std::string& text, const std::string& port) {
  int value = -1;
  const char* end = port.data() + port.size();
  const auto [stop, error] = std::from_chars(port.data(), end, value);
  if (port.empty() || error != std::errc() || stop != end || value < 0 || value > 65535)
    throw Refused(text, "'" + port + "' is not a port in 0..65535");
  return value;
}

bool IsLoopback(const std::string& host, bool v6) {
  if (v6) {
    in6_addr a{};
    inet_pton(AF_INET6, host.c_str(), &a);
    return IN6_IS_ADDR_LOOPBACK(&a);
  }
  in_addr a{};
  inet_pton(AF_INET, host.c_str(), &a);
  return (ntohl(a.s_addr) >> 24) == 127;
}

bool UrlSafe(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' || c == '~'; }

}  // namespace

ListenAddress ParseListenAddress(const std::string& text) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos) throw Refused(text, "no port");
  std::string host = text.substr(0, colon);
  const bool v6 = host.size() >= 2 && host.front() == '[' && host.back() == ']';
  if (v6) host = host.substr(1, host.size() - 2);
  unsigned char bytes[16];
  if (inet_pton(v6 ? AF_INET6 : AF_INET, host.c_str(), bytes) != 1)
    throw Refused(text, "'" + host + "' is not an IPv4 address as digits or an [IPv6] address");
  return {host, ParsePort(text, text.substr(colon + 1)), IsLoopback(host, v6)};
}

void CheckToken(const ListenAddress& address, const std::string& token) {
  if (token.empty()) {
    if (address.loopback) return;
    throw InputError("--listen " + address.host + ": not a loopback address, so other machines could connect: "
                     "give --token (at least 16 characters) that every request must carry");
  }
  if (token.size() < kMinTokenLength)
    throw InputError("--token: " + std::to_string(token.size()) + " characters; at least 16, to be hard to guess");
  if (!std::all_of(token.begin(), token.end(), UrlSafe))
    throw InputError("--token: only letters, digits and - _ . ~ (it travels in URLs)");
}

}  // namespace cgnp
