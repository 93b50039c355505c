// The lattice shapes of `particles:` regions (box, sphere, cylinder): bounding box, inside
// test and the share of the box the shape fills. Shared by the particle setup and its
// estimate, so both see one geometry.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "armando/params.hpp"

namespace armando::setup {

using Vec = std::array<double, 3>;

// A case vector of `dim` (or 3) components; in 1D/2D a component beyond the case's axes must
// be zero (a 2D case has no z: a non-zero third value is a mistake, not a default).
Vec vec3(const std::vector<double>& a, int dim, const Params& r, const std::string& key);

inline double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

struct Shape {
  Vec lo{}, hi{};
  double fill = 1.0;  // shape volume / bounding-box volume (for estimates)
  std::function<bool(const Vec&)> inside;
};

// The shape of a lattice region; InputError at the region's keys when it is ill-defined
// (missing min/max, extents that overflow a double, ...).
Shape make_shape(const Params& r, int dim);

// Lattice points along each axis of `s` for spacing dx (as doubles: a count past 2^63 must
// be refused, not wrapped). `half` is 0.5 for offset: cell.
std::array<double, 3> lattice_counts(const Shape& s, int dim, double dx, double half);

}  // namespace armando::setup
