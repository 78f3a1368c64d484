// A libFuzzer harness: the input to one entry point of entries.hpp, named by FOOTING_FUZZ_ENTRY
// (fuzz/CMakeLists.txt builds one harness per entry point from this file).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  footing::fuzz::FOOTING_FUZZ_ENTRY(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
