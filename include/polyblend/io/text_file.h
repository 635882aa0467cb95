/// \file
/// Writing whole text files with errors that name them.
#ifndef POLYBLEND_IO_TEXT_FILE_H
#define POLYBLEND_IO_TEXT_FILE_H

#include <string>

namespace polyblend {

/// Writes `text` to `path`; throws File_error naming the file when it cannot.
/// A regular file is written whole or not at all: into a new file beside
/// it, flushed to the disk, then renamed over it, so that an interrupted
/// run leaves the old file as it was. A device or a pipe is written to
/// directly.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace polyblend

#endif
