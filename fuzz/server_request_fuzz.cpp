// libFuzzer target: raw bytes as the viewer's server reads them from a connection, through its
// HTTP reading and the API's answers (footing::respond, no socket). Every reply must be HTTP that
// parses, and none an internal error.
#include <boost/asio/buffer.hpp>
#include <boost/beast/http.hpp>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "footing/server.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace http = boost::beast::http;
  static const footing::ViewerBase base;
  static const footing::ApiLimits limits = [] {
    footing::ApiLimits l;
    l.max_sweep = 20;  // each input answers quickly; the limits' checks are the same
    l.max_t_end = 0.5;
    l.max_samples = 50;
    return l;
  }();
  const std::string reply =
      footing::respond({reinterpret_cast<const char*>(data), size}, base, limits);
  // Each reply in turn. One to a HEAD is its head alone, its Content-Length what GET would have:
  // its head is followed by the next reply, or by nothing (no body starts as a reply does).
  std::string_view rest = reply;
  while (!rest.empty()) {
    std::size_t taken = 0;
    for (const bool head : {true, false}) {
      http::response_parser<http::string_body> parser;
      parser.eager(true);
      parser.skip(head);
      parser.body_limit(64u << 20);
      boost::beast::error_code ec;
      const std::size_t n = parser.put(boost::asio::buffer(rest.data(), rest.size()), ec);
      if (ec || !parser.is_done()) continue;
      const std::string_view after = rest.substr(n);
      if (head && parser.content_length().value_or(0) > 0 && !after.empty() &&
          !after.starts_with("HTTP/1."))
        continue;
      if (parser.get().result_int() >= 500) std::abort();
      taken = n;
      break;
    }
    if (taken == 0) std::abort();
    rest.remove_prefix(taken);
  }
  return 0;
}
