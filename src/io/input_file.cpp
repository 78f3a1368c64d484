// An input file read once, whole, up to a size limit: only regular files.
#include "io/input_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace footing {
namespace {

// Closes the descriptor however the read ends.
struct Descriptor {
  int fd;
  ~Descriptor() { ::close(fd); }
};

std::string too_large(std::size_t max_bytes) {
  return fmt::format("is larger than {} bytes, the limit for this input (docs/cli.md, Limits)",
                     max_bytes);
}

}  // namespace

std::string read_input_file(const std::filesystem::path& path, std::size_t max_bytes) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; the file is then judged by its type.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) throw UnreadableFile(std::strerror(errno));
  const Descriptor d{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw UnreadableFile(std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw UnreadableFile("is a folder, not a file");
  if (!S_ISREG(st.st_mode))
    throw UnreadableFile(
        "is not a regular file (a device, a FIFO or a socket); footing reads "
        "only regular files");
  if (static_cast<std::size_t>(st.st_size) > max_bytes) throw UnreadableFile(too_large(max_bytes));
  // Read to the end, not st_size bytes: the file may grow or shrink meanwhile, and one byte past
  // the limit is enough to refuse it.
  std::string text(static_cast<std::size_t>(st.st_size) + 1, '\0');
  std::size_t got = 0;
  for (;;) {
    if (got == text.size()) {
      if (got > max_bytes) throw UnreadableFile(too_large(max_bytes));
      text.resize(std::min(max_bytes + 1, 2 * text.size() + 4096));
    }
    const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw UnreadableFile(std::strerror(errno));
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  if (got > max_bytes) throw UnreadableFile(too_large(max_bytes));
  text.resize(got);
  return text;
}

}  // namespace footing
