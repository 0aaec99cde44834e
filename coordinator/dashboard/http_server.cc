#include "dashboard/http_server.h"

#include <sys/socket.h>

#include <httplib.h>

#include <chrono>
#include <optional>
#include <thread>

#include "util/input_error.h"

namespace cgnp {
namespace {

// Equal strings compare in a time that depends on their lengths only, so that timing a
// guess does not tell how much of it was right.
bool SameSecret(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

// The host part of a Host header: "[::1]:8416" -> "::1", "127.0.0.1:8416" -> "127.0.0.1".
std::string HostOf(const std::string& header) {
  if (!header.empty() && header.front() == '[') return header.substr(1, header.find(']') - 1);
  return header.substr(0, header.find(':'));
}

bool LoopbackHost(const std::string& header) {
  const std::string host = HostOf(header);
  if (host == "localhost") return true;
  try {
    return ParseListenAddress((host.find(':') != std::string::npos ? "[" + host + "]" : host) + ":0").loopback;
  } catch (const InputError&) {
    return false;
  }
}

// Whether a POST may go to the handler: JSON, and from a page of this origin (browsers send
// Origin with every POST they make; tools such as curl send none and are admitted).
std::optional<HttpResponse> RefusedPost(const httplib::Request& req) {
  const std::string type = req.get_header_value("Content-Type");
  if (type.rfind("application/json", 0) != 0)
    return HttpResponse{415, "text/plain; charset=utf-8", "a POST takes a JSON body (Content-Type: application/json)\n"};
  const std::string origin = req.get_header_value("Origin");
  if (req.has_header("Origin") && origin != "http://" + req.get_header_value("Host"))
    return HttpResponse{403, "text/plain; charset=utf-8", "a POST must come from the dashboard's own pages\n"};
  return std::nullopt;
}

HttpRequest RequestOf(const httplib::Request& req) {
  HttpRequest request{req.path, {}, req.method == "POST" ? "POST" : "GET", req.method == "POST" ? req.body : ""};
  for (const auto& [key, value] : req.params) request.query.try_emplace(key, value);
  return request;
}

void Answer(const HttpResponse& answer, httplib::Response& res) {
  res.status = answer.status;
  res.set_content(answer.body, answer.content_type.c_str());
}

}  // namespace

HttpServer::HttpServer(ListenAddress address, std::string token, Handler handler)
    : address_(std::move(address)),
      token_(std::move(token)),
      handler_(std::move(handler)),
      server_(std::make_unique<httplib::Server>()) {
  // SO_REUSEADDR only: httplib's default adds SO_REUSEPORT, which would let a second
  // process bind the same port and take a share of the dashboard's requests.
  server_->set_socket_options([](int sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  server_->set_default_headers({{"Cache-Control", "no-store"},
                                {"X-Content-Type-Options", "nosniff"},
                                {"Referrer-Policy", "no-referrer"},
                                {"Content-Security-Policy", "default-src 'self'; img-src 'self' data:"}});
  server_->set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (!Admits(req.get_header_value("Host"), req.get_param_value("token"), req.get_header_value("Authorization"))) {
      Answer({401, "text/plain; charset=utf-8", "not authorised: this dashboard needs its token (?token=...)\n"}, res);
      return httplib::Server::HandlerResponse::Handled;
    }
    if (req.method == "POST")
      if (const std::optional<HttpResponse> refused = RefusedPost(req)) {
        Answer(*refused, res);
        return httplib::Server::HandlerResponse::Handled;
      }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  server_->set_payload_max_length(kMaxRequestBodyBytes);
  const auto handle = [this](const httplib::Request& req, httplib::Response& res) { Answer(handler_(RequestOf(req)), res); };
  server_->Get(".*", handle);
  server_->Post(".*", handle);
}

HttpServer::~HttpServer() = default;

bool HttpServer::Admits(const std::string& host_header, const std::string& query_token,
                        const std::string& authorization) const {
  if (token_.empty()) return LoopbackHost(host_header);
  const std::string bearer = "Bearer ";
  const bool in_header = authorization.rfind(bearer, 0) == 0 && SameSecret(authorization.substr(bearer.size()), token_);
  return in_header || SameSecret(query_token, token_);
}

int HttpServer::Bind() {
  const std::string where = "--listen " + address_.host + ":" + std::to_string(address_.port);
  if (address_.port == 0) {
    const int port = server_->bind_to_any_port(address_.host);
    if (port < 0) throw InputError(where + ": cannot listen there");
    return port;
  }
  if (!server_->bind_to_port(address_.host, address_.port))
    throw InputError(where + ": cannot listen there (is the port in use?)");
  return address_.port;
}

void HttpServer::Serve() {
  serving_ = true;
  if (!stop_requested_) server_->listen_after_bind();
  serving_ = false;
}

// httplib's stop() does nothing before its listening loop has begun, so a Stop that comes
// while Serve is starting waits for the loop (or for Serve to give up) first.
void HttpServer::Stop() {
  stop_requested_ = true;
  while (serving_ && !server_->is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  server_->stop();
}

}  // namespace cgnp
