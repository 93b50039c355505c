// A p(rho, e), c(rho, e) table: its text layout, the checks made on load, and bilinear
// interpolation in (ln rho, ln e). The layout is documented in docs/formats/eos_table.md.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace armando::eos_support {

class EosTable {
 public:
  // Read and check `file` (InputError naming file:line on any fault). check_monotonic: p must
  // not fall with density at fixed energy, nor with energy at fixed density.
  EosTable(const std::filesystem::path& file, bool check_monotonic);

  // p and c at (rho, e); rho, e > 0. Outside the table: false unless `extrapolate`, which
  // continues the edge cell's bilinear form (a power law where values are interpolated in
  // log). Thread-safe (const, no state).
  bool lookup(double rho, double e, bool extrapolate, double& p, double& c) const;

  double rho_min() const { return rho_.front(); }
  double rho_max() const { return rho_.back(); }
  double e_min() const { return e_.front(); }
  double e_max() const { return e_.back(); }
  const std::string& name() const { return name_; }

 private:
  std::string name_;             // the file, for messages
  std::vector<double> rho_, e_;  // nodes, strictly increasing, > 0
  std::vector<double> lx_, ly_;  // ln rho, ln e
  std::vector<double> vp_, vc_;  // stored values (logs when log_p_ / log_c_), density-major
  bool log_p_ = false, log_c_ = false;
};

}  // namespace armando::eos_support
