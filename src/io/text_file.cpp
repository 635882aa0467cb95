#include <polyblend/Invalid_input.h>
#include <polyblend/io/text_file.h>

#include <fstream>

namespace polyblend {

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw File_error(path + ": cannot open the file for writing");
  out << text;
  if (!out.flush()) throw File_error(path + ": writing failed");
}

}  // namespace polyblend
