// What every fuzz target shares: the input as a stream, and the rule that a
// refusal with one of the library's own errors is a correct answer while
// anything else (another exception, a crash, undefined behaviour, a hang) is
// a bug that the fuzzer reports.
#ifndef POLYBLEND_FUZZ_INPUT_H
#define POLYBLEND_FUZZ_INPUT_H

#include <polyblend/base/Hierarchy_topology.h>
#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/Point_2d.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

namespace polyblend_fuzz {

// The targets, one per file; tests/reliability/test_fuzz_regressions.cpp replays the
// inputs the fuzzers found through them.
void poly_reader(const std::uint8_t* data, std::size_t size);
void wkt_reader(const std::uint8_t* data, std::size_t size);
void svg_path(const std::uint8_t* data, std::size_t size);
void blend_spec(const std::uint8_t* data, std::size_t size);
void hierarchy_json(const std::uint8_t* data, std::size_t size);
void construct_blend(const std::uint8_t* data, std::size_t size);
void resample(const std::uint8_t* data, std::size_t size);
void turning_distance(const std::uint8_t* data, std::size_t size);
void spec_blend(const std::uint8_t* data, std::size_t size);
void svg_document(const std::uint8_t* data, std::size_t size);
void view_request(const std::uint8_t* data, std::size_t size);
void cgal_polygon(const std::uint8_t* data, std::size_t size);

// The fuzzer's bytes read one at a time; zeros once they run out.
class Byte_source {
 public:
  Byte_source(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return at_ == size_; }
  std::uint8_t next() { return empty() ? 0 : data_[at_++]; }
  std::int8_t next_signed() { return static_cast<std::int8_t>(next()); }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

// An outline of `count` vertices on a signed-byte grid scaled by 2^(8 e),
// e the next signed byte: from subnormal to near-overflow magnitudes.
inline polyblend::Polygon_2d grid_outline(Byte_source& bytes, std::size_t count) {
  const int exponent = bytes.next_signed() * 8;
  polyblend::Polygon_2d outline;
  for (std::size_t v = 0; v < count; ++v) {
    const double x = std::ldexp(bytes.next_signed(), exponent);
    outline.push_back({x, std::ldexp(bytes.next_signed(), exponent)});
  }
  return outline;
}

// A property that must hold for every input does not: not a refusal, so it
// escapes every target (and fails the regression test that replays it).
[[noreturn]] inline void violated(const std::string& property) { throw std::logic_error(property); }

inline std::istringstream as_stream(const std::uint8_t* data, std::size_t size) {
  return std::istringstream(std::string(reinterpret_cast<const char*>(data), size));
}

// Runs `body`, accepting the library's documented refusals. Other exceptions
// escape, and libFuzzer reports the abort of the uncaught exception.
template <class Body>
void refusals_are_fine(Body body) {
  try {
    body();
  } catch (const polyblend::File_error&) {
  } catch (const polyblend::Invalid_input&) {
  } catch (const polyblend::Topology_error&) {
  } catch (const polyblend::Construction_error&) {
  }
}

}  // namespace polyblend_fuzz

// libFuzzer's entry point, calling target `name`; left out where the
// regression test calls the targets itself.
#ifdef POLYBLEND_FUZZ_REPLAY
#define POLYBLEND_FUZZ_TARGET(name)
#else
#define POLYBLEND_FUZZ_TARGET(name)                                                   \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    polyblend_fuzz::name(data, size);                                                 \
    return 0;                                                                         \
  }
#endif

#endif
