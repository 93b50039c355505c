#include "armando/fluka/binned_field.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "armando/error.hpp"

namespace armando::fluka {

namespace {

constexpr double two_pi = 2 * std::numbers::pi;

// Position between bin centres: lower index and weight of the upper one, clamped at the
// edges (weight 0 on the outermost centre).
struct Bracket {
  int i0, i1;
  double f;
};

Bracket bracket(const BinAxis& a, double u) {
  const double s = (u - a.low) / a.width() - 0.5;
  if (!(s > 0)) return {0, 0, 0.0};
  if (s >= a.n - 1) return {a.n - 1, a.n - 1, 0.0};
  const int i0 = static_cast<int>(s);
  return {i0, i0 + 1, s - i0};
}

Bracket periodic_bracket(const BinAxis& a, double u) {
  double s = (u - a.low) / a.width() - 0.5;
  const double fl = std::floor(s);
  int i0 = static_cast<int>(fl) % a.n;
  if (i0 < 0) i0 += a.n;
  return {i0, (i0 + 1) % a.n, s - fl};
}

int bin_index(const BinAxis& a, double u) {
  if (u < a.low || u > a.high) return -1;
  return std::min(a.n - 1, static_cast<int>((u - a.low) / a.width()));
}

}  // namespace

BinnedField::BinnedField(const Detector& d, const std::string& file) : d_(d) {
  if (d.mesh() == Mesh::other)
    throw InputError(file + ": binning " + std::to_string(d.number) + " \"" + d.name +
                     "\" has type " + std::to_string(d.type) +
                     ", which is not interpolated (known: 0/10 Cartesian, 1/11 R-Phi-Z or R-Z)");
  if (d.values.size() != d.size())
    throw InputError(file + ": binning " + std::to_string(d.number) + " has " +
                     std::to_string(d.values.size()) + " values for " + std::to_string(d.size()) +
                     " bins");
  cylindrical_ = d.mesh() == Mesh::cylindrical;
  periodic_ = cylindrical_ && d.y.n > 1 && std::abs(d.y.high - d.y.low - two_pi) < 1e-5;
}

std::array<double, 3> BinnedField::local(double x, double y, double z) const {
  if (!cylindrical_) return {x, y, z};
  const double r = std::hypot(x, y);
  double phi = r > 0 ? std::atan2(y, x) : d_.y.low;
  if (d_.y.n > 1) {
    // Into [phi_lo, phi_lo + 2 pi): binnings from 0 to 2 pi and from -pi to pi both work.
    while (phi < d_.y.low) phi += two_pi;
    while (phi >= d_.y.low + two_pi) phi -= two_pi;
  }
  return {r, phi, z};
}

bool BinnedField::inside(double x, double y, double z) const {
  const auto [u, v, w] = local(x, y, z);
  const bool phi_ok =
      !cylindrical_ || d_.y.n == 1 || periodic_ || (v >= d_.y.low && v <= d_.y.high);
  return u >= d_.x.low && u <= d_.x.high && phi_ok &&
         (cylindrical_ || (v >= d_.y.low && v <= d_.y.high)) && w >= d_.z.low && w <= d_.z.high;
}

double BinnedField::plane(int iz, double u, double v) const {
  if (!cylindrical_) {
    const Bracket bx = bracket(d_.x, u), by = bracket(d_.y, v);
    const double a = (1 - bx.f) * value(bx.i0, by.i0, iz) + bx.f * value(bx.i1, by.i0, iz);
    const double b = (1 - bx.f) * value(bx.i0, by.i1, iz) + bx.f * value(bx.i1, by.i1, iz);
    return (1 - by.f) * a + by.f * b;
  }
  const Bracket bp = d_.y.n == 1 ? Bracket{0, 0, 0.0}
                     : periodic_ ? periodic_bracket(d_.y, v)
                                 : bracket(d_.y, v);
  auto ring = [&](int ir) {
    return (1 - bp.f) * value(ir, bp.i0, iz) + bp.f * value(ir, bp.i1, iz);
  };
  const double r0 = d_.x.centre(0);
  if (d_.x.low == 0 && u < r0) {
    // Near the axis: from the ring's phi-average at r = 0 to its value at the first centre.
    double axis = 0;
    for (int ip = 0; ip < d_.y.n; ++ip) axis += value(0, ip, iz);
    axis /= d_.y.n;
    const double f = u / r0;
    return (1 - f) * axis + f * ring(0);
  }
  const Bracket br = bracket(d_.x, u);
  return (1 - br.f) * ring(br.i0) + br.f * ring(br.i1);
}

double BinnedField::interpolate(double x, double y, double z, bool clamp_outside) const {
  if (!clamp_outside && !inside(x, y, z)) return 0.0;
  const auto [u, v, w] = local(x, y, z);
  const Bracket bz = bracket(d_.z, w);
  const double a = plane(bz.i0, u, v);
  return bz.f == 0 ? a : (1 - bz.f) * a + bz.f * plane(bz.i1, u, v);
}

std::array<int, 3> BinnedField::bin_of(double x, double y, double z) const {
  if (!inside(x, y, z)) return {-1, -1, -1};
  const auto [u, v, w] = local(x, y, z);
  const int iy = cylindrical_ && d_.y.n == 1 ? 0 : bin_index(d_.y, v);
  return {bin_index(d_.x, u), iy < 0 ? 0 : iy, bin_index(d_.z, w)};
}

double BinnedField::binned(double x, double y, double z) const {
  const auto b = bin_of(x, y, z);
  return b[0] < 0 ? 0.0 : value(b[0], b[1], b[2]);
}

std::array<double, 3> BinnedField::centre_xyz(int ix, int iy, int iz) const {
  if (!cylindrical_) return {d_.x.centre(ix), d_.y.centre(iy), d_.z.centre(iz)};
  const double r = d_.x.centre(ix);
  const double phi = d_.y.n == 1 ? 0.0 : d_.y.centre(iy);
  return {r * std::cos(phi), r * std::sin(phi), d_.z.centre(iz)};
}

}  // namespace armando::fluka
