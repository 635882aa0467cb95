// Peak memory of reading a hierarchy file against its size (doc/reliability.md):
//   hierarchy_json_memory FILE.json
// Reads the file with read_hierarchy_json and prints the file's size, the
// peak resident set size before and after, and their ratio.
#include <polyblend/io/hierarchy_json.h>

#include <sys/resource.h>

#include <cstdio>
#include <filesystem>

namespace {

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // Linux gives KiB
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: hierarchy_json_memory FILE.json\n");
    return 2;
  }
  const double file_mib = static_cast<double>(std::filesystem::file_size(argv[1])) / (1024.0 * 1024.0);
  const double before = peak_rss_mib();
  const polyblend::Hierarchy_document doc = polyblend::read_hierarchy_json(argv[1]);
  const double after = peak_rss_mib();
  std::printf(
      "%s: %.1f MiB, %zu shapes of %zu vertices; peak RSS %.1f MiB before reading, %.1f MiB after: %.2f x the file\n",
      argv[1], file_mib, doc.points.size(), doc.points.front().size(), before, after, (after - before) / file_mib);
  return 0;
}
