// An input file read once, whole, up to a size limit: only regular files.
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace footing {

/// Why an input file was not read ("is a folder, not a file", "is 3000000 bytes; at most ...").
class UnreadableFile : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The bytes of the regular file at `path`, opened once and read from that one descriptor (a FIFO
/// or a device is refused without waiting on it or reading it). Throws UnreadableFile for a file
/// that cannot be opened, is not a regular file, or holds more than `max_bytes`.
std::string read_input_file(const std::filesystem::path& path, std::size_t max_bytes);

}  // namespace footing
