// Probes: field values at arbitrary points, interpolated from the fluid particles with the
// case's kernel and Shepard-normalised,
//
//   f(x) = sum_j (m_j / rho_j) f_j W(x - x_j, h_j) / sum_j (m_j / rho_j) W(x - x_j, h_j),
//
// so a uniform field is returned exactly and a linear one to the SPH error. `weight` is
// the denominator (about 1 inside the fluid, small near a free surface, 0 with no particle
// in reach: then every value is NaN).
#pragma once

#include <vector>

#include "armando/kernel.hpp"
#include "armando/output_diagnostics.hpp"
#include "armando/particles.hpp"

namespace armando {

struct ProbeSample {
  double weight = 0;
  double rho = 0, p = 0, v[3] = {0, 0, 0}, e = 0;
  double temperature = 0;  // NaN when the particles have no temperature field
};

// Sample the real fluid particles [0, n_real) of `ps` (all real particles when none is fluid)
// at `points`. Parallel over points.
std::vector<ProbeSample> sample_probes(const ParticleSet& ps, const KernelTable& kernel,
                                       const std::vector<Point3>& points);

// The CSV columns of a probe file and one sample's line (with '\n').
std::string probe_header();
std::string probe_line(long step, double time, std::size_t point, const Point3& x,
                       const ProbeSample& s);

}  // namespace armando
