// USRBIN: reading by form, detector choice, bin geometry.
#include "armando/fluka/usrbin.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>

#include "armando/error.hpp"
#include "usrbin_detail.hpp"

namespace armando::fluka {

Mesh Detector::mesh() const {
  switch (type % 10) {
    case 0:
      return Mesh::cartesian;
    case 1:
      return Mesh::cylindrical;
    default:
      return Mesh::other;
  }
}

double Detector::bin_volume(int ix, int iy, int iz) const {
  if (mesh() != Mesh::cylindrical) return x.width() * y.width() * z.width();
  const double r1 = x.low + ix * x.width(), r2 = r1 + x.width();
  const double dphi = y.n == 1 ? 2 * std::numbers::pi : y.width();
  (void)iy, (void)iz;
  return 0.5 * (r2 * r2 - r1 * r1) * dphi * z.width();
}

double Detector::integral() const {
  double s = 0;
  for (int iz = 0; iz < z.n; ++iz)
    for (int iy = 0; iy < y.n; ++iy)
      for (int ix = 0; ix < x.n; ++ix) s += values[index(ix, iy, iz)] * bin_volume(ix, iy, iz);
  return s;
}

const Detector& Usrbin::detector(const std::string& choice, const std::string& file) const {
  if (choice.empty()) {
    if (detectors.size() == 1) return detectors.front();
  } else {
    for (const auto& d : detectors)
      if (d.name == choice || std::to_string(d.number) == choice) return d;
  }
  std::string known;
  for (const auto& d : detectors)
    known += (known.empty() ? "" : ", ") + std::to_string(d.number) + " \"" + d.name + "\"";
  throw InputError(file + ": " +
                   (choice.empty()
                        ? std::string("the file holds ") + std::to_string(detectors.size()) +
                              " binnings: choose one by number or name"
                        : "no binning numbered or named '" + choice + "'") +
                   "; binnings: " + known);
}

void detail::check_detector_shape(const Detector& d,
                                  const std::function<void(const std::string&)>& fail) {
  const char* names[3] = {"x", "y", "z"};
  if (d.mesh() == Mesh::cylindrical) names[0] = "R", names[1] = "phi";
  const BinAxis* axes[3] = {&d.x, &d.y, &d.z};
  double total = 1;
  for (int k = 0; k < 3; ++k) {
    const BinAxis& a = *axes[k];
    if (a.n < 1 || a.n > 100000000)
      fail("binning " + std::to_string(d.number) + " has " + std::to_string(a.n) + " " + names[k] +
           " bins (must be 1 or more)");
    total *= a.n;
    // An R-Z binning (NY = 1) keeps other numbers in its phi limits.
    const bool spatial =
        d.mesh() != Mesh::other && !(d.mesh() == Mesh::cylindrical && k == 1 && a.n == 1);
    if (spatial && (!std::isfinite(a.low) || !std::isfinite(a.high) || !(a.high > a.low)))
      fail("binning " + std::to_string(d.number) + " has " + names[k] + " from " +
           std::to_string(a.low) + " to " + std::to_string(a.high) + " (needs low < high)");
  }
  if (total > 1e9)
    fail("binning " + std::to_string(d.number) + " has " + std::to_string(total) +
         " bins, more than this reader accepts (1e9)");
  if (d.mesh() == Mesh::cylindrical && d.x.low < 0)
    fail("binning " + std::to_string(d.number) + " is R-Phi-Z with R from " +
         std::to_string(d.x.low) + " (R must be >= 0)");
}

void detail::snap_phi(Detector& d) {
  if (d.mesh() != Mesh::cylindrical || d.y.n == 1) return;
  for (double* v : {&d.y.low, &d.y.high})
    for (double exact : {-std::numbers::pi, 0.0, std::numbers::pi, 2 * std::numbers::pi})
      if (std::abs(*v - exact) < 1e-4) *v = exact;
}

Usrbin parse_usrbin(std::string_view bytes, const std::string& file_name) {
  if (bytes.empty()) throw InputError(file_name + ": empty file: not a USRBIN binning");
  if (detail::looks_binary(bytes)) return detail::parse_binary(bytes, file_name);
  return detail::parse_text(bytes, file_name);
}

Usrbin read_usrbin(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open the FLUKA binning file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_usrbin(bytes, file.string());
}

}  // namespace armando::fluka
