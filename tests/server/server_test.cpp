// The viewer's server: its API answers with the command line's documents and messages, it serves
// nothing but the page, it survives hostile requests, and the page works in a real browser.
#include "footing/server.hpp"

#include <arpa/inet.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <regex>
#include <thread>

#include "support/process.hpp"
#include "support/raw_http.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

using footing::test::capture;

std::string cli() { return std::string(FOOTING_BINARY_DIR) + "/footing"; }

std::string shell_quote(const std::string& s) {
  return "'" + std::regex_replace(s, std::regex("'"), "'\\''") + "'";
}

std::string cli_sets(const std::vector<std::string>& sets) {
  std::string s;
  for (const auto& x : sets) s += " --set " + shell_quote(x);
  return s;
}

const footing::ViewerBase kBase{};

TEST(Api, PoseIsTheCommandLinesDocument) {
  const std::vector<std::string> sets = {"terrain.type=zigzag", "robot.leg_lengths[1]=0.14"};
  const auto r =
      footing::handle_request("POST", "/api/pose", json{{"set", sets}, {"q", 0.07}}.dump(), kBase);
  ASSERT_EQ(r.status, 200) << r.body;
  const json api = json::parse(r.body);
  const json cmd = json::parse(capture(cli() + " pose --q 0.07 --format json" + cli_sets(sets)));
  EXPECT_EQ(api, cmd);
}

TEST(Api, SweepIsTheCommandLinesDocument) {
  const std::vector<std::string> sets = {"terrain.type=sinusoid"};
  const auto r = footing::handle_request(
      "POST", "/api/sweep", json{{"set", sets}, {"from", 0.0}, {"to", 0.2}, {"count", 5}}.dump(),
      kBase);
  ASSERT_EQ(r.status, 200) << r.body;
  const fs::path out = fs::temp_directory_path() / "footing_api_sweep.json";
  capture(cli() + " sweep --q 0:0.2:5 --quiet --out " + out.string() + cli_sets(sets));
  std::ifstream in(out);
  EXPECT_EQ(json::parse(r.body), json::parse(in));
}

TEST(Api, ViewIsThePoseTheDiagramAndTheSweepInOne) {
  const std::vector<std::string> sets = {"terrain.type=zigzag", "robot.leg_lengths[1]=0.14"};
  const auto r = footing::handle_request(
      "POST", "/api/view",
      json{{"set", sets}, {"q", 0.07}, {"sweep", {{"from", 0.0}, {"to", 0.25}, {"count", 6}}}}
          .dump(),
      kBase);
  ASSERT_EQ(r.status, 200) << r.body;
  const json view = json::parse(r.body);
  EXPECT_EQ(view["pose"],
            json::parse(capture(cli() + " pose --q 0.07 --format json" + cli_sets(sets))));
  EXPECT_EQ(view["svg"], footing::handle_request("POST", "/api/draw",
                                                 json{{"set", sets}, {"q", 0.07}}.dump(), kBase)
                             .body);
  const json docs =
      json::parse(footing::handle_request(
                      "POST", "/api/sweep",
                      json{{"set", sets}, {"from", 0.0}, {"to", 0.25}, {"count", 6}}.dump(), kBase)
                      .body);
  ASSERT_EQ(view["sweep"].size(), docs.size());
  for (std::size_t i = 0; i < docs.size(); ++i) {
    EXPECT_EQ(view["sweep"][i][0], docs[i]["q"]) << i;
    EXPECT_EQ(view["sweep"][i][1], docs[i]["statics"]["mu_star"]) << i;
    EXPECT_EQ(view["sweep"][i][2], docs[i]["statics"]["vertical"]["mu_required"]) << i;
  }
  EXPECT_FALSE(
      json::parse(footing::handle_request("POST", "/api/view", R"({"q": 0.1})", kBase).body)
          .contains("sweep"));
  EXPECT_EQ(footing::handle_request("POST", "/api/view", R"({"sweep": 5})", kBase).status, 400);
  EXPECT_EQ(
      footing::handle_request("POST", "/api/view", R"({"sweep": {"count": 100000}})", kBase).status,
      400);
}

