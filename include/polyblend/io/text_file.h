/// \file
/// Writing whole text files with errors that name them.
#ifndef POLYBLEND_IO_TEXT_FILE_H
#define POLYBLEND_IO_TEXT_FILE_H

#include <string>

namespace polyblend {

/// Writes `text` to `path`; throws File_error naming the file when it cannot.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace polyblend

#endif
