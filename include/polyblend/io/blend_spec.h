/// \file
/// Blend and morph specs, JSON files that say which shapes to blend
/// with which weights per group of vertices and over time (doc/weights.md).
#ifndef POLYBLEND_IO_BLEND_SPEC_H
#define POLYBLEND_IO_BLEND_SPEC_H

#include <polyblend/base/Invalid_input.h>
#include <polyblend/blend/Weight_field.h>

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

namespace polyblend {

/// The blending coefficient of a spec that does not give one (paper Fig. 10d).
constexpr double default_blend_sigma = 4.0;

/// One group of a spec: its vertices, its colour in pictures, its scaling
/// flag and its weights, either constant or keyframes (exactly one of the two
/// is non-empty).
struct Blend_spec_group {
  std::string name;                   ///< non-empty, unique in the spec
  std::vector<Vertex_range> ranges;   ///< input vertex ids, both ends included
  std::string colour;                 ///< "#rrggbb", or empty for none
  bool scaling = false;               ///< the group's scaling flag
  std::vector<double> weights;        ///< constant weights, one per shape
  std::vector<Weight_key> keyframes;  ///< weights over time, times in [0, 1] increasing

  /// Field-by-field equality.
  friend bool operator==(const Blend_spec_group& a, const Blend_spec_group& b) {
    return a.name == b.name && a.ranges == b.ranges && a.colour == b.colour && a.scaling == b.scaling &&
           a.weights == b.weights && a.keyframes == b.keyframes;
  }
};

/// A blend (one frame) or a morph (several frames) of the shapes of one set.
/// Kernel-free: shapes are file names.
struct Blend_spec {
  std::string source;                                   ///< where the spec came from, for messages; not written
  std::string description;                              ///< free text, or empty
  std::vector<std::string> shapes;                      ///< .poly files; absolute when read from a file
  std::vector<Blend_spec_group> groups;                 ///< they split the input vertices
  Interpolation interpolation = Interpolation::linear;  ///< between keyframes
  double sigma = default_blend_sigma;                   ///< > 0
  double epsilon = default_weight_epsilon;              ///< in (0, 1)
  std::size_t frames = 1;                               ///< >= 1; frame i is at time i / (frames - 1)
  std::string output;                                   ///< where to write the result; absolute when read, or empty

  /// Field-by-field equality, `source` aside: where a spec came from does not change it.
  friend bool operator==(const Blend_spec& a, const Blend_spec& b) {
    return a.description == b.description && a.shapes == b.shapes && a.groups == b.groups &&
           a.interpolation == b.interpolation && a.sigma == b.sigma && a.epsilon == b.epsilon && a.frames == b.frames &&
           a.output == b.output;
  }
};

/// Reads a spec file and checks it completely: shape and output paths are
/// resolved against the spec's directory, the shape files must exist and are
/// read for their vertex count, then `validate_against` runs. Throws
/// File_error naming the file and the JSON path of the bad field, e.g.
/// `spec.json: groups[1].ranges[0]: vertex 250 is out of range (the shapes
/// have 200 vertices)`; errors in a shape file name that file.
Blend_spec read_blend_spec(const std::string& path);

/// Reads a spec from a stream; `source` names it in messages and its
/// directory is the one relative paths are resolved against.
Blend_spec read_blend_spec(std::istream& in, const std::string& source);

/// Checks the values of a spec against shapes of `vertex_count` vertices and
/// `shape_count` shapes: group names, colours, vertex ranges (the groups
/// must split the vertices), weights and keyframes, sigma, epsilon, frames.
/// Throws File_error naming `spec.source` and the JSON path of the field.
/// For specs made in memory; `read_blend_spec` calls it.
void validate_against(const Blend_spec& spec, std::size_t vertex_count, std::size_t shape_count);

/// Writes `spec` as JSON that `read_blend_spec` reads back to an equal spec;
/// shape and output paths are written relative to `directory` (as they are
/// when it is empty).
void write_blend_spec(std::ostream& out, const Blend_spec& spec, const std::string& directory = "");

/// Writes a spec file, with paths relative to its directory. Throws
/// File_error when it cannot be written.
void write_blend_spec(const std::string& path, const Blend_spec& spec);

/// The groups of `spec` as Weight_field takes them.
std::vector<Vertex_group> vertex_groups(const Blend_spec& spec);

/// The weights of every group of `spec` over time, one track per group.
std::vector<Weight_track> weight_tracks(const Blend_spec& spec);

/// The time of frame `frame`: frame / (frames - 1), and 0 for a single frame.
double frame_time(const Blend_spec& spec, std::size_t frame);

}  // namespace polyblend

#endif
