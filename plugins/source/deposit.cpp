// A timed energy deposit without FLUKA: a specific energy [J/kg], or a temperature rise [K]
// through each material's specific heat, in a region (box, cylinder, sphere) or with a
// Gaussian profile around a point or an axis, spread in time by a deposition profile. The
// instant +200 K of the report's mercury jet is this source with a short window.
//
// Each particle's share de_i [J/kg] is fixed at the initial positions; the power handed to
// the heating term is q_i = rho_i de_i g(t), so de/dt = q/rho = de_i g(t) and a particle
// receives exactly m_i de_i over the profile.
#include <cmath>
#include <string>

#include "armando/error.hpp"
#include "armando/source.hpp"
#include "material_filter.hpp"
#include "time_profile.hpp"

namespace armando {
namespace {

class DepositSource final : public Source {
 public:
  static std::vector<ParamSpec> parameters() {
    std::vector<ParamSpec> p = {
        ParamSpec::real("specific_energy", "J/kg",
                        "energy deposited per unit mass (peak for "
                        "a Gaussian)")
            .def(0.0)
            .at_least(0.0),
        ParamSpec::real("temperature_rise", "K",
                        "temperature rise (peak for a Gaussian), through the material's "
                        "specific_heat")
            .def(0.0)
            .at_least(0.0),
        ParamSpec::choice("shape", {"box", "cylinder", "sphere", "gaussian"},
                          "region: box [lower, upper]; cylinder of `radius` about `axis` "
                          "through `centre` (`length` 0: unbounded); sphere of `radius` "
                          "about `centre`; gaussian of `sigma` about `centre` (or about the "
                          "axis through it, when `axis` is given)"),
        ParamSpec::reals("lower", "m", "box: lower corner", 3).def(std::vector<double>{0, 0, 0}),
        ParamSpec::reals("upper", "m", "box: upper corner", 3).def(std::vector<double>{0, 0, 0}),
        ParamSpec::reals("centre", "m", "cylinder, sphere, gaussian: centre", 3)
            .def(std::vector<double>{0, 0, 0}),
        ParamSpec::reals("axis", "",
                         "cylinder, gaussian: axis direction ([] for a point "
                         "Gaussian)")
            .def(std::vector<double>{}),
        ParamSpec::real("radius", "m", "cylinder, sphere: radius").def(0.0).at_least(0.0),
        ParamSpec::real("length", "m", "cylinder: length along the axis, centred (0: unbounded)")
            .def(0.0)
            .at_least(0.0),
        ParamSpec::real("sigma", "m", "gaussian: standard deviation").def(0.0).at_least(0.0),
        sources::MaterialFilter::parameter()};
    for (auto& s : sources::TimeProfile::parameters("constant")) p.push_back(std::move(s));
    return p;
  }

