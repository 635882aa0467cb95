/// \file
/// The mathematical constants polyblend uses, in one place (C++17 has no
/// std::numbers).
#ifndef POLYBLEND_NUMBERS_H
#define POLYBLEND_NUMBERS_H

namespace polyblend {

/// pi, rounded to the nearest double.
constexpr double pi = 3.141592653589793238462643383279502884;

}  // namespace polyblend

#endif
