// polyblend resample: outlines from files made into corresponding shapes
// (corresponding_outlines), one .poly per input.
#include "command_support.h"
#include "commands.h"
#include "session.h"
#include "shape_files.h"

#include <polyblend/base/limits.h>
#include <polyblend/correspondence/resample.h>
#include <polyblend/io/poly.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <system_error>

namespace polyblend::cli {

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts(1);
  for (char c : text) {
    if (c == separator)
      parts.emplace_back();
    else
      parts.back() += c;
  }
  return parts;
}

CLI::ValidationError bad_keep(const std::string& item, const std::string& reason) {
  return CLI::ValidationError("--keep", "'" + item + "': " + reason);
}

// An index of --keep, in decimal digits; nine at most, so that it fits.
std::size_t parse_index(const std::string& text, const std::string& item) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos)
    throw bad_keep(item, "expected SHAPE:I,J,... of indices counted from 0, found '" + text + "'");
  return std::stoul(text);
}

// The anchor lists of the --keep items "SHAPE:I,J,...": every input needs
// exactly one, since the k-th anchors of all the shapes correspond.
std::vector<std::vector<std::size_t>> parse_keep(const std::vector<std::string>& items,
                                                 const std::vector<std::string>& inputs) {
  std::vector<std::vector<std::size_t>> anchors(inputs.size());
  std::vector<bool> given(inputs.size(), false);
  for (const std::string& item : items) {
    const std::size_t colon = item.find(':');
    if (colon == std::string::npos) throw bad_keep(item, "expected SHAPE:I,J,... (no ':')");
    const std::size_t shape = parse_index(item.substr(0, colon), item);
    if (shape >= inputs.size())
      throw bad_keep(item, "there is no shape " + std::to_string(shape) + " among the " +
                               std::to_string(inputs.size()) + " inputs (counted from 0)");
    if (given[shape]) throw bad_keep(item, "shape " + std::to_string(shape) + " has anchors already");
    given[shape] = true;
    for (const std::string& index : split(item.substr(colon + 1), ','))
      anchors[shape].push_back(parse_index(index, item));
  }
  for (std::size_t s = 0; s < inputs.size(); ++s)
    if (!given[s])
      throw CLI::ValidationError("--keep", "shape " + std::to_string(s) + " (" + inputs[s] +
                                               ") has no anchors; give one SHAPE:I,J,... per input");
  return anchors;
}

// DIR/<stem>.poly per input; refused when two inputs would share one.
std::vector<std::string> output_paths(const std::vector<std::string>& inputs, const std::string& directory) {
  std::vector<std::string> outputs;
  for (const std::string& input : inputs) {
    const std::string output = (std::filesystem::path(directory) / (stem_of(input) + ".poly")).string();
    const auto same = std::find(outputs.begin(), outputs.end(), output);
    if (same != outputs.end())
      throw CLI::ValidationError("shapes", inputs[static_cast<std::size_t>(same - outputs.begin())] + " and " + input +
                                               " would both be written to " + output);
    outputs.push_back(output);
  }
  return outputs;
}

struct Resample_command {
  std::vector<std::string> inputs;
  std::size_t n = 0;
  std::string directory;
  std::vector<std::string> keep;
  bool no_align = false;

  int run() const {
    if (n < 3) throw CLI::ValidationError("-n", "a polygon needs at least 3 vertices, not " + std::to_string(n));
    if (n > max_file_vertices)
      throw CLI::ValidationError("-n", std::to_string(n) + " vertices are more than the " +
                                           std::to_string(max_file_vertices) + " that polyblend reads of a shape");
    Correspondence_options options;
    if (!keep.empty()) options.anchors = parse_keep(keep, inputs);
    options.align_starts = !no_align;
    const std::vector<std::string> outputs = output_paths(inputs, directory);
    std::vector<Output_file> files;
    for (const std::string& output : outputs) files.push_back({"--output", output});
    refuse_overwriting(files, inputs);
    const std::vector<Shape_2d> read = read_shapes(inputs);
    if (has_rings(read)) return run_rings(read, options, outputs);
    const std::vector<Polygon_2d> outlines = outlines_of(read);
    const std::vector<Polygon_2d> shapes =
        naming_files(inputs, [&] { return corresponding_outlines(outlines, n, options); });
    create_directories(directory);
    for (std::size_t s = 0; s < shapes.size(); ++s) write_poly(outputs[s], shapes[s]);
    std::cout << "resample: " << shapes.size() << " outlines of " << n << " corresponding vertices -> " << directory
              << '\n';
    return success;
  }

  // Shapes with holes or parts: their rings matched and resampled
  // (corresponding_shapes), written as .poly files of rings.
  int run_rings(const std::vector<Shape_2d>& read, const Correspondence_options& options,
                const std::vector<std::string>& outputs) const {
    if (!keep.empty())
      throw CLI::ValidationError("--keep", "anchors name vertices of outlines, not of shapes with holes or parts");
    const std::vector<Shape_2d> shapes = naming_files(inputs, [&] { return corresponding_shapes(read, n, options); });
    create_directories(directory);
    for (std::size_t s = 0; s < shapes.size(); ++s) write_poly(outputs[s], shapes[s]);
    std::cout << "resample: " << shapes.size() << " shapes of " << shapes.front().rings.size() << " rings, " << n
              << " corresponding vertices -> " << directory << '\n';
    return success;
  }
};

}  // namespace

void add_resample(CLI::App& app, int& exit_code) {
  auto cmd = std::make_shared<Resample_command>();
  CLI::App* sub =
      app.add_subcommand("resample", "Resample outlines by arc length into corresponding shapes of N vertices");
  sub->add_option(
         "shapes", cmd->inputs,
         "Outlines (.poly, .wkt, .svg, .dat; icon.svg#id or icon.svg#N picks one outline), or shapes with holes or "
         "parts, the first one the reference")
      ->required()
      ->check(existing_shape_file);
  sub->add_option("-n,--vertices", cmd->n, "The vertex count of every output, at least 3")
      ->required()
      ->check(CLI::NonNegativeNumber);  // a negative count would wrap around
  sub->add_option("-o,--output", cmd->directory, "The directory to write DIR/<stem>.poly into, one per input")
      ->required();
  sub->add_option("--keep", cmd->keep,
                  "Anchors of one input, SHAPE:I,J,... (shape in input order, vertex indices as read, from 0); "
                  "once per input, the k-th anchors of all inputs correspond")
      ->allow_extra_args(false);
  sub->add_flag("--no-align", cmd->no_align, "Start every output at its input's vertex 0 (no alignment of the starts)");
  sub->callback([cmd, &exit_code] { exit_code = cmd->run(); });
}

}  // namespace polyblend::cli
