/// \file
/// Arc-length resampling of outlines, and corresponding outlines
/// for blending (numeric, no CGAL in this header).
#ifndef POLYBLEND_RESAMPLE_H
#define POLYBLEND_RESAMPLE_H

#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/Point_2d.h>
#include <polyblend/base/Shape_2d.h>

#include <cstddef>
#include <vector>

namespace polyblend {

/// `n` points equally spaced by arc length along the closed outline of
/// `polygon`, the first at vertex 0. The result need not be simple; it is
/// meant for measurements (such as d_max), not as a shape to blend.
Polygon_2d resample_by_arc_length(const Polygon_2d& polygon, std::size_t n);

/// How corresponding_outlines matches the outlines beyond arc length.
struct Correspondence_options {
  /// Feature vertices: empty (the default), or one list per outline of
  /// indices into that outline as given, all lists of one length K >= 1.
  /// Anchor k of every outline lands on one output index, anchor 0 on index
  /// 0. A list names its vertices in the order met going round its outline,
  /// in the outline's own direction or against it, but the same way round
  /// for every outline once they are all counterclockwise (increasing
  /// indices on outlines of one orientation do that).
  std::vector<std::vector<std::size_t>> anchors;
  /// Without anchors: start every outline after the first at the point that
  /// matches the first outline's vertex 0. false keeps every outline's own
  /// vertex 0 as its start.
  bool align_starts = true;
  /// How starts are aligned: true (the default) by the shapes where they
  /// are, the start whose evenly spaced samples lie closest to the first
  /// outline's, in the sum of squared distances over the cyclic shifts;
  /// false by the optimal shift of the turning-function distance, which
  /// ignores where the shapes are and how they are turned.
  bool align_in_place = true;
  /// For aligning starts, an outline with more vertices than this is
  /// compared through its arc-length resampling to this many vertices, which
  /// places its start to within a few spacings of that resampling (the
  /// turning-function distance takes time quadratic in the vertex counts).
  std::size_t alignment_samples = 512;
};

/// Corresponding outlines for blending: `n` vertices per outline, every
/// output counterclockwise and simple, vertex i of each corresponding to
/// vertex i of the others.
///
/// Each outline is made counterclockwise (a clockwise one is walked
/// backwards from its vertex 0) and sampled at `n` points equally spaced by
/// arc length from its start: vertex 0 for the first outline, the aligned
/// point for the others (see `Correspondence_options::align_starts`). With
/// anchors, the stretch between anchors k and k + 1 of every outline gets
/// the same number of samples, in proportion to its mean share of the
/// perimeters, and anchor k is exactly a sample.
///
/// Where spacing samples evenly cuts a corner so that the outline crosses
/// itself, samples at the crossing are moved, one chord at a time, onto the
/// original vertex farthest from the chord among those it skips, keeping the
/// count `n` and the anchors; check_simple decides exactly after each move.
/// doc/correspondence.md gives the details.
///
/// Throws Invalid_input naming the shape for an outline that is not simple,
/// bad anchors, an output that stays non-simple (n too small for the shape)
/// or turns clockwise; and, with no shape, for n < 3 or
/// `alignment_samples` < 3.
std::vector<Polygon_2d> corresponding_outlines(const std::vector<Polygon_2d>& outlines, std::size_t n,
                                               const Correspondence_options& options = {});

/// Corresponding shapes of holes and parts for blending: `n` vertices in
/// all per shape, ring j of every output corresponding to ring j of the
/// first shape and nested as it is (doc/correspondence.md, Shapes with holes
/// and parts).
///
/// The parts of every shape are matched to the first shape's, and the holes
/// of matched parts to each other, by where they are: each ring's vertex
/// centroid relative to the centre of its shape's bounding box, in units of
/// the box's diagonal, paired so that the summed squared distances are
/// least. Each ring gets 3 vertices and a share of the rest in proportion to
/// its mean share of its shape's perimeter. Each group of matched rings is
/// made into corresponding outlines (corresponding_outlines with `options`),
/// and a hole then turns clockwise from the same vertex 0.
///
/// Throws Invalid_input naming the shape for a shape that is not valid
/// (check_valid), parts or holes that do not pair up in number, or an output
/// whose rings are not a valid shape (n too small for it); and, with no
/// shape, for anchors (they name vertices of one outline) or fewer than 3
/// vertices per ring.
std::vector<Shape_2d> corresponding_shapes(const std::vector<Shape_2d>& shapes, std::size_t n,
                                           const Correspondence_options& options = {});

/// Outlines ready to blend: as given when they all have one vertex count;
/// else their corresponding outlines of the largest count
/// (corresponding_outlines with default options), and `corresponded` says so.
std::vector<Polygon_2d> outlines_to_blend(std::vector<Polygon_2d> outlines, bool& corresponded);

}  // namespace polyblend

#endif
