// A source for the tests of the heating rule and the deposited-energy total: a uniform power
// density q [W/m^3] from t_start to t_end (a stand-in for the beam sources; it adds power
// only when `heats` is true, so a case can hold a source that never heats).
#include <algorithm>

#include "armando/source.hpp"

namespace armando_test {

class TestPowerSource final : public armando::Source {
 public:
  static std::vector<armando::ParamSpec> parameters() {
    using armando::ParamSpec;
    return {ParamSpec::real("q", "W/m^3", "power density").def(0.0),
            ParamSpec::real("t_start", "s", "start of the deposit").def(0.0),
            ParamSpec::real("t_end", "s", "end of the deposit").def(1e300),
            ParamSpec::boolean("heats", "whether add_power adds anything").def(true)};
  }
  TestPowerSource(const armando::Params& p, const armando::ModelContext&)
      : q_(p.real("q")), t0_(p.real("t_start")), t1_(p.real("t_end")), heats_(p.boolean("heats")) {}

  bool adds_heating_power() const override { return heats_; }
  // The power at t, not the window's mean (dt unused): enough for a step-wise window test.
  void add_power(const armando::ParticleSet& ps, double t, double,
                 std::span<double> q) const override {
    if (!heats_ || t < t0_ || t >= t1_) return;
    for (std::size_t i = 0; i < ps.n_real; ++i) q[i] += q_;
  }

 private:
  double q_, t0_, t1_;
  bool heats_;
};

}  // namespace armando_test

ARMANDO_REGISTER(armando_test::TestPowerSource, "test_power",
                 "uniform power density in a time window (test plugin)")
ARMANDO_PLUGIN_LIBRARY()
