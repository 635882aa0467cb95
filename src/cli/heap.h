// polyblend command line: the process's heap, set up for large inputs.
#ifndef POLYBLEND_SRC_CLI_HEAP_H
#define POLYBLEND_SRC_CLI_HEAP_H

namespace polyblend::cli {

/// Where the C library and the kernel allow it (glibc on Linux), reserves
/// the main heap in one piece and asks the kernel to back it with huge
/// pages (doc/performance.md, the command line): a construction of large
/// shapes touches tens of megabytes of fresh memory, and faulting it in 4 KB
/// pages costs a quarter of its time. Elsewhere, and where the reservation
/// fails, does nothing.
void reserve_heap();

}  // namespace polyblend::cli

#endif
