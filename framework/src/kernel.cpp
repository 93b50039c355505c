#include "armando/kernel.hpp"

#include <cmath>
#include <stdexcept>

namespace armando {

double Kernel::W(double r, double h) const {
  return w(r / h) / std::pow(h, dim_);
}

double Kernel::dWdr(double r, double h) const {
  return dw(r / h) / std::pow(h, dim_ + 1);
}

KernelTable::KernelTable(const Kernel& k, int samples) : dim_(k.dim()), kappa_(k.support()) {
  if (samples < 16) throw std::invalid_argument("KernelTable needs at least 16 samples");
  const double dq = kappa_ / samples;
  inv_dq_ = 1.0 / dq;
  // Two extra samples so that q just below kappa interpolates inside the table.
  w_.resize(static_cast<std::size_t>(samples) + 2);
  gq_.resize(w_.size());
  for (std::size_t i = 0; i < w_.size(); ++i) {
    const double q = static_cast<double>(i) * dq;
    w_[i] = q < kappa_ ? k.w(q) : 0.0;
    // dw/q at q = 0 is the limit dw'(0); take it from a tiny q (finite for smooth kernels).
    const double qs = i == 0 ? 1e-6 * dq : q;
    gq_[i] = q < kappa_ ? k.dw(qs) / qs : 0.0;
  }
}

}  // namespace armando
