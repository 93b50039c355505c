// libFuzzer target for the Nastran bulk data reader: any input must give a mesh or an
// InputError, never a crash, a sanitizer report or another exception.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "armando/error.hpp"
#include "armando/geometry/nastran_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  armando::geometry::NastranOptions options;
  options.allow_include = false;  // the fuzzer must not read files
  try {
    armando::geometry::parse_nastran(text, "fuzz.bdf", options);
  } catch (const armando::InputError&) {
  }
  return 0;
}
