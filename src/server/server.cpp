// The HTTP edge of the viewer (Boost.Beast's parser over Asio, header-only). One thread does all
// the input and output and never computes: each request is computed in a child process (worker.hpp)
// while the thread goes on reading, answering and watching the other connections, so a slow
// request holds up no other, and one whose client hangs up or whose time is up is killed. A
// library compiled with TLS (cpp-httplib as Debian builds it) would load OpenSSL into every run of
// the command line: 6 ms of its 10 ms start.
#include "footing/server.hpp"

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <memory>

#include "http.hpp"
#include "worker.hpp"

namespace footing {
namespace {

namespace net = boost::asio;
using tcp = net::ip::tcp;
using boost::system::error_code;

// What every connection shares: the scenario, the limits and the counts held against them.
struct Shared {
  net::io_context& io;
  const ViewerBase& base;
  const ApiLimits& limits;
  int connections = 0;
  int workers = 0;
};

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, Shared& shared)
      : socket_(std::move(socket)),
        timer_(socket_.get_executor()),
        worker_(shared.io),
        shared_(shared),
        reader_(shared.limits),
        buffer_(shared.limits.max_head + shared.limits.max_body) {
    ++shared_.connections;
  }
  ~Session() {
    release_worker();
    --shared_.connections;
  }

  void start() { await_request(); }

 private:
  enum class State { reading, computing, writing, closed };

  // Waits for the next request: it must arrive whole in time.
  void await_request() {
    state_ = State::reading;
    arm(shared_.limits.request_time, [this] {
      if (reader_.started()) return write(request_timeout(shared_.limits), false);
      close();  // a kept-alive connection with nothing more to ask
    });
    take();
    if (state_ == State::reading) read();
  }

  // Reads what has arrived; a request read is computed, one that cannot be read is refused.
  void take() {
    const auto data = buffer_.data();
    buffer_.consume(reader_.feed({static_cast<const char*>(data.data()), data.size()}));
    if (peer_done_ && !reader_.done() && !reader_.failed()) reader_.end();
    if (reader_.failed()) return write(reader_.refusal(), false);
    if (reader_.done()) return compute();
    if (peer_done_) close();
  }

  // One read at a time, whatever the state: a request's bytes, a pipelined one's, or a hang-up.
  void read() {
    if (reading_ || peer_done_ || state_ == State::closed) return;
    const std::size_t room = buffer_.max_size() - buffer_.size();
    if (room == 0) return;  // a full buffer is read again once a request has taken from it
    reading_ = true;
    socket_.async_read_some(buffer_.prepare(std::min<std::size_t>(room, 16 * 1024)),
                            [self = shared_from_this()](error_code ec, std::size_t n) {
                              self->reading_ = false;
                              self->on_read(ec, n);
                            });
  }

  void on_read(error_code ec, std::size_t n) {
    if (state_ == State::closed) return;
    buffer_.commit(n);
    if (ec) peer_done_ = true;  // the client closed its side, reset, or the server is stopping
    switch (state_) {
      case State::reading:
        take();
        break;
      case State::computing:
        if (peer_done_) return close();  // the client has gone: its computation is stopped
        break;
      default:
        break;
    }
    read();
  }

  void compute() {
    const http_edge::Request& req = reader_.request();
    keep_alive_ = req.keep_alive;
    version_ = req.version;
    head_ = req.head;
    if (shared_.workers >= shared_.limits.max_workers)
      return write(unavailable(busy(shared_.limits.max_workers)), keep_alive_);
    state_ = State::computing;
    const Shared& s = shared_;
    const auto run = [&s, req] {
      return handle_request(req.method, req.path, req.body, s.base, s.limits);
    };
    std::weak_ptr<Session> weak = weak_from_this();
    if (!worker_.start(run, s.limits.max_memory, s.limits.max_reply,
                       [weak](std::optional<ApiResponse> answer) {
                         if (const auto self = weak.lock()) self->computed(std::move(answer));
                       }))
      return write(unavailable("the server cannot start another computation now"), false);
    ++shared_.workers;
    holds_worker_ = true;
    arm(shared_.limits.compute_time, [this] {
      worker_.kill();
      write(unavailable("the request took longer than the " +
                        std::to_string(shared_.limits.compute_time.count()) +
                        " ms one request may take"),
            false);
    });
    read();  // watches for a hang-up
  }

  static std::string busy(int workers) {
    return "the server is computing " + std::to_string(workers) +
           " requests, as many as it computes at once";
  }

