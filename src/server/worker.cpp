// Child processes for the server's computations: fork, a pipe back, an address-space limit.
#include "worker.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <charconv>
#include <fstream>

namespace footing {
namespace {

// The child's address space now, bytes (the first field of /proc/self/statm, in pages).
std::size_t address_space() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  statm >> pages;
  return pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

[[noreturn]] void run_child(int out, const std::function<ApiResponse()>& compute,
                            std::size_t max_memory) {
  // The child holds none of the server's sockets: a connection the server closes is closed.
  ::close_range(3, static_cast<unsigned>(out) - 1, 0);
  ::close_range(static_cast<unsigned>(out) + 1, ~0u, 0);
  const rlim_t limit = address_space() + max_memory;
  const rlimit lim{limit, limit};
  ::setrlimit(RLIMIT_AS, &lim);
  try {
    const ApiResponse r = compute();
    const std::string bytes = std::to_string(r.status) + " " + r.content_type + "\n" + r.body;
    for (std::size_t sent = 0; sent < bytes.size();) {
      const ssize_t n = ::write(out, bytes.data() + sent, bytes.size() - sent);
      if (n <= 0) ::_exit(1);
      sent += static_cast<std::size_t>(n);
    }
  } catch (...) {
    ::_exit(1);
  }
  ::_exit(0);
}

// "STATUS TYPE\nBODY", as the child wrote it.
std::optional<ApiResponse> parse_reply(const std::string& bytes) {
  const auto space = bytes.find(' '), newline = bytes.find('\n');
  if (space == std::string::npos || newline == std::string::npos || newline < space)
    return std::nullopt;
  ApiResponse r;
  if (std::from_chars(bytes.data(), bytes.data() + space, r.status).ec != std::errc{})
    return std::nullopt;
  r.content_type = bytes.substr(space + 1, newline - space - 1);
  r.body = bytes.substr(newline + 1);
  return r;
}

}  // namespace

bool Worker::start(const std::function<ApiResponse()>& compute, std::size_t max_memory,
                   std::size_t max_reply, Done done) {
  std::array<int, 2> fds{};
  if (::pipe2(fds.data(), O_CLOEXEC) != 0) return false;
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return false;
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(fds[1], compute, max_memory);
  }
  ::close(fds[1]);
  pid_ = pid;
  pipe_.assign(fds[0]);
  reply_.clear();
  max_reply_ = max_reply;
  done_ = std::move(done);
  read();
  return true;
}

void Worker::read() {
  const std::size_t chunk = 64 * 1024, at = reply_.size();
  reply_.resize(at + chunk);
  pipe_.async_read_some(boost::asio::buffer(reply_.data() + at, chunk),
                        [this, at](boost::system::error_code ec, std::size_t n) {
                          if (ec == boost::asio::error::operation_aborted || pid_ <= 0) return;
                          reply_.resize(at + n);
                          if (ec) return finish(parse_reply(reply_));  // the child is done
                          if (reply_.size() > max_reply_) return finish(std::nullopt);
                          read();
                        });
}

void Worker::finish(std::optional<ApiResponse> answer) {
  int status = 0;
  // A child that closed its end is exiting; one whose answer is too large is stopped.
  if (!answer) ::kill(pid_, SIGKILL);
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
  boost::system::error_code ignored;
  pipe_.close(ignored);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) answer.reset();
  reply_.clear();
  reply_.shrink_to_fit();
  auto done = std::move(done_);
  done_ = {};
  done(std::move(answer));
}

void Worker::kill() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  ::waitpid(pid_, nullptr, 0);
  pid_ = -1;
  boost::system::error_code ignored;
  pipe_.close(ignored);
  done_ = {};
}

}  // namespace footing
