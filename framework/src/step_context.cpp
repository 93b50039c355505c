#include "armando/step_context.hpp"

#include <algorithm>
#include <limits>

#include "armando/term.hpp"

namespace armando {

void Rates::resize(std::size_t n) {
  for (int k = 0; k < 3; ++k) {
    a[k].resize(n);
    if (drift)
      xsph[k].resize(n);
    else
      std::vector<double>().swap(xsph[k]);
  }
  dedt.resize(n);
  drhodt.resize(n);
}

void Rates::zero() {
  for (int k = 0; k < 3; ++k) {
    std::fill(a[k].begin(), a[k].end(), 0.0);
    std::fill(xsph[k].begin(), xsph[k].end(), 0.0);
  }
  std::fill(dedt.begin(), dedt.end(), 0.0);
  std::fill(drhodt.begin(), drhodt.end(), 0.0);
}

double Term::max_dt(const StepContext& ctx, const Rates& rates) const {
  (void)ctx, (void)rates;
  return std::numeric_limits<double>::infinity();
}

}  // namespace armando
