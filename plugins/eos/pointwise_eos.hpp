// Shared by the equations of state of this library: the parameters every material has
// (reference density, tensile limit, viscosity) and the loop over a material's particles.
//
// A model derives from PointwiseEos<Model> and provides
//   bool raw_state(double rho, double e, double& p, double& c2) const;
// giving the model's own pressure and the squared sound speed from the thermodynamic
// derivative, both before the tensile clamp; false means the state lies outside the model's
// range, and then the model's `[[noreturn]] void reject(double rho, double e) const` throws.
// A density that is not positive (or NaN) is rejected here for every model, naming
// Model::config_name.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "armando/eos.hpp"
#include "armando/error.hpp"
#include "armando/params.hpp"

namespace armando::eos_support {

// No tensile limit unless the case sets one. A finite sentinel rather than -inf, so that the
// value prints and round-trips through YAML and the command line.
inline constexpr double no_min_pressure = -1e300;

inline ParamSpec min_pressure_spec() {
  return ParamSpec::real("min_pressure", "Pa",
                         "tensile limit: p = max(p, min_pressure); -1e300 means none")
      .def(no_min_pressure);
}
inline ParamSpec viscosity_spec() {
  return ParamSpec::real("viscosity", "Pa s", "dynamic viscosity").def(0.0).at_least(0.0);
}
inline ParamSpec rho0_spec() {
  return ParamSpec::real("rho0", "kg/m^3", "reference density").positive();
}

// c^2 = (dp/drho)_e + p/rho^2 (dp/de)_rho: the isentropic derivative, since de = p/rho^2 drho
// along an isentrope.
inline double sound_speed_squared(double dp_drho, double dp_de, double p, double rho) {
  return dp_drho + p / (rho * rho) * dp_de;
}

template <class Model>
class PointwiseEos : public Eos {
 public:
  static constexpr int isentrope_steps = 8;

  PointwiseEos(const Params& p, const std::string& rho0_name = "rho0")
      : rho0_(p.real(rho0_name)),
        min_pressure_(p.real("min_pressure")),
        viscosity_(p.real("viscosity")) {}

  // The sound speed comes from the unclamped model: a particle held at the tensile limit
  // still carries sound at the material's speed (and artificial viscosity needs it).
  void compute(std::span<const Index> idx, const double* rho, const double* e, double* p,
               double* c) const final {
    const Model& m = static_cast<const Model&>(*this);
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(idx.size());
    long outside = 0;
#pragma omp parallel for schedule(static) reduction(+ : outside) if (n > 4096)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
      const Index i = idx[static_cast<std::size_t>(k)];
      double pr = 0.0, c2 = 0.0;
      if (!(rho[i] > 0.0) || !m.raw_state(rho[i], e[i], pr, c2)) ++outside;
      p[i] = pr < min_pressure_ ? min_pressure_ : pr;
      c[i] = c2 > 0.0 ? std::sqrt(c2) : 0.0;
    }
    if (outside == 0) return;
    // Rare path: find the first offending particle, serially, and report it.
    for (const Index i : idx) {
      if (!(rho[i] > 0.0))
        throw ParticleError(i, "rho",
                            std::string("eos '") + Model::config_name + "': density " +
                                std::to_string(rho[i]) + " kg/m^3 is not positive");
      double pr = 0.0, c2 = 0.0;
      if (!m.raw_state(rho[i], e[i], pr, c2)) {
        try {
          m.reject(rho[i], e[i]);
        } catch (const RunError& err) {
          throw ParticleError(i, "rho, e",
                              std::string(err.what()) + " (rho = " + std::to_string(rho[i]) +
                                  " kg/m^3, e = " + std::to_string(e[i]) + " J/kg)");
        }
      }
    }
  }

  // The reference state of a condensed material: the isentrope through (rho0, e = 0),
  // de/drho = p(rho, e)/rho^2 with the model's own (unclamped) pressure, integrated by RK4
  // in isentrope_steps steps from rho0 (|de| error ~ 1e-10 of e_ref for |mu| < 0.5).
  // Cheap enough for output time (4 * isentrope_steps pressure evaluations per particle).
  void reference_energy(std::span<const Index> idx, const double* rho, double,
                        double* e_ref) const override {
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(idx.size());
#pragma omp parallel for schedule(static) if (n > 4096)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
      const Index i = idx[static_cast<std::size_t>(k)];
      e_ref[i] = isentrope_energy(rho[i]);
    }
  }

  // Energy on the isentrope through (rho0, 0) at density rho; NaN where the model has no
  // state on the way (beyond the shock EOS's Hugoniot limit, rho <= 0).
  double isentrope_energy(double rho) const {
    if (!(rho > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    const Model& m = static_cast<const Model&>(*this);
    const int steps = isentrope_steps;
    const double d = (rho - rho0_) / steps;
    bool ok = true;
    auto slope = [&](double r, double e) {
      double p = 0.0, c2 = 0.0;
      ok = m.raw_state(r, e, p, c2) && ok;
      return p / (r * r);
    };
    double e = 0.0, r = rho0_;
    for (int s = 0; s < steps; ++s) {
      const double k1 = slope(r, e);
      const double k2 = slope(r + 0.5 * d, e + 0.5 * d * k1);
      const double k3 = slope(r + 0.5 * d, e + 0.5 * d * k2);
      const double k4 = slope(r + d, e + d * k3);
      e += d / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      r = rho0_ + (s + 1) * d;
    }
    return ok ? e : std::numeric_limits<double>::quiet_NaN();
  }

  double reference_density() const final { return rho0_; }
  double min_pressure() const final { return min_pressure_; }
  double viscosity() const final { return viscosity_; }

 protected:
  double rho0_;
  double min_pressure_;
  double viscosity_;
};

}  // namespace armando::eos_support
