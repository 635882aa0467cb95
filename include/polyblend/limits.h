/// \file
/// The numeric range of the blend (doc/blending.md, limits).
#ifndef POLYBLEND_LIMITS_H
#define POLYBLEND_LIMITS_H

#include <cstddef>

namespace polyblend {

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