TEST(Api, PlanIsTheCommandLinesDocumentAtOneQ) {
  const auto r = footing::handle_request("POST", "/api/plan", R"({"q": 0.07})", kBase);
  ASSERT_EQ(r.status, 200) << r.body;
  const json plan = json::parse(r.body);
  ASSERT_EQ(plan["plan"].size(), 1u);
  int code = -1;
  const std::string cli = footing::test::capture(
      std::string(FOOTING_BINARY_DIR) + "/footing plan --q 0.07 --format json --quiet", &code);
  ASSERT_EQ(code, 0);
  EXPECT_EQ(plan, json::parse(cli));
  EXPECT_EQ(footing::handle_request("POST", "/api/plan", R"({"objective": "speed"})", kBase).status,
            400);
}

TEST(Api, ScenarioGivesThePageTheServersFileAndDefaultStartsAfresh) {
  const fs::path file = fs::path(FOOTING_SOURCE_DIR) / "examples" / "sinusoid.yaml";
  std::ifstream in(file);
  const footing::ViewerBase base{
      footing::ScenarioSource(std::string(std::istreambuf_iterator<char>(in), {}), file.string(),
                              file.parent_path()),
      true};
  const auto r = footing::handle_request("POST", "/api/scenario", "{}", base);
  ASSERT_EQ(r.status, 200) << r.body;
  const json j = json::parse(r.body);
  EXPECT_TRUE(j["file"].get<bool>());
  EXPECT_EQ(j["q"], 0.05);
  EXPECT_EQ(j["values"]["terrain.type"], "sinusoid");
  EXPECT_EQ(j["values"]["terrain.amplitude"], 0.02);
  EXPECT_EQ(j["values"]["terrain.phase_deg"], 0.0);
  EXPECT_EQ(j["values"]["robot.leg_lengths[1]"], 0.12);
  EXPECT_EQ(j["values"]["robot.friction.static"], 0.6);
  EXPECT_FALSE(j["values"].contains("terrain.angle_deg"));
  EXPECT_FALSE(
      json::parse(footing::handle_request("POST", "/api/scenario", "{}", kBase).body)["file"]
          .get<bool>());
  // The file's terrain keys do not apply to another terrain type; "base": "default" leaves them
  // out.
  const std::vector<std::string> zigzag = {"terrain.type=zigzag", "terrain.gap=0.04"};
  EXPECT_EQ(footing::handle_request("POST", "/api/pose", json{{"set", zigzag}}.dump(), base).status,
            400);
  const auto fresh = footing::handle_request(
      "POST", "/api/pose", json{{"set", zigzag}, {"q", 0.07}, {"base", "default"}}.dump(), base);
  ASSERT_EQ(fresh.status, 200) << fresh.body;
  EXPECT_EQ(json::parse(fresh.body),
            json::parse(capture(cli() + " pose --q 0.07 --format json" + cli_sets(zigzag))));
  EXPECT_EQ(footing::handle_request("POST", "/api/pose", R"({"base": "mine"})", base).status, 400);
}

TEST(Api, BadValuesGetTheCommandLinesMessage) {
  for (const std::string set : {"robot.mass=-1", "robot.leg_lengths[1]=9", "terrain.type=moon",
                                "robot.spine_lenght=1", "terrain.period=0"}) {
    const auto r = footing::handle_request("POST", "/api/pose", json{{"set", {set}}}.dump(), kBase);
    EXPECT_EQ(r.status, 400) << set;
    int code = 0;
    const std::string msg =
        capture(cli() + " pose --set " + shell_quote(set) + " 2>&1 >/dev/null", &code);
    EXPECT_EQ(code, 2);
    EXPECT_EQ("footing: " + json::parse(r.body)["error"].get<std::string>() + "\n", msg) << set;
  }
}

