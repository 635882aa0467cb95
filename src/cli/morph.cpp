#include "command_support.h"
#include "commands.h"
#include "session.h"
#include "shape_files.h"

#include <polyblend/base/limits.h>
#include <polyblend/io/poly.h>
#include <polyblend/pictures/png.h>
#include <polyblend/pictures/svg.h>

#include <unistd.h>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace polyblend::cli {

namespace {

// The file names of numbered frames, "frames/%04d.png": the pattern has
// exactly one field %d, with an optional zero flag and a width of one or
// two digits, and "%%" for a percent sign. It is the user's text, so it is
// parsed here and never passed to printf as a format.
class Frame_names {
 public:
  explicit Frame_names(const std::string& pattern) {
    bool field = false;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
      std::string& part = field ? suffix_ : prefix_;
      if (pattern[i] != '%') {
        part += pattern[i];
      } else if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
        part += '%', ++i;
      } else {
        if (field) refuse(pattern, "more than one frame number field");
        i = parse_field(pattern, i + 1);
        field = true;
      }
    }
  }

  std::string operator()(std::size_t k) const {
    std::string number = std::to_string(k);
    if (number.size() < width_) number.insert(0, width_ - number.size(), zero_ ? '0' : ' ');
    return prefix_ + number + suffix_;
  }

 private:
  [[noreturn]] static void refuse(const std::string& pattern, const std::string& why) {
    throw CLI::ValidationError("--output", "'" + pattern + "': " + why +
                                               " (a pattern has one field %d, %4d or %04d, and %% for a percent sign)");
  }

  // The field after a '%' at `i`: [0][width]d. Returns the index of its 'd'.
  std::size_t parse_field(const std::string& pattern, std::size_t i) {
    if (i < pattern.size() && pattern[i] == '0') zero_ = true, ++i;
    const std::size_t digits = i;
    while (i < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[i])) && i - digits < 2)
      width_ = 10 * width_ + static_cast<std::size_t>(pattern[i++] - '0');
    if (i >= pattern.size() || pattern[i] != 'd') refuse(pattern, "a field other than %d");
    return i;
  }

  std::string prefix_, suffix_;
  std::size_t width_ = 0;
  bool zero_ = false;
};

struct Morph_command {
  std::string spec_path;
  std::string output;
  std::size_t strip = 0;
  std::size_t frames = 0;
  Blend_flags blending;
  Picture_flags pictures;
  Construction_flags construction;

  int run() const {
    Spec_morph session(spec_path, morph_options(construction, blending.options));
    const std::string target = output.empty() ? session.spec().output : output;
    if (target.empty()) throw CLI::ValidationError("--output", "give -o (the spec names no output)");
    std::size_t count = strip ? strip : frames ? frames : session.spec().frames;
    if (count < 2) count = 2;
    const bool numbered_files = target.find('%') != std::string::npos;
    if (numbered_files) static_cast<void>(Frame_names(target));  // refused before any frame is made
    const std::string extension = extension_of(target);
    if (numbered_files && extension != ".svg" && extension != ".png")
      throw CLI::ValidationError("--output", "numbered frames must be .svg or .png, not '" + extension + "'");
    if (!numbered_files && extension != ".svg")
      throw CLI::ValidationError("--output",
                                 "a morph goes to an animated .svg or to numbered frames (frames/%04d.png)");
    std::vector<Output_file> outputs;
    if (numbered_files) {
      const Frame_names names(target);
      for (std::size_t k = 0; k < count; ++k) outputs.push_back({"--output", names(k)});
    } else {
      outputs.push_back({"--output", target});
    }
    for (const Output_file& picture : pictures.outputs()) outputs.push_back(picture);
    refuse_overwriting(outputs, spec_inputs(spec_path, session));
    std::vector<Polygon_2d> all;
    const Progress bar = progress_bar("frames");
    bool all_simple = true;
    for (std::size_t k = 0; k < count; ++k) {
      all.push_back(session.frame(static_cast<double>(k) / static_cast<double>(count - 1)));
      all_simple &= report_repair(session.repair_report(), "frame " + std::to_string(k));
      if (bar) bar(k + 1, count);
    }
    std::vector<Polygon_2d> view = session.shapes();
    view.insert(view.end(), all.begin(), all.end());
    if (numbered_files) {
      const Frame_names names(target);
      create_directories(std::filesystem::path(names(0)).parent_path().string());  // frames/ of frames/%04d.png
      for (std::size_t k = 0; k < count; ++k) {
        const std::string file = names(k);
        if (extension == ".png")
          write_png(file, session.shapes(), all[k], view);
        else
          write_blend_svg(file, session.shapes(), all[k]);
      }
    } else if (strip) {
      std::vector<std::string> captions;
      for (std::size_t k = 0; k < count; ++k)
        captions.push_back("t = " + format_double(std::round(100.0 * k / (count - 1)) / 100));
      write_strip_svg(target, all, view, captions);
    } else {
      write_animated_svg(target, all, session.shapes(), 4.0);
    }
    pictures.write(session, 0.0);
    std::cout << "morph: " << count << " frames -> " << target << '\n';
    return all_simple ? success : failure;
  }
};

}  // namespace

void add_morph(CLI::App& app, int& exit_code) {
  auto cmd = std::make_shared<Morph_command>();
  CLI::App* sub = app.add_subcommand("morph", "Render the frames of a spec over time t in [0, 1]");
  sub->add_option("spec", cmd->spec_path, "The spec (doc/weights.md)")->required()->check(CLI::ExistingFile);
  sub->add_option("-o,--output", cmd->output,
                  "morph.svg (animated), frames/%04d.svg or frames/%04d.png (default: the spec's output)");
  // Every frame is kept until the output is written, so the count is capped.
  const CLI::Range frame_count(std::size_t{1}, max_frames);
  sub->add_option("--frames", cmd->frames, "Number of frames (default: the spec's)")->check(frame_count);
  sub->add_option("--strip", cmd->strip, "Write a film strip of N frames to the .svg output instead")
      ->check(frame_count);
  cmd->blending.add_to(sub);
  cmd->pictures.add_to(sub);
  cmd->construction.add_to(sub);
  sub->callback([cmd, &exit_code] { exit_code = cmd->run(); });
}

}  // namespace polyblend::cli
