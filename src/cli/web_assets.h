// The files of the page of `polyblend view`, embedded at build time from
// web/ (cmake/embed_files.cmake): the binary needs no files at run time, and
// the server can serve nothing but these.
#ifndef POLYBLEND_CLI_WEB_ASSETS_H
#define POLYBLEND_CLI_WEB_ASSETS_H

#include <cstddef>

namespace polyblend::cli {

/// One embedded file.
struct Web_asset {
  const char* path;           ///< the URL path, "/index.html"
  const unsigned char* data;  ///< the bytes (plus a 0 past the end)
  std::size_t size;           ///< the number of bytes
};

extern const Web_asset web_assets[];
extern const std::size_t web_asset_count;

}  // namespace polyblend::cli

#endif
