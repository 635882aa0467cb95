#include <polyblend/version.h>

namespace polyblend {

const char* version() noexcept { return POLYBLEND_VERSION_STRING; }

}  // namespace polyblend
