// The fuzz target's seed corpus (fuzz/corpus/server_request/: requests the page sends, and ones
// that once broke the server) replayed through the same entry point: each gets well-formed HTTP.
#include <gtest/gtest.h>

#include <boost/asio/buffer.hpp>
#include <boost/beast/http.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "footing/server.hpp"

namespace {

namespace fs = std::filesystem;
namespace http = boost::beast::http;

TEST(Corpus, EveryServerRequestGetsWellFormedReplies) {
  const fs::path dir = fs::path(FOOTING_SOURCE_DIR) / "fuzz" / "corpus" / "server_request";
  const footing::ViewerBase base;
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    ++files;
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string bytes(std::istreambuf_iterator<char>(in), {});
    std::string reply;
    ASSERT_NO_THROW(reply = footing::respond(bytes, base)) << entry.path();
    ASSERT_FALSE(reply.empty()) << entry.path();
    // Each reply parses as HTTP, with a status the server gives, and a JSON body where it says so.
    std::string_view rest = reply;
    while (!rest.empty()) {
      http::response_parser<http::string_body> parser;
      parser.eager(true);
      parser.body_limit(64u << 20);
      boost::beast::error_code ec;
      const std::size_t n = parser.put(boost::asio::buffer(rest.data(), rest.size()), ec);
      if (!ec && !parser.is_done()) parser.put_eof(ec);  // a HEAD reply: the head alone
      ASSERT_FALSE(ec && !(ec == http::error::partial_message))
          << entry.path() << ": " << ec.message();
      const auto& res = parser.get();
      EXPECT_LT(res.result_int(), 500u) << entry.path();
      if (res[http::field::content_type].starts_with("application/json") && !res.body().empty()) {
        EXPECT_TRUE(nlohmann::json::accept(res.body())) << entry.path();
      }
      if (n == 0) break;
      rest.remove_prefix(n);
    }
  }
  EXPECT_GE(files, 5);
}

}  // namespace
