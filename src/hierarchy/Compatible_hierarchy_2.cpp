// The default kernels' instantiations, compiled once for every user.
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>

namespace polyblend {

template class Compatible_hierarchy_2<Epick_hierarchy_traits>;
template class Compatible_hierarchy_2<Epeck_hierarchy_traits>;
template void validate_shapes<Epick_hierarchy_traits>(const std::vector<std::vector<Epick_hierarchy_traits::Point_2>>&,
                                                      const Epick_hierarchy_traits&);
template void validate_shapes<Epeck_hierarchy_traits>(const std::vector<std::vector<Epeck_hierarchy_traits::Point_2>>&,
                                                      const Epeck_hierarchy_traits&);

}  // namespace polyblend
