// The interactive viewer's server: a small JSON API over the same documents as the command line
// (`/api/pose`, `/api/sweep`, `/api/simulate`, and the figures `/api/draw`, `/api/animate`), and
// the page, built into the binary.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace footing {

/// The scenario every request starts from (a file's YAML, or empty for the built-in default);
/// requests change it with "set": ["KEY=VALUE", ...], validated exactly like --set.
struct ViewerBase {
  std::string yaml;
  std::string source = "built-in default";
  std::filesystem::path directory;
};

/// Limits on what one request may ask.
struct ApiLimits {
  std::size_t max_body = 64 * 1024;  ///< bytes
  long max_sweep = 1000;             ///< poses in one sweep
  double max_t_end = 30;             ///< simulated seconds
  long max_samples = 5000;           ///< samples of one simulation
};

/// One answer: HTTP status, content type, body.
struct ApiResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
};

/// Answers one request (method, path, body) without any network: the server calls it, and tests
/// can. Bad input is 400 with {"error": message, "key": key}, the message the CLI would print.
ApiResponse handle_request(const std::string& method, const std::string& path,
                           const std::string& body, const ViewerBase& base,
                           const ApiLimits& limits = {});

/// The answers to a request the server cannot read: a body over the limit (413), and anything
/// else that is not HTTP it understands (400).
ApiResponse request_too_large(const ApiLimits& limits);
ApiResponse bad_request();

/// Serves until stopped: binds host:port (port 0: any free one), calls `on_listening(port)` once
/// bound, returns false if it could not bind. `stop` (if set) receives a function that stops it.
bool serve(const std::string& host, int port, const ViewerBase& base,
           const std::function<void(int)>& on_listening,
           const std::function<void(std::function<void()>)>& stop = {});

}  // namespace footing
