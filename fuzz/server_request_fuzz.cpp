// libFuzzer target: raw bytes as the viewer's server reads them from a connection, through its
// HTTP reading and the API's answers (footing::respond, no socket). Every reply must be HTTP.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "footing/server.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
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
  // Whatever came in, what goes out starts as a reply does (or is nothing, for no request).
  if (!reply.empty() && reply.rfind("HTTP/1.", 0) != 0) std::abort();
  if (reply.find(" 500 ") != std::string::npos) std::abort();
  return 0;
}
