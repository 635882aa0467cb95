/// \file
/// The errors of the input, the construction and the files (Error.h has their base).
#ifndef POLYBLEND_INVALID_INPUT_H
#define POLYBLEND_INVALID_INPUT_H

#include <polyblend/base/Error.h>

#include <cstddef>
#include <string>

namespace polyblend {

/// Input that polyblend refuses: a shape that is not a simple polygon, shapes
/// that do not correspond, a malformed file. `shape()` and `vertex()` locate
/// the problem (`npos` when it concerns no single shape or vertex) and
/// `reason()` says what is wrong; `what()` is the full one-line message.
class Invalid_input : public Error {
 public:
  /// The shape or vertex of a problem that concerns no single one.
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  /// `what()` becomes "shape S, vertex V: reason", leaving out the parts that are `npos`.
  Invalid_input(std::size_t shape, std::size_t vertex, const std::string& reason)
      : Error(compose(shape, vertex, reason)), shape_(shape), vertex_(vertex), reason_(reason) {}

  /// The index of the offending shape in the input, or `npos`.
  std::size_t shape() const noexcept { return shape_; }
  /// The index of the offending vertex in that shape, or `npos`.
  std::size_t vertex() const noexcept { return vertex_; }
  /// What is wrong, without the location (for messages that name a file instead).
  const std::string& reason() const noexcept { return reason_; }

 private:
  static std::string compose(std::size_t shape, std::size_t vertex, const std::string& reason) {
    std::string where;
    if (shape != npos) where += "shape " + std::to_string(shape);
    if (vertex != npos) where += (where.empty() ? "" : ", ") + std::string("vertex ") + std::to_string(vertex);
    return where.empty() ? reason : where + ": " + reason;
  }
  std::size_t shape_;
  std::size_t vertex_;
  std::string reason_;
};

/// A construction that cannot finish within its limits (the cap on created
/// vertices, or no removable vertex and no corner that can be cut).
class Construction_error : public Error {
 public:
  using Error::Error;
};

/// A file that cannot be read: the message names the file and, where it
/// applies, the line or the JSON field.
class File_error : public Error {
 public:
  using Error::Error;
};

}  // namespace polyblend

#endif
