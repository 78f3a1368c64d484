// One request computed in a child process: it may be killed at any moment (its client hung up, its
// time is up) and it cannot take more memory than its own share, whatever the computation is.
#pragma once

#include <sys/types.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <functional>
#include <optional>
#include <string>

#include "footing/server.hpp"

namespace footing {

class Worker {
 public:
  /// The answer, or nothing when the child ended without one (it crashed, or it was too large).
  using Done = std::function<void(std::optional<ApiResponse>)>;

  explicit Worker(boost::asio::io_context& io) : pipe_(io) {}
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;
  ~Worker() { kill(); }

  /// Runs `compute` in a child process that may add at most `max_memory` bytes to what it starts
  /// with; `done` is called on the io_context's thread with its answer (at most `max_reply`
  /// bytes). False when no child can be started.
  bool start(const std::function<ApiResponse()>& compute, std::size_t max_memory,
             std::size_t max_reply, Done done);
  /// Stops the child now, if it is running; `done` is then never called.
  void kill();
  bool running() const { return pid_ > 0; }

 private:
  void read();
  void finish(std::optional<ApiResponse> answer);

  boost::asio::posix::stream_descriptor pipe_;
  pid_t pid_ = -1;
  std::string reply_;
  std::size_t max_reply_ = 0;
  Done done_;
};

}  // namespace footing
