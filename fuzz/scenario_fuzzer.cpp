// libFuzzer target for the scenario loader; see fuzz/entries.hpp.
#include <cstddef>
#include <cstdint>

#include "fuzz/entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return courier::fuzz::fuzz_scenario(data, size);
}
