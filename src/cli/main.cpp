#include "commands.h"
#include "heap.h"
#include "session.h"

#include <polyblend/base/Hierarchy_topology.h>
#include <polyblend/base/Invalid_input.h>
#include <polyblend/version.h>

#include <iostream>
#include <string>

int main(int argc, char** argv) {
  using namespace polyblend;
  cli::reserve_heap();
  CLI::App app{"polyblend: blend many polygonal shapes through compatible hierarchies of triangles"};
  app.set_version_flag("--version", std::string("polyblend ") + polyblend::version());
  app.require_subcommand(1);
  app.fallthrough();  // --quiet after the command's name too
  cli::add_quiet_flag(app);
  int exit_code = cli::success;
  cli::add_commands(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "polyblend: error: " << e.what() << " (see --help)\n";
    return cli::bad_input;
  } catch (const Construction_error& e) {
    std::cerr << "polyblend: error: " << e.what() << '\n';
    return cli::failure;
  } catch (const std::exception& e) {  // Invalid_input, File_error, Topology_error: the input's fault
    std::cerr << "polyblend: error: " << e.what() << '\n';
    return cli::bad_input;
  }
  // Output that did not reach its file (a full disk, a closed pipe) is a failure.
  if (!std::cout.flush()) {
    std::cerr << "polyblend: error: writing to standard output failed\n";
    return cli::failure;
  }
  return exit_code;
}
