// Tensile failure (spall) for the strength models of this library, checked after the
// yield return: a particle fails (damage = 1) when the largest principal value of
// sigma = -p I + S exceeds `tensile_strength`, or its tension -p exceeds `spall_pressure`.
// A failed particle carries no shear and no tension from then on: S is zeroed here, and the
// stress term scales S and a negative pressure by 1 - damage. Damage is a field between 0
// and 1 so that a gradual flaw model (Grady-Kipp, Benz-Asphaug) can grow it instead.
#pragma once

#include <vector>

#include "armando/params.hpp"
#include "armando/strength.hpp"
#include "armando/symmetric_eigen.hpp"

namespace armando::strength {

class TensileFailure {
 public:
  static void declare(std::vector<ParamSpec>& specs) {
    specs.push_back(ParamSpec::real("tensile_strength", "Pa",
                                    "largest principal stress before the particle fails "
                                    "(damage 1: no tension, no shear); 0 = no limit")
                        .def(0.0)
                        .at_least(0.0));
    specs.push_back(ParamSpec::real("spall_pressure", "Pa",
                                    "tension -p at which the particle fails; 0 = no limit")
                        .def(0.0)
                        .at_least(0.0));
  }
  explicit TensileFailure(const Params& p)
      : tensile_(p.real("tensile_strength")), spall_(p.real("spall_pressure")) {}

  bool active() const { return tensile_ > 0 || spall_ > 0; }

  void apply(const StressArrays& a, Index i) const {
    if (a.damage[i] < 1.0 && fails(a, i)) a.damage[i] = 1.0;
    if (a.damage[i] >= 1.0)
      for (int k = 0; k < 6; ++k)
        if (a.s[k]) a.s[k][i] = 0.0;
  }

 private:
  bool fails(const StressArrays& a, Index i) const {
    const double p = a.p[i];
    if (spall_ > 0 && -p > spall_) return true;
    if (!(tensile_ > 0)) return false;
    const double xz = a.s[4] ? a.s[4][i] : 0.0, yz = a.s[5] ? a.s[5][i] : 0.0;
    const double m[3][3] = {
        {a.s[0][i] - p, a.s[3][i], xz}, {a.s[3][i], a.s[1][i] - p, yz}, {xz, yz, a.s[2][i] - p}};
    double lambda[3], q[3][3];
    symmetric_eigen(m, lambda, q);
    return lambda[0] > tensile_ || lambda[1] > tensile_ || lambda[2] > tensile_;
  }
  double tensile_, spall_;
};

}  // namespace armando::strength
