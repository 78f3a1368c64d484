// footing serve: the interactive viewer on a local web server.
#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "cli.hpp"
#include "footing/server.hpp"

namespace footing::cli {

Action add_serve(CLI::App& app) {
  struct Options {
    std::string file, host = "127.0.0.1";
    int port = 8765;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("serve", "The interactive viewer in your browser (a local web server)");
  cmd->add_option("scenario", o->file,
                  "Scenario file (YAML) the page starts from; none: the built-in default");
  cmd->add_option("--port", o->port, "Port (0: any free port)")->check(CLI::Range(0, 65535));
  cmd->add_option("--host", o->host,
                  "Address to bind (default loopback only; 0.0.0.0 exposes it to the network)");
  return [o] {
    ViewerBase base;
    if (!o->file.empty()) {
      // Read and parsed once, with the files it names: every request starts from this.
      const std::filesystem::path path(o->file);
      std::ifstream in(path);
      if (!in) throw InputError(path.string(), 0, "file", "cannot be read");
      std::stringstream text;
      text << in.rdbuf();
      base = {ScenarioSource(text.str(), path.string(), path.parent_path()), true};
    }
    (void)base.scenario.load();  // bad input is reported now, not on the first request
    const bool ok = serve(o->host, o->port, base, [&](int port) {
      fmt::print("footing: viewer at http://{}:{}/ (Ctrl-C stops it)\n", o->host, port);
      std::fflush(stdout);
    });
    if (!ok)
      throw InputError("--port " + std::to_string(o->port), 0, "--port",
                       "cannot listen there (in use, or not allowed)");
    return kOk;
  };
}

}  // namespace footing::cli