TEST(Api, OnlyThePageAndTheApiAreServed) {
  EXPECT_EQ(footing::handle_request("GET", "/", "", kBase).status, 200);
  EXPECT_NE(footing::handle_request("GET", "/", "", kBase).body.find("footing viewer"),
            std::string::npos);
  for (const std::string path :
       {"/../../etc/passwd", "/etc/passwd", "/index.html/../x", "/api", "/favicon.ico", "/%2e%2e/"})
    EXPECT_EQ(footing::handle_request("GET", path, "", kBase).status, 404) << path;
  EXPECT_EQ(footing::handle_request("GET", "/api/pose", "", kBase).status, 405);
  EXPECT_EQ(footing::handle_request("POST", "/api/pose", "{not json", kBase).status, 400);
  EXPECT_EQ(footing::handle_request("POST", "/api/pose", "[1,2]", kBase).status, 400);
  EXPECT_EQ(footing::handle_request("POST", "/api/pose", std::string(70000, ' '), kBase).status,
            413);
  EXPECT_EQ(footing::handle_request("POST", "/api/sweep", R"({"count": 100000})", kBase).status,
            400);
  EXPECT_EQ(footing::handle_request("POST", "/api/simulate", R"({"t_end": 1e9})", kBase).status,
            400);
  EXPECT_EQ(
      footing::handle_request("POST", "/api/pose", R"({"set": "robot.mass=2"})", kBase).status,
      400);
  EXPECT_EQ(footing::handle_request("POST", "/api/pose", R"({"q": "left"})", kBase).status, 400);
  // No request makes the server read a file.
  const auto file = footing::handle_request(
      "POST", "/api/pose", R"({"set": ["terrain.type=polyline", "terrain.file=/etc/passwd"]})",
      kBase);
  EXPECT_EQ(file.status, 400);
  EXPECT_EQ(json::parse(file.body)["key"], "terrain.file");
}

TEST(Api, PathsThatAreNotUtf8AreAnsweredInUtf8) {
  for (const std::string path : {"/\xff", "/\xc3(",
                                 "/a\x80"
                                 "b",
                                 "/api/\xff", "/api/pose\xc3"}) {
    for (const std::string method : {"GET", "POST"}) {
      footing::ApiResponse r;
      ASSERT_NO_THROW(r = footing::handle_request(method, path, "", kBase)) << path;
      EXPECT_EQ(r.status, path.rfind("/api/", 0) == 0 && method == "GET" ? 405 : 404) << path;
      // The body is JSON a strict parser reads, the bad bytes written as U+FFFD.
      const json j = json::parse(r.body);
      EXPECT_EQ(j["key"], method == "GET" && path.rfind("/api/", 0) == 0 ? "method" : "path");
      if (j["key"] == "path") {
        EXPECT_NE(j["error"].get<std::string>().find("\xef\xbf\xbd"), std::string::npos) << path;
      }
    }
  }
}

TEST(Api, ScenarioWithoutAFileIsTheBuiltInDefaultOfEveryCommand) {
  const json j = json::parse(footing::handle_request("POST", "/api/scenario", "{}", kBase).body);
  EXPECT_FALSE(j["file"].get<bool>());
  EXPECT_EQ(j["source"], "built-in default");
  // The command line's default: `footing pose` without a file.
  const json cmd = json::parse(capture(cli() + " pose --format json"));
  EXPECT_EQ(j["q"], cmd["q"]);
  EXPECT_EQ(json::parse(footing::handle_request("POST", "/api/pose", "{}", kBase).body), cmd);
  EXPECT_NE(capture(cli() + " serve --help").find("none: the built-in default"), std::string::npos);
}

