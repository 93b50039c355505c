// libFuzzer target for the USRBIN reader (binary and text forms): any input must give a
// binning or an InputError, never a crash, a sanitizer report or another exception. Inputs
// that read are interpolated too (at a few points, inside and outside).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "armando/error.hpp"
#include "armando/fluka/binned_field.hpp"
#include "armando/fluka/usrbin.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    const armando::fluka::Usrbin u = armando::fluka::parse_usrbin(bytes, "fuzz.bnn");
    for (const auto& d : u.detectors) {
      (void)d.integral();
      if (d.mesh() == armando::fluka::Mesh::other) continue;
      const armando::fluka::BinnedField f(d, "fuzz.bnn");
      for (double x : {-1e3, -1.0, 0.0, 0.5, 1e3}) {
        (void)f.interpolate(x, 0.3 * x, 0.7 * x, false);
        (void)f.interpolate(x, -x, x, true);
        (void)f.binned(x, x, x);
      }
    }
  } catch (const armando::InputError&) {
  }
  return 0;
}
