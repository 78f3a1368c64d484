// The HTTP edge of the viewer (Boost.Beast over Asio, header-only): every request goes to
// handle_request. One io_context, a few threads; a connection reads a request, answers it, and
// stays open while the client keeps it alive. A library compiled with TLS (cpp-httplib as Debian
// builds it) would load OpenSSL into every run of the command line: 6 ms of its 10 ms start.
#include "footing/server.hpp"

#include <algorithm>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <chrono>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

namespace footing {
namespace {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = net::ip::tcp;

// A client that sends or reads nothing for this long is dropped.
constexpr auto kIdle = std::chrono::seconds(5);
// Request line and headers; a longer head is a bad request.
constexpr std::uint32_t kHeadLimit = 16 * 1024;

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, const ViewerBase& base, const ApiLimits& limits)
      : stream_(std::move(socket)), base_(base), limits_(limits) {}

  void read() {
    parser_.emplace();
    parser_->body_limit(limits_.max_body);
    parser_->header_limit(kHeadLimit);
    stream_.expires_after(kIdle);
    http::async_read(
        stream_, buffer_, *parser_,
        [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

 private:
  void on_read(beast::error_code ec) {
    if (ec == http::error::body_limit) return write(request_too_large(limits_), 11, false);
    if (ec && ec.category() == beast::http::make_error_code(http::error::bad_target).category() &&
        ec != http::error::end_of_stream)
      return write(bad_request(), 11, false);
    if (ec) return close();  // the client left, went quiet, or the server is stopping
    const auto& req = parser_->get();
    // The API's paths carry no query or fragment (the page reads its own `?selftest`).
    const std::string_view target(req.target().data(), req.target().size());
    const std::string path(target.substr(0, target.find_first_of("?#")));
    // HEAD is GET without the body: the same status and headers, the body's length included.
    const bool head = req.method() == http::verb::head;
    write(handle_request(head ? "GET" : std::string(req.method_string()), path, req.body(), base_,
                         limits_),
          req.version(), req.keep_alive(), head);
  }

  void write(const ApiResponse& r, unsigned version, bool keep_alive, bool head = false) {
    response_ = {static_cast<http::status>(r.status), version};
    // The answers are UTF-8; a browser is told so rather than left to guess.
    response_.set(http::field::content_type, r.content_type.find(';') == std::string::npos
                                                 ? r.content_type + "; charset=utf-8"
                                                 : r.content_type);
    response_.set(http::field::cache_control, "no-store");
    response_.set("X-Content-Type-Options", "nosniff");
    response_.keep_alive(keep_alive);
    response_.body() = r.body;
    response_.prepare_payload();
    stream_.expires_after(kIdle);
    const auto then = [self = shared_from_this(), keep_alive](beast::error_code ec, std::size_t) {
      if (ec || !keep_alive) return self->close();
      self->read();
    };
    serializer_.emplace(response_);
    if (head)
      http::async_write_header(stream_, *serializer_, then);
    else
      http::async_write(stream_, *serializer_, then);
  }

  void close() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  http::response<http::string_body> response_;
  std::optional<http::response_serializer<http::string_body>> serializer_;  // writes response_
  const ViewerBase& base_;
  const ApiLimits& limits_;
};

// Binds the first of host's addresses that will take port; false if none does.
bool bind(tcp::acceptor& acceptor, const std::string& host, int port) {
  beast::error_code ec;
  tcp::resolver resolver(acceptor.get_executor());
  const auto endpoints = resolver.resolve(host, std::to_string(port), tcp::resolver::passive, ec);
  if (ec) return false;
  for (const auto& entry : endpoints) {
    beast::error_code ignored;
    acceptor.open(entry.endpoint().protocol(), ec);
    if (ec) continue;
    acceptor.set_option(net::socket_base::reuse_address(true), ignored);
    acceptor.bind(entry.endpoint(), ec);
    if (!ec) acceptor.listen(net::socket_base::max_listen_connections, ec);
    if (!ec) return true;
    acceptor.close(ignored);
  }
  return false;
}

void accept(net::io_context& io, tcp::acceptor& acceptor, const ViewerBase& base,
            const ApiLimits& limits) {
  acceptor.async_accept(net::make_strand(io), [&](beast::error_code ec, tcp::socket socket) {
    if (!ec) {
      beast::error_code ignored;
      socket.set_option(tcp::no_delay(true), ignored);  // a small answer goes out at once
      std::make_shared<Session>(std::move(socket), base, limits)->read();
    }
    if (acceptor.is_open()) accept(io, acceptor, base, limits);
  });
}

}  // namespace

bool serve(const std::string& host, int port, const ViewerBase& base,
           const std::function<void(int)>& on_listening,
           const std::function<void(std::function<void()>)>& stop) {
  net::io_context io;
  tcp::acceptor acceptor(io);
  if (!bind(acceptor, host, port)) return false;
  const ApiLimits limits;
  accept(io, acceptor, base, limits);
  if (stop) stop([&io] { io.stop(); });
  if (on_listening) on_listening(acceptor.local_endpoint().port());
  // A slow answer (a long simulation) holds one thread; the others keep answering.
  const unsigned threads = std::clamp(std::thread::hardware_concurrency(), 2u, 8u);
  std::vector<std::thread> pool;
  for (unsigned i = 1; i < threads; ++i) pool.emplace_back([&io] { io.run(); });
  io.run();
  for (auto& t : pool) t.join();
  return true;
}

}  // namespace footing