TEST(Api, AFileIsReadOnceWhenTheServerStarts) {
  const fs::path dir = fs::temp_directory_path() / "footing_api_read_once";
  fs::create_directories(dir);
  std::ofstream(dir / "step.csv") << "x,y\n-1,0\n0.2,0\n0.2,0.05\n1,0.05\n";
  const std::string yaml = "terrain: {type: polyline, file: step.csv}\nq: 0.0\n";
  const footing::ViewerBase base{footing::ScenarioSource(yaml, "step.yaml", dir), true};
  const auto before = footing::handle_request("POST", "/api/pose", "{}", base);
  ASSERT_EQ(before.status, 200) << before.body;
  // The file changed or gone: every request still starts from what was read at the start.
  fs::remove(dir / "step.csv");
  const auto after =
      footing::handle_request("POST", "/api/pose", R"({"set": ["terrain.type=polyline"]})", base);
  ASSERT_EQ(after.status, 200) << after.body;
  EXPECT_EQ(after.body, before.body);
  // And it is what the command line gives for the file.
  std::ofstream(dir / "step.csv") << "x,y\n-1,0\n0.2,0\n0.2,0.05\n1,0.05\n";
  std::ofstream(dir / "step.yaml") << yaml;
  EXPECT_EQ(json::parse(before.body),
            json::parse(capture(cli() + " pose --format json " + (dir / "step.yaml").string())));
  fs::remove_all(dir);
}

TEST(Http, LimitsAreAnsweredWithTheirStatus) {
  const footing::ApiLimits limits;
  const auto status = [&](const std::string& bytes) {
    const std::string reply = footing::respond(bytes, kBase, limits);
    return reply.substr(0, 12);
  };
  EXPECT_EQ(status("GET / HTTP/1.1\r\nX: " + std::string(limits.max_head, 'a') + "\r\n\r\n"),
            "HTTP/1.1 431");
  EXPECT_EQ(status("GET / HTTP/1.1\r\nX: " + std::string(limits.max_head, 'a')), "HTTP/1.1 431");
  EXPECT_EQ(status("POST /api/pose HTTP/1.1\r\nContent-Length: " +
                   std::to_string(limits.max_body + 1) + "\r\n\r\n"),
            "HTTP/1.1 413");
  EXPECT_EQ(status("GET /\xff HTTP/1.1\r\n\r\n"), "HTTP/1.1 404");
  EXPECT_EQ(status("NOT HTTP\r\n\r\n"), "HTTP/1.1 400");
  // Requests one after the other on one connection are answered in turn.
  const std::string two = footing::respond(
      "GET /nothing HTTP/1.1\r\n\r\nPOST /api/pose HTTP/1.1\r\nContent-Length: 2\r\n\r\n{}", kBase,
      limits);
  EXPECT_EQ(two.rfind("HTTP/1.1 404", 0), 0u) << two;
  EXPECT_NE(two.find("HTTP/1.1 200"), std::string::npos) << two;
}

// A server on a free loopback port for the duration of a test.
class LiveServer {
 public:
  explicit LiveServer(footing::ApiLimits limits = {}) : limits_(limits) {
    std::promise<int> bound;
    auto port = bound.get_future();
    thread_ = std::thread([this, &bound] {
      footing::serve(
          "127.0.0.1", 0, kBase, [&](int p) { bound.set_value(p); },
          [this](std::function<void()> s) { stop_ = std::move(s); }, limits_);
    });
    port_ = port.get();
  }
  ~LiveServer() {
    stop_();
    thread_.join();
  }
  int port() const { return port_; }

 private:
  footing::ApiLimits limits_;
  std::thread thread_;
  std::function<void()> stop_;
  int port_ = 0;
};

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;

struct Reply {
  int status;
  std::string content_type, body;
};

