// HttpServer and AnswerDashboard over a real socket on 127.0.0.1 (a port the system picks):
// the routes, the token and the Host check. No DDS.
#include "dashboard/http_server.h"

#include <thread>

#include <gtest/gtest.h>
#include <httplib.h>

#include "dashboard/routes.h"

namespace cgnp {
namespace {

constexpr char kToken[] = "0123456789abcdefXYZ";

class Served {
 public:
  Served(const std::string& token, std::function<DashboardView()> view)
      : view_(std::move(view)),
        server_(ParseListenAddress("127.0.0.1:0"), token,
                [this, token](const HttpRequest& r) { return AnswerDashboard(r, view_, token); }),
        port_(server_.Bind()),
        thread_([this] { server_.Serve(); }) {}
  ~Served() {
    server_.Stop();
    thread_.join();
  }
  httplib::Client Client() const { return httplib::Client("127.0.0.1", port_); }
  int port() const { return port_; }

 private:
  std::function<DashboardView()> view_;
  HttpServer server_;
  int port_;
  std::thread thread_;
};

DashboardView OneLiveRun() {
  dds::Progress p;
  p.run_id = "smoke-1";
  p.name = "smoke";
  p.best = 0.5;
  return {{}, {{p.run_id, p}}, nullptr};
}

TEST(HttpServerTest, ServesThePagesAndTheJson) {
  Served served("", OneLiveRun);
  httplib::Client client = served.Client();
  const auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<table id=\"runs\">"), std::string::npos);
  EXPECT_NE(page->get_header_value("Content-Security-Policy").find("default-src 'self'"), std::string::npos);
  for (const char* path : {"/run?id=dds/smoke-1", "/app.js", "/network.js", "/replay.js", "/style.css"}) {
    const auto r = client.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 200) << path;
  }
  const auto runs = client.Get("/api/runs");
  ASSERT_TRUE(runs);
  EXPECT_EQ(runs->get_header_value("Content-Type"), "application/json");
  EXPECT_EQ(nlohmann::json::parse(runs->body)["runs"][0]["best"], 0.5);
  const auto run = client.Get("/api/run?id=dds%2Fsmoke-1");
  ASSERT_TRUE(run);
  EXPECT_EQ(nlohmann::json::parse(run->body)["run"]["stage"], "smoke");
  EXPECT_EQ(client.Get("/api/run?id=dds/nobody")->status, 404);
  const auto network = client.Get("/api/network?id=dds%2Fsmoke-1");   // not on the domain
  ASSERT_TRUE(network);
  EXPECT_EQ(network->status, 409);
  EXPECT_EQ(network->get_header_value("Content-Type"), "application/json");
  EXPECT_EQ(client.Get("/api/replay?id=folder%2Fnobody")->status, 404);
  EXPECT_EQ(client.Get("/nothing")->status, 404);
}

TEST(HttpServerTest, WithATokenEveryRequestCarriesIt) {
  Served served(kToken, OneLiveRun);
  httplib::Client client = served.Client();
  for (const char* path : {"/", "/api/runs", "/app.js", "/run?id=dds/smoke-1"}) {
    EXPECT_EQ(client.Get(path)->status, 401) << path;
    const std::string with = std::string(path) + (std::string(path).find('?') == std::string::npos ? "?" : "&");
    EXPECT_EQ(client.Get(with + "token=" + kToken)->status, 200) << path;
    EXPECT_EQ(client.Get(with + "token=" + std::string(kToken) + "x")->status, 401) << path;
  }
  EXPECT_EQ(client.Get("/api/runs", {{"Authorization", std::string("Bearer ") + kToken}})->status, 200);
  EXPECT_EQ(client.Get("/api/runs", {{"Authorization", "Bearer wrong"}})->status, 401);
  // The page loads its script and style sheet with the token too.
  EXPECT_NE(client.Get(std::string("/?token=") + kToken)->body.find(std::string("/app.js?token=") + kToken),
            std::string::npos);
}

TEST(HttpServerTest, WithoutATokenOnlyLoopbackHostNamesAreServed) {
  Served served("", OneLiveRun);
  httplib::Client client = served.Client();
  const std::string port = ":" + std::to_string(served.port());
  for (const std::string& host : std::vector<std::string>{"127.0.0.1" + port, "localhost" + port, "127.0.0.1",
                                                           "[::1]" + port})
    EXPECT_EQ(client.Get("/api/runs", {{"Host", host}})->status, 200) << host;
  for (const std::string& host : std::vector<std::string>{"evil.example" + port, "10.0.0.1" + port, ""})
    EXPECT_EQ(client.Get("/api/runs", {{"Host", host}})->status, 401) << host;
}

// A POST reaches the handler only as JSON, within its size, from the dashboard's own pages
// (a browser's Origin naming the Host), so that a page elsewhere cannot make it work.
TEST(HttpServerTest, APostIsJsonFromTheDashboardsOwnPagesOnly) {
  Served served("", OneLiveRun);
  httplib::Client client = served.Client();
  const std::string host = "127.0.0.1:" + std::to_string(served.port());
  const std::string body = R"({"id": "folder/keeper"})";
  const auto off = client.Post("/api/evaluate", {{"Origin", "http://" + host}}, body, "application/json");
  ASSERT_TRUE(off);
  EXPECT_EQ(off->status, 403) << "reached the handler: evaluations are off without --allow-eval";
  EXPECT_NE(off->body.find("--allow-eval"), std::string::npos) << off->body;
  EXPECT_EQ(client.Post("/api/evaluate", body, "application/json")->status, 403) << "no Origin (curl): admitted";
  const auto foreign = client.Post("/api/evaluate", {{"Origin", "http://evil.example"}}, body, "application/json");
  EXPECT_EQ(foreign->status, 403);
  EXPECT_NE(foreign->body.find("the dashboard's own pages"), std::string::npos) << foreign->body;
  EXPECT_EQ(client.Post("/api/evaluate", {{"Origin", "null"}}, body, "application/json")->status, 403);
  EXPECT_EQ(client.Post("/api/evaluate", body, "text/plain")->status, 415) << "a form's or a simple request's type";
  EXPECT_EQ(client.Post("/api/evaluate", std::string(kMaxRequestBodyBytes + 1, ' '), "application/json")->status, 413);
}

TEST(HttpServerTest, APortInUseIsAnInputErrorNamingListen) {
  Served served("", OneLiveRun);
  HttpServer second(ParseListenAddress("127.0.0.1:" + std::to_string(served.port())), "",
                    [](const HttpRequest&) { return HttpResponse{}; });
  try {
    second.Bind();
    ADD_FAILURE() << "bound a port in use";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("--listen 127.0.0.1:"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cgnp
