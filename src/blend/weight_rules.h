// polyblend: the rules of groups, weights and keyframes, checked in one place
// for the library (Weight_field, Weight_track, Group_weights) and for blend
// specs, which word the same violations with their own locations.
#ifndef POLYBLEND_INTERNAL_WEIGHT_RULES_H
#define POLYBLEND_INTERNAL_WEIGHT_RULES_H

#include <polyblend/blend/Weight_field.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace polyblend {
namespace internal {

/// A broken rule: where, as indices the caller turns into its own wording,
/// and why.
struct Rule_violation {
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);  ///< no index
  std::size_t group = npos;  ///< the group concerned; npos: the groups as a whole
  std::size_t item = npos;   ///< in the checked list: the range, weight or key; npos: the list itself
  std::string reason;
};

/// Whether `groups` split the input vertices `0 .. vertex_count - 1`: each
/// group has a range, no range is reversed or out of range, no vertex is in
/// two groups or in none. `names` label the groups in reasons (by index when
/// empty). O(vertex_count + the vertices of the ranges).
std::optional<Rule_violation> check_partition(const std::vector<Vertex_group>& groups, std::size_t vertex_count,
                                              const std::vector<std::string>& names = {});

/// Whether `count` weights are `expected` finite, non-negative weights with a
/// positive finite sum; `item` is the offending weight.
std::optional<Rule_violation> check_weights(const double* weights, std::size_t count, std::size_t expected);

/// Whether the key times lie in [0, 1] and increase strictly, with at least
/// one key; `item` is the offending key. The weights are not looked at.
std::optional<Rule_violation> check_key_times(const std::vector<Weight_key>& keys);

/// The reason sigma is refused (not positive and finite), if it is.
std::optional<std::string> check_sigma(double sigma);

/// The reason epsilon is refused (not in (0, 1)), if it is.
std::optional<std::string> check_epsilon(double epsilon);

}  // namespace internal
}  // namespace polyblend

#endif