// HTTP/1.1 requests to the port over one connection, in turn: each reply, or nothing from the
// first that got none within 5 s in all.
std::vector<Reply> exchange(int port,
                            const std::vector<http::request<http::string_body>>& requests) {
  net::io_context io;
  beast::tcp_stream stream(io);
  beast::flat_buffer buffer;
  http::response<http::string_body> res;
  std::vector<Reply> replies;
  std::function<void(std::size_t)> next = [&](std::size_t i) {
    if (i == requests.size()) return;
    http::async_write(stream, requests[i], [&, i](beast::error_code ec, std::size_t) {
      if (ec) return;
      res = {};
      http::async_read(stream, buffer, res, [&, i](beast::error_code read_ec, std::size_t) {
        if (read_ec) return;
        replies.push_back({static_cast<int>(res.result_int()),
                           std::string(res[http::field::content_type]), res.body()});
        next(i + 1);
      });
    });
  };
  stream.expires_after(std::chrono::seconds(5));
  stream.async_connect({net::ip::address_v4::loopback(), static_cast<std::uint16_t>(port)},
                       [&](beast::error_code ec) {
                         if (!ec) next(0);
                       });
  io.run();
  return replies;
}

http::request<http::string_body> make_request(http::verb verb, const std::string& target,
                                              const std::string& body = "") {
  http::request<http::string_body> req{verb, target, 11};
  req.set(http::field::host, "127.0.0.1");
  if (verb == http::verb::post) {
    req.set(http::field::content_type, "application/json");
    req.body() = body;
  }
  req.prepare_payload();
  return req;
}

std::optional<Reply> ask(int port, http::verb verb, const std::string& target,
                         const std::string& body = "") {
  const auto replies = exchange(port, {make_request(verb, target, body)});
  if (replies.empty()) return std::nullopt;
  return replies[0];
}

// Raw bytes to the port: whatever the server makes of them, it must not fall over.
void send_raw(int port, const std::string& bytes) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  timeval tv{0, 200000};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0) {
    (void)!::write(fd, bytes.data(), bytes.size());
    ::shutdown(fd, SHUT_WR);
    char buf[512];
    while (::read(fd, buf, sizeof buf) > 0) {
    }
  }
  ::close(fd);
}

TEST(Server, SurvivesThousandsOfMalformedAndHostileRequests) {
  LiveServer server;
  std::mt19937 rng(7);
  const std::vector<std::string> paths = {"/",
                                          "/api/pose",
                                          "/api/draw",
                                          "/api/sweep",
                                          "/api/simulate",
                                          "/api/animate",
                                          "/api/view",
                                          "/api/scenario",
                                          "/api/../..",
                                          "/%00",
                                          "/" + std::string(3000, 'a')};
  const std::vector<std::string> bodies = {
      "",
      "{",
      "null",
      "[]",
      "{\"q\": 1e308}",
      "{\"q\": -1e308}",
      "{\"set\": [1, 2]}",
      "{\"set\": [\"=\"]}",
      "{\"set\": [\"robot.mass=[1,[2]]\"]}",
      "{\"set\": [\"terrain.type=polyline\", \"terrain.file=/etc/passwd\"]}",
      "{\"count\": -5}",
      "{\"count\": 1e300}",
      "{\"t_end\": -1}",
      "{\"samples_every\": 0}",
      "{\"from\": \"x\"}",
      "{\"set\": [\"terrain.harmonics=100000000\"]}",
      "{\"set\": [\"robot.leg_lengths=[1e-300, 1e300]\"]}",
      "{\"sweep\": {\"from\": 1e300, \"count\": 3}}",
      "{\"sweep\": []}",
      "{\"base\": 1}",
      "{\"base\": \"default\"}"};
  int answered = 0;
  for (int i = 0; i < 1500; ++i) {
    const std::string& path = paths[rng() % paths.size()];
    std::string body = bodies[rng() % bodies.size()];
    if (rng() % 3 == 0) {  // random bytes
      body.clear();
      for (int k = 0, n = static_cast<int>(rng() % 200); k < n; ++k)
        body += static_cast<char>(rng() % 256);
    }
    const auto res = rng() % 2 ? ask(server.port(), http::verb::post, path, body)
                               : ask(server.port(), http::verb::get, path);
    if (res) {
      ++answered;
      EXPECT_NE(res->status, 500) << path << " " << body;
    }
  }
  for (int i = 0; i < 1500; ++i) {
    std::string bytes;
    switch (rng() % 4) {
      case 0:
        for (int k = 0, n = static_cast<int>(rng() % 400); k < n; ++k)
          bytes += static_cast<char>(rng() % 256);
        break;
      case 1:
        bytes = "POST /api/pose HTTP/1.1\r\nContent-Length: 99999999\r\n\r\n{";
        break;
      case 2:
        bytes = "GET /" + std::string(rng() % 20000, '/') + " HTTP/1.1\r\n\r\n";
        break;
      default:
        bytes = "POST /api/pose HTTP/1.1\r\nTransfer-Encoding: chunked\r\n\r\nZZ\r\n";
        break;
    }
    send_raw(server.port(), bytes);
  }
  EXPECT_GT(answered, 1400);
  const auto after = ask(server.port(), http::verb::post, "/api/pose", R"({"q": 0.02})");
  ASSERT_TRUE(after);
  EXPECT_EQ(after->status, 200);
  EXPECT_EQ(json::parse(after->body)["status"], "ok");
}

