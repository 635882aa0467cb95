#include <polyblend/hierarchy/verify_hierarchy.h>

namespace polyblend {

std::string Verification_result::message() const {
  if (valid) return "valid";
  std::string where;
  auto add = [&](const char* what, std::size_t value) {
    if (value == npos) return;
    where += (where.empty() ? "" : ", ") + std::string(what) + " " + std::to_string(value);
  };
  add("shape", shape);
  add("event", event);
  add("triangle", triangle);
  add("vertex", vertex);
  return where.empty() ? reason : where + ": " + reason;
}

template Verification_result verify_hierarchy<Epick_hierarchy_traits>(
    const Hierarchy_topology&, const std::vector<std::vector<Epick_hierarchy_traits::Point_2>>&,
    const Verification_options&, const Epick_hierarchy_traits&);
template Verification_result verify_hierarchy<Epeck_hierarchy_traits>(
    const Hierarchy_topology&, const std::vector<std::vector<Epeck_hierarchy_traits::Point_2>>&,
    const Verification_options&, const Epeck_hierarchy_traits&);

}  // namespace polyblend
