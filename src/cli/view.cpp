// polyblend view: the interactive blend in the browser (doc/view.md).
#include "command_support.h"
#include "commands.h"
#include "session.h"
#include "shape_files.h"
#include "view_server.h"

#include <spawn.h>
#include <sys/wait.h>
#include <iostream>
#include <memory>
#include <thread>

extern char** environ;

namespace polyblend::cli {

namespace {

struct View_command {
  std::vector<std::string> inputs;
  int port = 0;
  bool open = false;
  Construction_flags construction;
  Blend_flags blending;

  bool is_spec() const {
    return inputs.size() == 1 && inputs[0].size() > 5 && inputs[0].substr(inputs[0].size() - 5) == ".json";
  }

  std::unique_ptr<Spec_morph> session() const {
    if (is_spec()) return std::make_unique<Spec_morph>(inputs[0], morph_options(construction, blending.options));
    std::vector<Polygon_2d> shapes = shapes_to_blend(inputs);
    Blend_spec spec = uniform_spec(inputs, shapes.front().size());
    return std::make_unique<Spec_morph>(std::move(spec), std::move(shapes),
                                        morph_options(construction, blending.options));
  }

  // The system's browser, if there is one; the URL is printed either way.
  static void open_browser(const std::string& url) {
    const char* argv[] = {"xdg-open", url.c_str(), nullptr};
    pid_t pid = 0;
    if (posix_spawnp(&pid, "xdg-open", nullptr, nullptr, const_cast<char* const*>(argv), environ) != 0) {
      std::cerr << "polyblend view: no xdg-open to start a browser; open the URL yourself\n";
      return;
    }
    std::thread([pid] { waitpid(pid, nullptr, 0); }).detach();  // no zombie while the server runs
  }

  int run() const {
    const std::unique_ptr<Spec_morph> s = session();
    View_server server(*s, port);
    const Numeric_hierarchy& h = s->hierarchy();
    std::cout << "polyblend view: " << h.shape_count() << " shapes, " << h.input_vertex_count() << " vertices, "
              << h.level_count() << " levels; serving " << server.url() << " (Ctrl-C stops)" << std::endl;
    if (open) open_browser(server.url());
    server.run();
    return success;
  }
};

}  // namespace

void add_view(CLI::App& app, int& exit_code) {
  auto cmd = std::make_shared<View_command>();
  CLI::App* sub = app.add_subcommand("view", "Blend interactively in the browser: a page served on 127.0.0.1");
  sub->add_option("inputs", cmd->inputs,
                  "A spec (.json) or the shapes (.poly, .wkt, .svg, .dat; icon.svg#id or icon.svg#N picks one outline)")
      ->required()
      ->check(existing_shape_file);
  sub->add_option("--port", cmd->port, "The port on 127.0.0.1 (default: a free one)")->check(CLI::Range(0, 65535));
  sub->add_flag("--open", cmd->open, "Also open the page in the system's browser");
  cmd->blending.add_to(sub, false);
  cmd->construction.add_to(sub);
  sub->callback([cmd, &exit_code] { exit_code = cmd->run(); });
}

}  // namespace polyblend::cli