TEST(Server, AnswersOverTheWireAsTheApiDoes) {
  LiveServer server;
  const int port = server.port();
  // The page, its query (the page's own) ignored; the API's answer is handle_request's.
  const auto page = ask(port, http::verb::get, "/?selftest=1");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_EQ(page->content_type, "text/html; charset=utf-8");
  EXPECT_EQ(page->body, footing::handle_request("GET", "/", "", kBase).body);
  const std::string body = R"({"q": 0.03})";
  const auto pose = ask(port, http::verb::post, "/api/pose", body);
  ASSERT_TRUE(pose);
  EXPECT_EQ(pose->status, 200);
  EXPECT_EQ(pose->content_type, "application/json; charset=utf-8");
  EXPECT_EQ(pose->body, footing::handle_request("POST", "/api/pose", body, kBase).body);
  // Statuses and messages are the API's too.
  for (const auto& [verb, target] :
       {std::pair{http::verb::get, "/api/pose"}, std::pair{http::verb::post, "/nothing"},
        std::pair{http::verb::put, "/api/pose"}, std::pair{http::verb::delete_, "/"}}) {
    const auto r = ask(port, verb, target);
    ASSERT_TRUE(r) << target;
    const auto expected =
        footing::handle_request(std::string(http::to_string(verb)), target, "", kBase);
    EXPECT_EQ(r->status, expected.status) << target;
    EXPECT_EQ(r->body, expected.body) << target;
  }
  // A body over the limit is refused before it is read, with the API's message.
  const footing::ApiLimits limits;
  const auto big = ask(port, http::verb::post, "/api/pose", std::string(limits.max_body + 1, ' '));
  if (big) {  // the server may close before the whole body is sent: then there is no reply to read
    EXPECT_EQ(big->status, 413);
    EXPECT_EQ(big->body, footing::request_too_large(limits).body);
  }
  int code = 0;
  const std::string raw =
      capture(fmt::format("printf 'POST /api/pose HTTP/1.1\r\nContent-Length: 99999999\r\n\r\n' | "
                          "timeout 5 bash -c 'exec 3<>/dev/tcp/127.0.0.1/{0}; cat >&3; cat <&3'",
                          port),
              &code);
  EXPECT_NE(raw.find("HTTP/1.1 413"), std::string::npos) << raw;
  EXPECT_NE(raw.find(footing::request_too_large(limits).body), std::string::npos) << raw;
  // What is not HTTP gets the JSON of a bad request.
  const std::string junk =
      capture(fmt::format("printf 'NOT HTTP\r\n\r\n' | "
                          "timeout 5 bash -c 'exec 3<>/dev/tcp/127.0.0.1/{0}; cat >&3; cat <&3'",
                          port),
              &code);
  EXPECT_NE(junk.find("HTTP/1.1 400"), std::string::npos) << junk;
  EXPECT_NE(junk.find(footing::bad_request().body), std::string::npos) << junk;
  // HEAD is GET without the body: the page's status, type and length, and nothing after the head.
  const std::string head = capture(
      fmt::format("printf 'HEAD /?selftest=1 HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n' | "
                  "timeout 5 bash -c 'exec 3<>/dev/tcp/127.0.0.1/{0}; cat >&3; cat <&3'",
                  port),
      &code);
  EXPECT_EQ(head.rfind("HTTP/1.1 200 OK\r\n", 0), 0u) << head;
  EXPECT_NE(head.find(fmt::format("Content-Length: {}\r\n", page->body.size())), std::string::npos)
      << head;
  EXPECT_NE(head.find("Content-Type: text/html; charset=utf-8\r\n"), std::string::npos) << head;
  EXPECT_EQ(head.find("\r\n\r\n"), head.size() - 4) << head;
  // One connection answers request after request while the client keeps it alive.
  const auto replies = exchange(
      port, {make_request(http::verb::post, "/api/pose", body), make_request(http::verb::get, "/"),
             make_request(http::verb::post, "/api/pose", R"({"q": 0.05})")});
  ASSERT_EQ(replies.size(), 3u);
  EXPECT_EQ(replies[0].body, pose->body);
  EXPECT_EQ(replies[1].body, page->body);
  EXPECT_EQ(replies[2].body,
            footing::handle_request("POST", "/api/pose", R"({"q": 0.05})", kBase).body);
}

