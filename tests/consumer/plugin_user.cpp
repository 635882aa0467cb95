// Loads the plugin (at start, as a linked shared library) and calls it.
#include "plugin.h"

#include <iostream>

int main() {
  const int triangles = plugin_triangle_count();
  std::cout << "plugin: " << triangles << " triangles\n";
  return triangles > 0 ? 0 : 1;
}
