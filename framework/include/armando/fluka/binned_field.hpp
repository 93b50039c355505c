// A USRBIN binning as a field in space, in the file's units (cm, rad, the scored quantity).
//
// Interpolation is trilinear between bin centres (in x-y-z, or r-phi-z for R-Phi-Z): a value
// stands for its bin's centre, and between the outermost centres and the binning's edges the
// edge values hold (clamped). In R-Phi-Z, phi is periodic when the binning covers the full
// turn; with R from 0 the field near the axis blends, linearly in r, from the phi-average of
// the first ring at r = 0 (one value on the axis whatever the azimuth) to the ring's value at
// its centre. Outside the binning the value is zero, or the nearest edge value when clamped.
#pragma once

#include <array>
#include <string>

#include "armando/fluka/usrbin.hpp"

namespace armando::fluka {

class BinnedField {
 public:
  // InputError (naming `file`) for binning kinds other than Cartesian and R-Phi-Z / R-Z.
  BinnedField(const Detector& d, const std::string& file);

  bool inside(double x, double y, double z) const;
  // Trilinear between bin centres; outside the binning: 0, or clamped to the edge.
  double interpolate(double x, double y, double z, bool clamp_outside = false) const;
  // The value of the bin holding the point; 0 outside.
  double binned(double x, double y, double z) const;
  // Bin indices (ix, iy, iz) holding the point, -1 outside.
  std::array<int, 3> bin_of(double x, double y, double z) const;
  // Bin centre in Cartesian coordinates [cm].
  std::array<double, 3> centre_xyz(int ix, int iy, int iz) const;

  const Detector& detector() const { return d_; }

 private:
  // Coordinates along the binning's axes: (x, y, z) or (r, phi in [phi_lo, phi_lo + 2 pi), z).
  std::array<double, 3> local(double x, double y, double z) const;
  double value(int ix, int iy, int iz) const { return d_.values[d_.index(ix, iy, iz)]; }
  double plane(int iz, double u, double w) const;  // interpolated in the (x, y) / (r, phi) plane

  const Detector& d_;
  bool cylindrical_ = false;
  bool periodic_ = false;  // phi covers the full turn
};

}  // namespace armando::fluka