using namespace std::chrono_literals;
using footing::test::connect_loopback;
using footing::test::exchange_raw;
using footing::test::kSlowRequest;
using footing::test::read_reply;
using footing::test::send_all;
using footing::test::status_of;

// The server (this process) has n computations running within `wait`.
bool computations_become(int n, std::chrono::milliseconds wait) {
  return footing::test::children_become(::getpid(), n, wait);
}

TEST(Server, ASlowRequestHoldsUpNoOtherAndStopsWhenItsClientGoes) {
  footing::ApiLimits limits;
  limits.compute_time = 3s;
  LiveServer server(limits);
  // Two slow requests computing: the page and a redraw are still answered at once.
  const int a = connect_loopback(server.port()), b = connect_loopback(server.port());
  send_all(a, kSlowRequest);
  send_all(b, kSlowRequest);
  ASSERT_TRUE(computations_become(2, 2s));
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(status_of(exchange_raw(server.port(), "GET / HTTP/1.1\r\nConnection: close\r\n\r\n")),
            200);
  EXPECT_EQ(
      status_of(exchange_raw(server.port(), footing::test::post("/api/view", R"({"q": 0.02})"))),
      200);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 1s);
  // The client of one leaves: its computation is stopped, not finished.
  ::close(a);
  EXPECT_TRUE(computations_become(1, 1s));
  // The other runs out of time: stopped, and answered 503.
  const std::string late = read_reply(b, 6s);
  ::close(b);
  EXPECT_EQ(status_of(late), 503) << late;
  EXPECT_NE(late.find("3000 ms"), std::string::npos) << late;
  EXPECT_TRUE(computations_become(0, 1s));
}

TEST(Server, SlowClientsAndTooManyConnectionsAreCutOff) {
  footing::ApiLimits limits;
  limits.request_time = 1s;
  limits.max_connections = 3;
  LiveServer server(limits);
  // A request sent a byte at a time, too slowly: 408 once its time is up.
  const int slow = connect_loopback(server.port());
  const std::string request = "GET / HTTP/1.1\r\nHost: x\r\n\r\n";
  const auto t0 = std::chrono::steady_clock::now();
  std::string reply;
  for (char c : request) {
    send_all(slow, std::string(1, c));
    reply = read_reply(slow, 200ms);
    if (!reply.empty()) break;
  }
  ::close(slow);
  EXPECT_EQ(status_of(reply), 408) << reply;
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 2s);
  // As many connections as it takes, quiet: one more is told 503 at once.
  std::vector<int> quiet;
  for (int i = 0; i < limits.max_connections; ++i) quiet.push_back(connect_loopback(server.port()));
  std::this_thread::sleep_for(100ms);
  const std::string refused =
      exchange_raw(server.port(), "GET / HTTP/1.1\r\nConnection: close\r\n\r\n", 2s);
  EXPECT_EQ(status_of(refused), 503) << refused;
  for (int fd : quiet) ::close(fd);
  // Once they are gone (closed, or timed out), it answers again.
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(status_of(exchange_raw(server.port(), "GET / HTTP/1.1\r\nConnection: close\r\n\r\n")),
            200);
}

