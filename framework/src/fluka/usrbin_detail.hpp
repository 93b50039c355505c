// Internals shared by the USRBIN binary and text readers.
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "armando/fluka/usrbin.hpp"

namespace armando::fluka::detail {

// True when the first 4 bytes are a record marker of a run header (either byte order).
bool looks_binary(std::string_view bytes);
Usrbin parse_binary(std::string_view bytes, const std::string& file);
Usrbin parse_text(std::string_view text, const std::string& file);

// Bin counts at least 1 and not absurd, finite limits with high > low, R >= 0: `fail` with
// the reason otherwise.
void check_detector_shape(const Detector& d, const std::function<void(const std::string&)>& fail);

// R-Phi-Z limits within 1e-4 rad of -pi, 0, pi or 2 pi become exactly that (float32 and
// the text's five digits round them; periodicity is decided on the exact values).
void snap_phi(Detector& d);

}  // namespace armando::fluka::detail
