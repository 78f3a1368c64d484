// Raw HTTP over loopback sockets for the server's tests: bytes out, a reply's bytes in, and the
// child processes a server has computing.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

namespace footing::test {

/// A connected socket to 127.0.0.1:port, or -1.
inline int connect_loopback(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

inline void send_all(int fd, const std::string& bytes) {
  for (std::size_t sent = 0; sent < bytes.size();) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return;
    sent += static_cast<std::size_t>(n);
  }
}

/// What arrives on fd until one whole reply (its head and Content-Length body) is in, the peer
/// closes, or `wait` passes.
inline std::string read_reply(int fd, std::chrono::milliseconds wait) {
  std::string in;
  const auto until = std::chrono::steady_clock::now() + wait;
  for (;;) {
    const auto head_end = in.find("\r\n\r\n");
    if (head_end != std::string::npos) {
      const auto cl = in.find("Content-Length: ");
      if (cl != std::string::npos && cl < head_end &&
          in.size() >= head_end + 4 + std::stoul(in.substr(cl + 16)))
        return in;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        until - std::chrono::steady_clock::now());
    if (left.count() <= 0) return in;
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) return in;
    char buf[65536];
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) return in;
    in.append(buf, static_cast<std::size_t>(n));
  }
}

/// One request on a fresh connection: the reply's bytes.
inline std::string exchange_raw(int port, const std::string& bytes,
                                std::chrono::milliseconds wait = std::chrono::seconds(10)) {
  const int fd = connect_loopback(port);
  if (fd < 0) return "";
  send_all(fd, bytes);
  std::string reply = read_reply(fd, wait);
  ::close(fd);
  return reply;
}

/// The status of a reply's bytes, 0 if there is none.
inline int status_of(const std::string& reply) {
  if (reply.rfind("HTTP/1.1 ", 0) != 0 || reply.size() < 12) return 0;
  return std::stoi(reply.substr(9, 3));
}

/// A POST of a JSON body to path, closing after the reply.
inline std::string post(const std::string& path, const std::string& body) {
  return "POST " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n" +
         "Connection: close\r\nContent-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}

/// How many child processes `pid` has (every thread's), from /proc.
inline int children_of(pid_t pid) {
  int n = 0;
  for (const auto& task :
       std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/task")) {
    std::ifstream in(task.path() / "children");
    for (int child; in >> child;) ++n;
  }
  return n;
}

/// Waits up to `wait` for `pid` to have `n` child processes; whether it came to that.
inline bool children_become(pid_t pid, int n, std::chrono::milliseconds wait) {
  const auto until = std::chrono::steady_clock::now() + wait;
  while (children_of(pid) != n) {
    if (std::chrono::steady_clock::now() > until) return false;
    ::usleep(10000);
  }
  return true;
}

/// A request that computes for many seconds within every limit: a Fourier zig-zag of 3900
/// harmonics (near the terrain detail limit for the default robot) swept over 1000 poses.
inline const std::string kSlowRequest = post(
    "/api/sweep",
    R"({"count": 1000, "base": "default", "set": ["terrain.type=zigzag_fourier", "terrain.harmonics=3900"]})");

}  // namespace footing::test
