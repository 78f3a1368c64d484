// HTTP as the viewer's server reads and writes it, apart from any socket: a reader that takes
// bytes as they come and gives a request or the answer to one it cannot read, and a reply's bytes.
#pragma once

#include <boost/beast/http.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "footing/server.hpp"

namespace footing::http_edge {

/// One request, read.
struct Request {
  std::string method, path, body;
  unsigned version = 11;
  bool keep_alive = true;
  bool head = false;  ///< HEAD: the answer's status and headers, no body
};

/// Reads one request at a time within the limits: feed() it the bytes that have arrived.
class RequestReader {
 public:
  explicit RequestReader(const ApiLimits& limits);
  /// Reads from the front of `bytes`; returns how many it took (the rest belong to a later
  /// request, or are still too few to read).
  std::size_t feed(std::string_view bytes);
  /// The client sent no more.
  void end();
  /// Whether a request is read, or the request cannot be read (then `refusal` says why).
  bool done() const { return request_.has_value(); }
  bool failed() const { return refusal_.has_value(); }
  /// Whether any byte of the request has arrived.
  bool started() const { return started_; }
  const Request& request() const { return *request_; }
  const ApiResponse& refusal() const { return *refusal_; }
  /// Starts on the next request.
  void reset();

 private:
  void fail(boost::beast::error_code ec);
  const ApiLimits& limits_;
  std::optional<boost::beast::http::request_parser<boost::beast::http::string_body>> parser_;
  std::optional<Request> request_;
  std::optional<ApiResponse> refusal_;
  bool started_ = false;
};

/// The bytes of a reply: the answer with its headers (charset, no caching, no sniffing).
std::string reply_bytes(const ApiResponse& r, unsigned version, bool keep_alive, bool head);

}  // namespace footing::http_edge
