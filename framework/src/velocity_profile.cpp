#include "velocity_profile.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "region_shape.hpp"

namespace armando {

void apply_velocity_profile(const Params& r, int dim, std::size_t first, ParticleSet& ps) {
  const std::vector<double>& s = r.reals("v_profile_s");
  const std::vector<double>& f = r.reals("v_profile_f");
  if (s.empty() && f.empty()) return;
  if (r.reals("v").empty()) r.fail("v_profile_s", "a velocity profile scales v: give v too");
  if (s.size() < 2) r.fail("v_profile_s", "needs at least two points");
  if (f.size() != s.size())
    r.fail("v_profile_f", "needs one factor per point of v_profile_s (" + std::to_string(s.size()) +
                              "), has " + std::to_string(f.size()));
  for (std::size_t k = 1; k < s.size(); ++k)
    if (!(s[k] > s[k - 1])) r.fail("v_profile_s", "positions must increase");
  setup::Vec axis = setup::vec3(r.reals("v_profile_axis"), dim, r, "v_profile_axis");
  const double norm = std::sqrt(setup::dot(axis, axis));
  if (!(norm > 0)) r.fail("v_profile_axis", "must not be zero");
  for (auto& a : axis) a /= norm;
  for (std::size_t i = first; i < ps.size(); ++i) {
    const double x = ps.x[0][i] * axis[0] + ps.x[1][i] * axis[1] + ps.x[2][i] * axis[2];
    double factor = f.front();
    if (x >= s.back()) {
      factor = f.back();
    } else if (x > s.front()) {
      std::size_t k = 1;
      while (s[k] < x) ++k;
      factor = f[k - 1] + (f[k] - f[k - 1]) * (x - s[k - 1]) / (s[k] - s[k - 1]);
    }
    for (int d = 0; d < 3; ++d) ps.v[d][i] *= factor;
  }
}

}  // namespace armando
