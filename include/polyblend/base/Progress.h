/// \file
/// Progress reports of long computations, and their cancellation.
#ifndef POLYBLEND_PROGRESS_H
#define POLYBLEND_PROGRESS_H

#include <polyblend/base/Error.h>

#include <cstddef>
#include <functional>

namespace polyblend {

/// Told now and then how far a long computation is, as two counts that the
/// computation documents (`done` of `total` steps, or alive of input
/// vertices). It is called on the thread that started the computation.
/// Returning false asks the computation to stop: it then throws Cancelled.
using Progress = std::function<bool(std::size_t done, std::size_t total)>;

/// Thrown by a computation whose Progress returned false. It returns
/// nothing and leaves what it was given as it was.
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled by its progress callback") {}
};

namespace internal {

/// Reports to `progress`, if set, and throws Cancelled when it asks to stop.
inline void report(const Progress& progress, std::size_t done, std::size_t total) {
  if (progress && !progress(done, total)) throw Cancelled();
}

}  // namespace internal

}  // namespace polyblend

#endif
