// The HTTP edge of the viewer (cpp-httplib): every request goes to handle_request.
#include <httplib.h>

#include "footing/server.hpp"

namespace footing {

bool serve(const std::string& host, int port, const ViewerBase& base, const std::function<void(int)>& on_listening,
           const std::function<void(std::function<void()>)>& stop) {
  httplib::Server server;
  const ApiLimits limits;
  server.set_payload_max_length(limits.max_body);
  server.set_read_timeout(5, 0);
  server.set_write_timeout(5, 0);
  server.set_tcp_nodelay(true);  // headers and body go out as two writes: no Nagle wait between them
  const auto handler = [&](const httplib::Request& req, httplib::Response& res) {
    const ApiResponse r = handle_request(req.method, req.path, req.body, base, limits);
    res.status = r.status;
    // cpp-httplib compresses application/json and image/svg+xml, when the browser accepts it, with
    // brotli at its slowest setting: ~0.4 s for a 200-point sweep, all of it lost on loopback. With
    // the charset named (the answers are UTF-8) it sends them as they are.
    const std::string type =
        r.content_type.find(';') == std::string::npos ? r.content_type + "; charset=utf-8" : r.content_type;
    res.set_content(r.body, type.c_str());
    res.set_header("Cache-Control", "no-store");
    res.set_header("X-Content-Type-Options", "nosniff");
  };
  server.Get(".*", handler);
  server.Post(".*", handler);
  server.Put(".*", handler);
  server.Delete(".*", handler);
  server.set_error_handler([](const httplib::Request&, httplib::Response& res) {
    if (res.body.empty()) res.set_content("{\"error\": \"bad request\", \"key\": \"request\"}", "application/json");
  });
  const int bound = port == 0 ? server.bind_to_any_port(host) : (server.bind_to_port(host, port) ? port : -1);
  if (bound < 0) return false;
  if (stop) stop([&server] { server.stop(); });
  if (on_listening) on_listening(bound);
  return server.listen_after_bind();
}

}  // namespace footing
