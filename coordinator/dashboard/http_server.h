#ifndef CGNP_COORDINATOR_DASHBOARD_HTTP_SERVER_H_
#define CGNP_COORDINATOR_DASHBOARD_HTTP_SERVER_H_

#include <atomic>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "dashboard/listen_address.h"

namespace httplib {
class Server;
}

namespace cgnp {

// A request as the dashboard's handler sees it, and its answer: plain structs, so that what
// the dashboard answers is tested without sockets.
struct HttpRequest {
  std::string path;
  std::map<std::string, std::string> query;   // the first value of each parameter
  std::string method = "GET";                 // GET (HEAD is answered as GET) or POST
  std::string body = {};                      // a POST's, at most kMaxRequestBodyBytes
};

struct HttpResponse {
  int status = 200;
  std::string content_type = "text/plain; charset=utf-8";
  std::string body;
};

// An HTTP server (cpp-httplib) that answers GETs with one handler, on one address. It
// enforces what the dashboard promises before the handler sees a request:
//   - with a token, every request carries it (?token=T or "Authorization: Bearer T"),
//     compared in constant time; others get 401;
//   - without one (loopback only, CheckToken), the Host header must name a loopback
//     address or localhost, so that a web page elsewhere cannot reach the dashboard
//     through a DNS name rebound to 127.0.0.1;
//   - only GET, HEAD and POST; a POST only with a JSON body (Content-Type application/json:
//     415 otherwise) of at most kMaxRequestBodyBytes (413), and from the dashboard's own
//     pages (an Origin header, when there is one, naming the Host it was sent to: 403
//     otherwise), so that a page elsewhere cannot make the dashboard work (a cross-origin
//     JSON POST needs a preflight, which the dashboard never grants);
//   - pages may load nothing from other origins (Content-Security-Policy).
inline constexpr std::size_t kMaxRequestBodyBytes = 64 * 1024;

class HttpServer {
 public:
  using Handler = std::function<HttpResponse(const HttpRequest&)>;

  HttpServer(ListenAddress address, std::string token, Handler handler);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // Binds the address; returns the port (the system's choice for port 0). Throws
  // InputError naming --listen when the address cannot be bound.
  int Bind();
  // Serves until Stop, on a pool of threads; returns at once when Bind failed or Stop came
  // first.
  void Serve();
  // From any thread, before, while or after Serve runs.
  void Stop();

 private:
  bool Admits(const std::string& host_header, const std::string& query_token, const std::string& authorization) const;

  ListenAddress address_;
  std::string token_;
  Handler handler_;
  std::unique_ptr<httplib::Server> server_;
  std::atomic<bool> serving_{false};
  std::atomic<bool> stop_requested_{false};
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_HTTP_SERVER_H_
