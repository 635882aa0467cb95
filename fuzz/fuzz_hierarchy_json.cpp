// Hierarchy JSON on arbitrary bytes: read, then verified exactly with the
// kernel the file asks for. A malformed or invalid hierarchy must be refused
// or judged invalid, never crash the verifier.
#include "fuzz_input.h"

#include <polyblend/handover.h>
#include <polyblend/hierarchy/verify_hierarchy.h>
#include <polyblend/io/hierarchy_json.h>

namespace {

template <class Traits>
void verify(const polyblend::Hierarchy_document& doc) {
  polyblend::verify_hierarchy<Traits>(doc.topology, polyblend::points_of<Traits>(doc));
}

}  // namespace

void polyblend_fuzz::hierarchy_json(const std::uint8_t* data, std::size_t size) {
  refusals_are_fine([&] {
    auto in = as_stream(data, size);
    const polyblend::Hierarchy_document doc = polyblend::read_hierarchy_json(in, "fuzz.json");
    if (doc.has_rational_coordinates())
      verify<polyblend::Epeck_hierarchy_traits>(doc);
    else
      verify<polyblend::Epick_hierarchy_traits>(doc);
  });
}

POLYBLEND_FUZZ_TARGET(hierarchy_json)