  void computed(std::optional<ApiResponse> answer) {
    if (state_ != State::computing) return;
    if (!answer)
      return write(error_response(500, "internal", "internal error: the computation failed"),
                   false);
    write(*answer, keep_alive_);
  }

  void write(const ApiResponse& r, bool keep_alive) {
    state_ = State::writing;
    keep_alive_ = keep_alive;
    reply_ = http_edge::reply_bytes(r, version_, keep_alive, head_);
    arm(shared_.limits.request_time, [this] { close(); });  // a client that does not read
    net::async_write(socket_, net::buffer(reply_),
                     [self = shared_from_this()](error_code ec, std::size_t) {
                       if (self->state_ != State::writing) return;
                       self->release_worker();
                       self->reply_.clear();
                       self->reply_.shrink_to_fit();
                       if (ec || !self->keep_alive_) return self->close();
                       self->reader_.reset();
                       self->version_ = 11;
                       self->head_ = false;
                       self->await_request();
                     });
  }

  // The timer of the current state: `expired` runs if it fires before the state changes.
  template <class F>
  void arm(std::chrono::milliseconds after, F expired) {
    const int phase = ++phase_;
    timer_.expires_after(after);
    timer_.async_wait([self = shared_from_this(), phase, expired](error_code ec) {
      if (ec || self->phase_ != phase || self->state_ == State::closed) return;
      expired();
    });
  }

  void release_worker() {
    if (!holds_worker_) return;
    holds_worker_ = false;
    --shared_.workers;
  }

  void close() {
    state_ = State::closed;
    worker_.kill();
    release_worker();
    ++phase_;
    timer_.cancel();
    error_code ignored;
    socket_.shutdown(tcp::socket::shutdown_both, ignored);
    socket_.close(ignored);
  }

  tcp::socket socket_;
  net::steady_timer timer_;
  Worker worker_;
  Shared& shared_;
  http_edge::RequestReader reader_;
  boost::beast::flat_buffer buffer_;
  std::string reply_;
  State state_ = State::reading;
  int phase_ = 0;
  bool reading_ = false, peer_done_ = false, holds_worker_ = false;
  bool keep_alive_ = true, head_ = false;
  unsigned version_ = 11;
};

// More connections than the limit: told so at once, without waiting for what they send.
void refuse(tcp::socket socket, const ApiLimits& limits) {
  const std::string reply = http_edge::reply_bytes(
      unavailable("the server has " + std::to_string(limits.max_connections) +
                  " connections open, as many as it takes"),
      11, false, false);
  error_code ignored;
  socket.non_blocking(true, ignored);
  socket.write_some(net::buffer(reply), ignored);
  socket.shutdown(tcp::socket::shutdown_both, ignored);
}

// Binds the first of host's addresses that will take port; false if none does.
bool bind(tcp::acceptor& acceptor, const std::string& host, int port) {
  error_code ec;
  tcp::resolver resolver(acceptor.get_executor());
  const auto endpoints = resolver.resolve(host, std::to_string(port), tcp::resolver::passive, ec);
  if (ec) return false;
  for (const auto& entry : endpoints) {
    error_code ignored;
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

void accept(tcp::acceptor& acceptor, Shared& shared, net::steady_timer& pause) {
  acceptor.async_accept([&](error_code ec, tcp::socket socket) {
    if (!acceptor.is_open()) return;
    if (ec) {  // out of descriptors, say: try again shortly rather than spin
      pause.expires_after(std::chrono::milliseconds(50));
      pause.async_wait([&](error_code) { accept(acceptor, shared, pause); });
      return;
    }
    error_code ignored;
    socket.set_option(tcp::no_delay(true), ignored);  // a small answer goes out at once
    if (shared.connections >= shared.limits.max_connections)
      refuse(std::move(socket), shared.limits);
    else
      std::make_shared<Session>(std::move(socket), shared)->start();
    accept(acceptor, shared, pause);
  });
}

}  // namespace

bool serve(const std::string& host, int port, const ViewerBase& base,
           const std::function<void(int)>& on_listening,
           const std::function<void(std::function<void()>)>& stop, const ApiLimits& limits) {
  net::io_context io(1);
  Shared shared{io, base, limits};
  tcp::acceptor acceptor(io);
  if (!bind(acceptor, host, port)) return false;
  net::steady_timer pause(io);
  accept(acceptor, shared, pause);
  if (stop) stop([&io] { io.stop(); });
  if (on_listening) on_listening(acceptor.local_endpoint().port());
  io.run();
  return true;
}

}  // namespace footing
