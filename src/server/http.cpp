// The server's HTTP reading and writing (Boost.Beast's parser and serializer, on byte strings).
#include "http.hpp"

#include <sstream>

namespace footing::http_edge {

namespace http = boost::beast::http;

RequestReader::RequestReader(const ApiLimits& limits) : limits_(limits) { reset(); }

void RequestReader::reset() {
  parser_.emplace();
  parser_->body_limit(limits_.max_body);
  parser_->header_limit(static_cast<std::uint32_t>(limits_.max_head));
  parser_->eager(true);
  request_.reset();
  refusal_.reset();
  started_ = false;
}

void RequestReader::fail(boost::beast::error_code ec) {
  if (ec == http::error::body_limit)
    refusal_ = request_too_large(limits_);
  else if (ec == http::error::header_limit)
    refusal_ = head_too_large(limits_);
  else
    refusal_ = bad_request();
}

std::size_t RequestReader::feed(std::string_view bytes) {
  std::size_t taken = 0;
  while (!done() && !failed() && taken < bytes.size()) {
    started_ = true;
    boost::beast::error_code ec;
    const std::size_t n =
        parser_->put(boost::asio::buffer(bytes.data() + taken, bytes.size() - taken), ec);
    taken += n;
    if (ec == http::error::need_more) {
      // The whole head must fit the limit, even before its end has arrived.
      if (!parser_->is_header_done() && bytes.size() - taken > limits_.max_head)
        fail(http::error::header_limit);
      break;
    }
    if (ec) {
      fail(ec);
      break;
    }
    if (parser_->is_done()) {
      const auto& req = parser_->get();
      // The API's paths carry no query or fragment (the page reads its own `?selftest`).
      const std::string_view target(req.target().data(), req.target().size());
      Request r;
      r.head = req.method() == http::verb::head;
      // HEAD is GET without the body: the same status and headers, the body's length included.
      r.method = r.head ? "GET" : std::string(req.method_string());
      r.path = std::string(target.substr(0, target.find_first_of("?#")));
      r.body = req.body();
      r.version = req.version();
      r.keep_alive = req.keep_alive();
      request_ = std::move(r);
    } else if (n == 0) {
      break;
    }
  }
  return taken;
}

void RequestReader::end() {
  if (done() || failed() || !started_) return;
  boost::beast::error_code ec;
  parser_->put_eof(ec);
  if (ec) fail(ec);
}

std::string reply_bytes(const ApiResponse& r, unsigned version, bool keep_alive, bool head) {
  http::response<http::string_body> res{static_cast<http::status>(r.status), version};
  // The answers are UTF-8; a browser is told so rather than left to guess.
  res.set(http::field::content_type, r.content_type.find(';') == std::string::npos
                                         ? r.content_type + "; charset=utf-8"
                                         : r.content_type);
  res.set(http::field::cache_control, "no-store");
  res.set("X-Content-Type-Options", "nosniff");
  if (r.status == 503) res.set(http::field::retry_after, "1");
  res.keep_alive(keep_alive);
  res.body() = r.body;
  res.prepare_payload();
  std::ostringstream out;
  if (head)
    out << res.base();
  else
    out << res;
  return std::move(out).str();
}

}  // namespace footing::http_edge

namespace footing {

std::string respond(std::string_view bytes, const ViewerBase& base, const ApiLimits& limits) {
  http_edge::RequestReader reader(limits);
  std::string out;
  for (;;) {
    bytes.remove_prefix(reader.feed(bytes));
    if (!reader.done() && !reader.failed()) {
      reader.end();  // every byte given is read: the client sends no more
      if (!reader.done() && !reader.failed()) break;
    }
    if (reader.failed()) {
      out += http_edge::reply_bytes(reader.refusal(), 11, false, false);
      break;
    }
    const http_edge::Request& r = reader.request();
    out += http_edge::reply_bytes(handle_request(r.method, r.path, r.body, base, limits), r.version,
                                  r.keep_alive, r.head);
    if (!r.keep_alive) break;
    reader.reset();
  }
  return out;
}

}  // namespace footing
