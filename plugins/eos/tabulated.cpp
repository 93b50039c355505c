// Tabulated equation of state: p(rho, e) and c(rho, e) read from a text table
// (docs/formats/eos_table.md), bilinear in (ln rho, ln e); values that are positive over
// the whole table are interpolated as logs too. SESAME-style tables, given in (rho, T),
// convert to this layout by inverting e(rho, T) on an energy grid per density.
// A state outside the table is a RunError naming the state and the table's range, unless
// `outside: extrapolate` continues the edge cells.
#include <memory>
#include <span>
#include <sstream>

#include "eos_table.hpp"
#include "pointwise_eos.hpp"

namespace armando {
namespace {

class TabulatedEos final : public eos_support::PointwiseEos<TabulatedEos> {
 public:
  static constexpr const char* config_name = "tabulated";

  static std::vector<ParamSpec> parameters() {
    return {ParamSpec::string("file", "table file (relative paths: from the case's folder)"),
            eos_support::rho0_spec(),
            ParamSpec::choice("outside", {"error", "extrapolate"},
                              "a state beyond the table: a run error, or the edge cells "
                              "continued")
                .def("error"),
            ParamSpec::boolean("check_monotonic", "refuse a table whose p falls with rho or with e")
                .def(true),
            eos_support::min_pressure_spec(),
            eos_support::viscosity_spec()};
  }

  TabulatedEos(const Params& p, const ModelContext& ctx)
      : PointwiseEos(p), extrapolate_(p.string("outside") == "extrapolate") {
    std::filesystem::path f = p.string("file");
    if (f.is_relative() && !ctx.case_dir.empty()) f = ctx.case_dir / f;
    table_ = std::make_shared<eos_support::EosTable>(f, p.boolean("check_monotonic"));
  }

  bool raw_state(double rho, double e, double& p, double& c2) const {
    double c = 0.0;
    if (!table_->lookup(rho, e, extrapolate_, p, c)) return false;
    c2 = c * c;
    return true;
  }

  // The table's e is positive (log axis): taken as the absolute thermal energy, as for the
  // ideal gas, so the reference state is e_ref = c_v t0 and T = e / c_v.
  void reference_energy(std::span<const Index> idx, const double*, double cv_t0,
                        double* e_ref) const override {
    for (const Index i : idx) e_ref[i] = cv_t0;
  }

  [[noreturn]] void reject(double rho, double e) const {
    std::ostringstream m;
    m.precision(10);
    m << "eos 'tabulated': state rho = " << rho << " kg/m^3, e = " << e
      << " J/kg lies outside the table " << table_->name() << " (rho " << table_->rho_min()
      << " .. " << table_->rho_max() << " kg/m^3, e " << table_->e_min() << " .. "
      << table_->e_max() << " J/kg)";
    if (!(e > 0.0))
      m << "; e must be positive (the table is in log e)";
    else
      m << "; extend the table or set outside: extrapolate";
    throw RunError(m.str());
  }

 private:
  bool extrapolate_;
  std::shared_ptr<const eos_support::EosTable> table_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::TabulatedEos, "tabulated",
                 "p(rho, e), c(rho, e) from a table, bilinear in log rho and log e")
