// Builds the compatible hierarchies of corresponding shapes, checks them
// exactly and draws their levels.
//   build_and_verify OUT.svg A.poly B.poly ...
#include <polyblend/polyblend.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: build_and_verify OUT.svg A.poly B.poly ...\n";
    return 2;
  }
  const std::vector<polyblend::Polygon_2d> shapes = polyblend::read_shape_files({argv + 2, argv + argc});

  // Vertices are removed from all shapes at once, each removal proven safe
  // by exact predicates; the size restriction (paper 5.2) is on by default.
  const polyblend::Compatible_hierarchy_2<> hierarchy(polyblend::kernel_points(shapes));
  const polyblend::Verification_result check = polyblend::verify_hierarchy(hierarchy);

  std::cout << hierarchy.topology().triangles().size() << " triangles, " << hierarchy.level_count() << " levels, "
            << hierarchy.topology().inserted_vertex_count() << " inserted vertices: " << check.message() << '\n';
  polyblend::write_levels_svg(argv[1], hierarchy.topology(), polyblend::to_double_points(hierarchy));
  return check ? 0 : 1;
}
