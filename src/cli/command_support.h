// What the subcommands share beyond the session: timing, the kernel flag,
// matching a hierarchy file to its shapes, writing a blend or a spec's
// pictures, and reporting what a repair did.
#ifndef POLYBLEND_CLI_COMMAND_SUPPORT_H
#define POLYBLEND_CLI_COMMAND_SUPPORT_H

#include "session.h"

#include <polyblend/blend/Blender.h>
#include <polyblend/io/hierarchy_json.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <string>
#include <vector>

namespace polyblend::cli {

/// The seconds since `start`.
double seconds_since(std::chrono::steady_clock::time_point start);

/// Checks that a shape file exists: the file part of a name such as
/// "icons.svg#heart" (split_shape_file_name).
extern const CLI::Validator existing_shape_file;

/// Refuses a --kernel other than epick and epeck.
void require_kernel(const std::string& kernel);

/// Why level 0 of a hierarchy file is not exactly the shapes read from
/// `paths` (empty when it is).
std::string input_mismatch(const Hierarchy_document& doc, const std::vector<std::string>& paths,
                           const std::vector<Polygon_2d>& shapes);

/// Why shapes with any holes and parts are not the hierarchy's level 0:
/// their rings differ from the hierarchy's, or their points do
/// (input_mismatch); empty when they are.
std::string shapes_mismatch(const Hierarchy_document& doc, const std::vector<std::string>& paths,
                            const std::vector<Shape_2d>& shapes);

/// The inputs faintly, the blend boldly, as SVG (every ring, even-odd filled).
void write_blend_svg(const std::string& path, const std::vector<Polygon_2d>& inputs, const Polygon_2d& blended);
void write_blend_svg(const std::string& path, const std::vector<Shape_2d>& inputs, const Shape_2d& blended);
/// A blend as .poly, .wkt or .svg (with its inputs), by the extension of `path`.
void write_polygon(const std::string& path, const Polygon_2d& polygon, const std::vector<Polygon_2d>& inputs);
/// A blend of shapes with holes or parts, the same way: .poly of rings,
/// a WKT POLYGON or MULTIPOLYGON, or SVG.
void write_shape(const std::string& path, const Shape_2d& shape, const std::vector<Shape_2d>& inputs);

/// Says on standard error what the repair of `what` had to do beyond pulling
/// vertices back; false when the output is not simple.
bool report_repair(const Repair_report& r, const std::string& what);

/// Creates the directory `dir` and its parents where missing (nothing for an
/// empty name); throws File_error naming it when it cannot.
void create_directories(const std::string& dir);

/// A file a command writes, with the flag that names it.
struct Output_file {
  std::string flag, path;
};

/// Refuses (exit 2, before anything is written) an output that is one of
/// `inputs`, or that another output also names: the same file by identity
/// (device and inode) when both exist, else the same absolute path, so that
/// no spelling of a path (a link, "./", "..") overwrites an input. An input
/// "icons.svg#heart" is the file icons.svg.
/// Empty paths are outputs not asked for.
void refuse_overwriting(const std::vector<Output_file>& outputs, const std::vector<std::string>& inputs);

/// --groups-svg and --weights-svg: the pictures of a spec's groups and of
/// its propagated weights.
struct Picture_flags {
  std::string groups_svg, weights_svg;
  void add_to(CLI::App* sub);
  void write(Spec_morph& session, double t) const;
  /// The two as outputs.
  std::vector<Output_file> outputs() const;
};

/// The spec file and the shape files it names.
std::vector<std::string> spec_inputs(const std::string& spec_path, const Spec_morph& session);

}  // namespace polyblend::cli

#endif