TEST(Server, SaysSoWhenItCannotListen) {
  LiveServer server;
  // The port is taken, and the host is not an address of this machine.
  EXPECT_FALSE(footing::serve("127.0.0.1", server.port(), kBase, {}));
  EXPECT_FALSE(footing::serve("192.0.2.1", 0, kBase, {}));
}

TEST(Viewer, SlidersMoveThePoseInARealBrowser) {
  LiveServer server;
  const std::string url = "http://127.0.0.1:" + std::to_string(server.port()) + "/";
  const fs::path dir = fs::path(FOOTING_BINARY_DIR) / "viewer";
  fs::create_directories(dir);
  const std::string flags =
      "chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
      "--disable-background-networking "
      "--disable-component-update --disable-sync --hide-scrollbars ";
  int code = 0;
  const std::string dom =
      capture(flags + "--user-data-dir=" + (dir / "profile1").string() +
                  " --virtual-time-budget=15000 --dump-dom '" + url + "?selftest=1' 2>/dev/null",
              &code);
  ASSERT_EQ(code, 0)
      << "chromium failed: is Debian's chromium installed (scripts/install-deps.sh)?";
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom, m, std::regex("data-selftest=\"([^\"]*)\"")))
      << dom.substr(0, 500);
  const json j = json::parse(std::regex_replace(m[1].str(), std::regex("&quot;"), "\""));
  const auto& steps = j["steps"];
  ASSERT_EQ(steps.size(), 3u);
  // Each slider move changed the pose and the drawing shows it (on the built-in default's slope,
  // q moves the robot along it without tilting it).
  EXPECT_NE(steps[0]["com"], steps[1]["com"]);
  EXPECT_NE(steps[1]["pitch"], steps[2]["pitch"]);
  for (const auto& s : steps) {
    EXPECT_GT(s["diagram"].get<int>(), 1000);
    // The value shown is the pose's pitch in degrees.
    EXPECT_EQ(s["pitch_shown"].get<std::string>(),
              fmt::format("{:.3f}°", s["pitch"].get<double>() * 180 / M_PI));
  }
  // And each agrees with `footing pose --format json` for the page's parameters.
  std::vector<std::string> sets = j["sets"];
  for (int k = 1; k <= 2; ++k) {
    std::vector<std::string> at = sets;
    for (auto& s : at)
      if (s.rfind("robot.leg_lengths[1]=", 0) == 0)
        s = fmt::format("robot.leg_lengths[1]={}", steps[k]["l2"].get<double>());
    const json cmd = json::parse(
        capture(cli() + fmt::format(" pose --q {} --format json", steps[k]["q"].get<double>()) +
                cli_sets(at)));
    EXPECT_DOUBLE_EQ(cmd["pose"]["pitch"].get<double>(), steps[k]["pitch"].get<double>()) << k;
    EXPECT_EQ(cmd["statics"]["mu_star"], steps[k]["mu_star"]) << k;
  }
  const fs::path shot = dir / "viewer.png";
  fs::remove(shot);
  capture(flags + "--user-data-dir=" + (dir / "profile2").string() +
          " --virtual-time-budget=8000 --window-size=1400,1100 --screenshot=" + shot.string() +
          " '" + url + "' 2>/dev/null");
  EXPECT_TRUE(fs::exists(shot));
  fs::remove_all(dir / "profile1");
  fs::remove_all(dir / "profile2");
}

}  // namespace
