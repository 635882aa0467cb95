/// \file
/// The caps on input that keep every reader, and so every command, bounded
/// in time and memory (doc/reliability.md), and the numeric range of the
/// blend (doc/blending.md, limits).
#ifndef POLYBLEND_LIMITS_H
#define POLYBLEND_LIMITS_H

#include <cstddef>

namespace polyblend {

/// The most vertices of one shape that the readers of .poly, WKT and SVG
/// accept. A .poly file declaring more is refused at its count, before
/// anything is allocated. The cap bounds the time of what is quadratic in
/// the vertex count: the turning-function distance (`polyblend distance`,
/// and d_max on full shapes where a resampled copy folds back).
/// doc/reliability.md has the measured time and memory of a construction
/// of this size.
constexpr std::size_t max_file_vertices = 100'000;

/// The largest text the readers take in whole (hierarchy JSON, blend specs,
/// WKT, SVG files): a parsed JSON tree takes about ten times its text.
constexpr std::size_t max_text_bytes = std::size_t{256} << 20;

/// The deepest nesting of arrays and objects in a JSON file (hierarchy JSON
/// needs 4 levels, a blend spec 5): the parsed tree is copied recursively.
constexpr std::size_t max_json_depth = 64;

/// The deepest nesting of elements an SVG document may have: the reader
/// walks the element tree recursively.
constexpr std::size_t max_svg_depth = 256;

/// The most members of one JSON object: an object that keeps its members in
/// file order finds a key by a linear search, so many members would take
/// quadratic time.
constexpr std::size_t max_json_object_members = 10'000;

/// The most frames a morph renders (a spec's `frames`, `--frames`,
/// `--strip`): every frame is kept until the output is written.
constexpr std::size_t max_frames = 10'000;

/// The most shapes a set may have (a spec's `shapes`, the shape files of a
/// command): a construction tests every removal in every shape, and the
/// view and the morph keep them all.
constexpr std::size_t max_shapes = 1024;

/// d_max is the largest distance over every pair of shapes up to this many
/// shapes; beyond, it measures the pairs that its bounds leave within a
/// budget linear in the shape count, and where the budget runs out the
/// value is at least half of the largest distance (largest_turning_distance).
constexpr std::size_t exact_d_max_shapes = 16;

/// The largest coordinate magnitude that the blend takes: its edge lengths
/// square differences of coordinates and its triangle heights multiply four
/// lengths, in doubles (doc/blending.md, limits). Numeric_hierarchy refuses
/// larger coordinates.
constexpr double max_blend_coordinate = 1e75;

/// The shortest triangle base that the blend takes, for the same reason at
/// the other end of the range: products of shorter lengths underflow.
/// Numeric_hierarchy refuses shapes with a shorter triangle base.
constexpr double min_blend_length = 1e-75;

}  // namespace polyblend

#endif
