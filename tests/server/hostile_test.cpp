// The real `footing serve` against hostile requests over loopback: each is answered with its
// status, and the server answers a normal request after it.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "support/raw_http.hpp"

namespace {

using namespace std::chrono_literals;
using namespace footing::test;

// `footing serve --port 0`, started and stopped by the test; its port read from what it prints.
class ServeProcess {
 public:
  ServeProcess() {
    int out[2];
    if (::pipe(out) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(out[1], 1);
      ::close(out[0]);
      ::close(out[1]);
      const std::string cli = std::string(FOOTING_BINARY_DIR) + "/footing";
      ::execl(cli.c_str(), cli.c_str(), "serve", "--port", "0", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(out[1]);
    std::string line;
    char c;
    while (::read(out[0], &c, 1) == 1 && c != '\n') line += c;
    ::close(out[0]);
    const auto colon = line.rfind(':');
    if (colon != std::string::npos) port_ = std::atoi(line.c_str() + colon + 1);
  }
  ~ServeProcess() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    ::waitpid(pid_, nullptr, 0);
  }
  int port() const { return port_; }
  pid_t pid() const { return pid_; }
  // Still running, and a normal request gets a normal answer.
  bool answers() const {
    if (::waitpid(pid_, nullptr, WNOHANG) != 0) return false;
    const std::string r = exchange_raw(port_, post("/api/pose", R"({"q": 0.02})"));
    return status_of(r) == 200 && r.find("\"status\":\"ok\"") != std::string::npos;
  }

 private:
  pid_t pid_ = -1;
  int port_ = 0;
};

TEST(Hostile, EachReproducerIsAnsweredAndTheServerStaysUp) {
  ServeProcess server;
  ASSERT_GT(server.port(), 0);
  const std::string big_head(20 * 1024, 'h');
  const std::vector<std::pair<std::string, int>> cases = {
      {"GET /\xff HTTP/1.1\r\nHost: x\r\n\r\n", 404},
      {"GET /\xc3( HTTP/1.1\r\nHost: x\r\n\r\n", 404},
      {"GET /a\x80"
       "b HTTP/1.1\r\nHost: x\r\n\r\n",
       404},
      {"POST /api/\xff HTTP/1.1\r\nHost: x\r\nContent-Length: 2\r\n\r\n{}", 404},
      {post("/api/pose\xc3", "{}"), 404},
      {"GET / HTTP/1.1\r\nX-Big: " + big_head + "\r\n\r\n", 431},
      {"POST /api/pose HTTP/1.1\r\nContent-Length: 99999999\r\n\r\n{", 413},
      {"NOT HTTP\r\n\r\n", 400},
  };
  for (const auto& [bytes, status] : cases) {
    const std::string reply = exchange_raw(server.port(), bytes);
    EXPECT_EQ(status_of(reply), status) << bytes.substr(0, 40) << "\n" << reply;
    // The reply's body is JSON, valid UTF-8.
    EXPECT_NE(reply.find("{\"error\":"), std::string::npos) << reply;
    ASSERT_TRUE(server.answers()) << bytes.substr(0, 40);
  }
}

TEST(Hostile, ASlowlorisIsCutOffWith408) {
  ServeProcess server;
  ASSERT_GT(server.port(), 0);
  const int fd = connect_loopback(server.port());
  const std::string request = "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUser-Agent: slow\r\n\r\n";
  std::string reply;
  const auto t0 = std::chrono::steady_clock::now();
  for (char c : request) {  // one byte a second
    send_all(fd, std::string(1, c));
    reply = read_reply(fd, 1s);
    if (!reply.empty()) break;
  }
  ::close(fd);
  EXPECT_EQ(status_of(reply), 408) << reply;
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 8s);
  EXPECT_TRUE(server.answers());
}

TEST(Hostile, AComputationStopsWhenItsClientGoesAndHoldsUpNoOther) {
  ServeProcess server;
  ASSERT_GT(server.port(), 0);
  const int a = connect_loopback(server.port()), b = connect_loopback(server.port());
  send_all(a, kSlowRequest);
  send_all(b, kSlowRequest);
  ASSERT_TRUE(children_become(server.pid(), 2, 2s));
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(status_of(exchange_raw(server.port(), "GET / HTTP/1.1\r\nConnection: close\r\n\r\n")),
            200);
  EXPECT_TRUE(server.answers());
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 1s);
  ::close(a);
  ::close(b);
  EXPECT_TRUE(children_become(server.pid(), 0, 1s));
  EXPECT_TRUE(server.answers());
}

TEST(Hostile, TooManyConnectionsAreTold503) {
  ServeProcess server;
  ASSERT_GT(server.port(), 0);
  std::vector<int> quiet;
  for (int i = 0; i < 64; ++i) quiet.push_back(connect_loopback(server.port()));
  std::this_thread::sleep_for(200ms);
  const std::string refused =
      exchange_raw(server.port(), "GET / HTTP/1.1\r\nConnection: close\r\n\r\n", 2s);
  EXPECT_EQ(status_of(refused), 503) << refused;
  for (int fd : quiet) ::close(fd);
  std::this_thread::sleep_for(200ms);
  EXPECT_TRUE(server.answers());
}

}  // namespace
