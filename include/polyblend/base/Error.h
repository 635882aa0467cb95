/// \file
/// The base of every error that polyblend throws.
#ifndef POLYBLEND_ERROR_H
#define POLYBLEND_ERROR_H

#include <stdexcept>

namespace polyblend {

/// Every error that the library throws derives from Error: catch it to
/// handle them all. The derived classes keep where the problem is (shape and
/// vertex, event, file and line) and `what()` is a one-line message:
/// Invalid_input, Construction_error, File_error (Invalid_input.h),
/// Topology_error (Hierarchy_topology.h), Cancelled (Progress.h).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace polyblend

#endif