  DepositSource(const Params& p, const ModelContext& ctx)
      : profile_(p, ctx), materials_(p, ctx), field_name_(ctx.owner + ".specific_energy") {
    const double de = p.real("specific_energy"), dT = p.real("temperature_rise");
    if ((de > 0) == (dT > 0))
      p.fail(de > 0 ? "temperature_rise" : "specific_energy",
             "give one of specific_energy (J/kg) or temperature_rise (K), > 0");
    per_material_.assign(std::max<std::size_t>(1, ctx.materials.size()), 0.0);
    if (ctx.materials.empty() && dT > 0)
      p.fail("temperature_rise", "no material specific heat is known; use specific_energy");
    if (ctx.materials.empty()) per_material_[0] = de;
    for (int mat : materials_.indices(ctx.materials.size())) {
      const auto k = static_cast<std::size_t>(mat);
      const double cv = k < ctx.specific_heats.size() ? ctx.specific_heats[k] : 0.0;
      if (dT > 0 && !(cv > 0))
        p.fail("temperature_rise", "material '" + ctx.materials[k] +
                                       "' has no specific_heat to turn a temperature rise into "
                                       "energy (give it one, or use specific_energy)");
      per_material_[k] = dT > 0 ? cv * dT : de;
    }
    shape_ = p.string("shape");
    const auto copy3 = [&](const char* key, double* out) {
      for (int k = 0; k < 3; ++k) out[k] = p.reals(key)[static_cast<std::size_t>(k)];
    };
    copy3("lower", lower_);
    copy3("upper", upper_);
    copy3("centre", centre_);
    radius_ = p.real("radius");
    length_ = p.real("length");
    sigma_ = p.real("sigma");
    const auto& axis = p.reals("axis");
    if (!axis.empty()) {
      if (axis.size() != 3) p.fail("axis", "axis needs 3 components");
      const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
      if (!(n > 0)) p.fail("axis", "axis must not be zero");
      for (int k = 0; k < 3; ++k) axis_[k] = axis[static_cast<std::size_t>(k)] / n;
      have_axis_ = true;
    }
    if (shape_ == "box") {
      for (int k = 0; k < 3; ++k)
        if (!(upper_[k] >= lower_[k])) p.fail("upper", "box: upper must be >= lower in every axis");
    } else if (shape_ == "cylinder") {
      if (!have_axis_) p.fail("axis", "cylinder needs an axis");
      if (!(radius_ > 0)) p.fail("radius", "cylinder needs radius > 0");
    } else if (shape_ == "sphere") {
      if (!(radius_ > 0)) p.fail("radius", "sphere needs radius > 0");
    } else if (!(sigma_ > 0)) {
      p.fail("sigma", "gaussian needs sigma > 0");
    }
  }

  bool adds_heating_power() const override { return true; }

  void initialise(ParticleSet& ps) override {
    ps.add_field(field_name_, 1, "J/kg", true, false);
    double* de = ps.field(field_name_).data.data();
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      const auto mat = static_cast<std::size_t>(ps.material[i]);
      de[i] = mat < per_material_.size() && per_material_[mat] > 0
                  ? per_material_[mat] * weight(ps.x[0][i], ps.x[1][i], ps.x[2][i])
                  : 0.0;
    }
  }

  void add_power(const ParticleSet& ps, double t, double dt, std::span<double> q) const override {
    const double g = profile_.mean_over_step(t, dt);
    if (g == 0.0) return;
    if (!ps.has_field(field_name_))
      throw RunError("source 'deposit': the particles have no '" + field_name_ + "' field");
    const double* de = ps.field(field_name_).data.data();
    const double* rho = ps.rho.data();
    const std::size_t n = std::min(q.size(), ps.n_real);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) q[i] += g * rho[i] * de[i];
  }

 private:
  // Share of the deposit at x, in [0, 1].
  double weight(double x, double y, double z) const {
    const double r[3] = {x - centre_[0], y - centre_[1], z - centre_[2]};
    const double along = r[0] * axis_[0] + r[1] * axis_[1] + r[2] * axis_[2];
    double d2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    if (shape_ == "box") {
      const double p[3] = {x, y, z};
      for (int k = 0; k < 3; ++k)
        if (p[k] < lower_[k] || p[k] > upper_[k]) return 0.0;
      return 1.0;
    }
    if (shape_ == "sphere") return d2 <= radius_ * radius_ ? 1.0 : 0.0;
    if (have_axis_) d2 = std::max(0.0, d2 - along * along);  // distance from the axis
    if (shape_ == "cylinder")
      return d2 <= radius_ * radius_ && (length_ == 0 || std::abs(along) <= 0.5 * length_) ? 1.0
                                                                                           : 0.0;
    return std::exp(-0.5 * d2 / (sigma_ * sigma_));
  }

  sources::TimeProfile profile_;
  sources::MaterialFilter materials_;
  std::string field_name_;
  std::vector<double> per_material_;  // de [J/kg] by material index (0: not heated)
  std::string shape_;
  double lower_[3] = {0, 0, 0}, upper_[3] = {0, 0, 0}, centre_[3] = {0, 0, 0};
  double axis_[3] = {0, 0, 0};
  bool have_axis_ = false;
  double radius_ = 0, length_ = 0, sigma_ = 0;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::DepositSource, "deposit",
                 "timed energy deposit (specific energy or temperature rise) in a box, "
                 "cylinder, sphere or Gaussian, spread by a deposition profile")
