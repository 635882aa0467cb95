#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/limits.h>
#include <polyblend/io/text_file.h>
#include "io/read_text.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <istream>

namespace polyblend {

namespace {

void write_directly(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw File_error(path + ": cannot open the file for writing");
  out << text;
  if (!out.flush()) throw File_error(path + ": writing failed");
}

// Writes all of `text` to the descriptor; false when the system refuses.
bool write_all(int fd, const std::string& text) {
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t wrote = ::write(fd, text.data() + done, text.size() - done);
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0) return false;
    done += static_cast<std::size_t>(wrote);
  }
  return true;
}

}  // namespace

void write_text_file(const std::string& path, const std::string& text) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (!error && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    return write_directly(path, text);  // /dev/null, a pipe: nothing to replace
  std::string partial = path + ".partial-XXXXXX";
  const int fd = ::mkstemp(partial.data());
  if (fd < 0) throw File_error(path + ": cannot open the file for writing");
  // mkstemp makes the file private; the new file gets the modes of any other.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  const bool written = ::fchmod(fd, 0666 & ~mask) == 0 && write_all(fd, text) && ::fsync(fd) == 0;
  const bool closed = ::close(fd) == 0;
  if (!written || !closed || std::rename(partial.c_str(), path.c_str()) != 0) {
    std::remove(partial.c_str());
    throw File_error(path + ": writing failed");
  }
}

namespace internal {

std::string read_text(std::istream& in, const std::string& source) {
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    if (text.size() + static_cast<std::size_t>(in.gcount()) > max_text_bytes)
      throw File_error(source + ": larger than " + std::to_string(max_text_bytes >> 20) +
                       " MiB, the most polyblend reads of a text file");
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
  }
  return text;
}

namespace {

// What a path that exists but is no regular file is, for the refusal.
std::string kind_of(std::filesystem::file_type type) {
  switch (type) {
    case std::filesystem::file_type::directory:
      return "a folder";
    case std::filesystem::file_type::fifo:
      return "a pipe";
    case std::filesystem::file_type::socket:
      return "a socket";
    case std::filesystem::file_type::block:
    case std::filesystem::file_type::character:
      return "a device";
    default:
      return "not a regular file";
  }
}

}  // namespace

std::ifstream open_for_reading(const std::string& path) {
  // Before opening: opening a pipe waits for a writer, and a device never ends.
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (!error && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw File_error(path + ": " + kind_of(status.type()) + ", not a file; polyblend reads regular files only");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw File_error(path + ": cannot open the file for reading");
  return in;
}

}  // namespace internal

}  // namespace polyblend
