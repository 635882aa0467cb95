#include "commands.h"

namespace polyblend::cli {

void add_commands(CLI::App& app, int& exit_code) {
  add_hierarchy(app, exit_code);
  add_verify(app, exit_code);
  add_blend(app, exit_code);
  add_morph(app, exit_code);
  add_check(app, exit_code);
  add_distance(app, exit_code);
  add_stats(app, exit_code);
  add_resample(app, exit_code);
  add_eval(app, exit_code);
  add_view(app, exit_code);
}

}  // namespace polyblend::cli
