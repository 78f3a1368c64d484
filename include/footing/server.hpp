// The interactive viewer's server: a small JSON API over the same documents as the command line
// (`/api/pose`, `/api/sweep`, `/api/simulate`, and the figures `/api/draw`, `/api/animate`), and
// the page, built into the binary.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

#include "footing/scenario.hpp"

namespace footing {

/// The scenario every request starts from (a file's, parsed once, or the built-in default);
/// requests change it with "set": ["KEY=VALUE", ...], validated exactly like --set.
struct ViewerBase {
  ScenarioSource scenario{"", "built-in default", {}};
  bool file = false;  ///< whether the scenario is a file's
};

/// The server's limits (docs/viewer.md): what one request may ask, and what it may take.
struct ApiLimits {
  std::size_t max_body = 64 * 1024;  ///< bytes of a request's body (413)
  std::size_t max_head = 16 * 1024;  ///< bytes of its request line and headers (431)
  long max_sweep = 1000;             ///< poses in one sweep
  double max_t_end = 30;             ///< simulated seconds
  long max_samples = 5000;           ///< samples of one simulation
  int max_connections = 64;          ///< open at once; one more is answered 503 and closed
  int max_workers = 4;               ///< requests computed at once; one more is answered 503
  /// A request must arrive whole within this of the connection's last answer (else 408); a
  /// kept-alive connection that sends nothing for this long is closed.
  std::chrono::milliseconds request_time{5000};
  /// A request's computation, after which it is stopped and answered 503.
  std::chrono::milliseconds compute_time{10000};
  std::size_t max_memory = std::size_t{512} << 20;  ///< bytes one computation may add (503)
  std::size_t max_reply = std::size_t{32} << 20;    ///< bytes of one answer (500)
};

/// One answer: HTTP status, content type, body.
struct ApiResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
};

/// Answers one request (method, path, body) without any network: the server calls it, and tests
/// can. Bad input is 400 with {"error": message, "key": key}, the message the CLI would print.
/// Throws nothing; every answer is valid UTF-8 whatever bytes the path and body hold.
ApiResponse handle_request(const std::string& method, const std::string& path,
                           const std::string& body, const ViewerBase& base,
                           const ApiLimits& limits = {});

/// The JSON error answer {"error": message, "key": key}, any byte that is not UTF-8 replaced.
ApiResponse error_response(int status, const std::string& key, const std::string& message);

/// The answers to a request the server cannot read or take: a body over the limit (413), a head
/// over the limit (431), a request that did not arrive in time (408), anything else that is not
/// HTTP it understands (400), and more than it takes at once or in time (503).
ApiResponse request_too_large(const ApiLimits& limits);
ApiResponse head_too_large(const ApiLimits& limits);
ApiResponse request_timeout(const ApiLimits& limits);
ApiResponse bad_request();
ApiResponse unavailable(const std::string& why);

/// Reads the HTTP requests at the front of `bytes` and answers each as the server would (the
/// computation in this process): the bytes of the replies. Its own reply to what cannot be read
/// ends the connection, as it does over the wire. The fuzz target and tests call it.
std::string respond(std::string_view bytes, const ViewerBase& base, const ApiLimits& limits = {});

/// Serves until stopped: binds host:port (port 0: any free one), calls `on_listening(port)` once
/// bound, returns false if it could not bind. `stop` (if set) receives a function that stops it.
/// One thread does all the input and output; each request is computed in a child process, which
/// is killed when its client hangs up or its time is up.
bool serve(const std::string& host, int port, const ViewerBase& base,
           const std::function<void(int)>& on_listening,
           const std::function<void(std::function<void()>)>& stop = {},
           const ApiLimits& limits = {});

}  // namespace footing
