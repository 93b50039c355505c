#include "kept_rates.hpp"

#include <array>
#include <cstdint>

namespace armando {

std::vector<std::vector<double>*> kept_rates(Rates& r, bool all) {
  std::vector<std::vector<double>*> out{&r.a[0], &r.a[1], &r.a[2]};
  if (all) out.insert(out.end(), {&r.dedt, &r.drhodt});
  return out;
}

const std::string& kept_rate_name(std::size_t k) {
  static const std::array<std::string, 5> names{"rates.a0", "rates.a1", "rates.a2", "rates.dedt",
                                                "rates.drhodt"};
  return names.at(k);
}

void copy_rates(const std::vector<std::vector<double>*>& in,
                std::vector<std::vector<double>>& out) {
  out.resize(in.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    const std::size_t n = in[k]->size();
    out[k].resize(n);
    const double* src = in[k]->data();
    double* dst = out[k].data();
#pragma omp parallel for schedule(static) if (n > 65536)
    for (std::size_t i = 0; i < n; ++i) dst[i] = src[i];
  }
}

void permute_rates(const std::vector<std::vector<double>*>& arrays,
                   const std::vector<Index>& perm) {
  std::vector<double> t(perm.size());
  for (auto* a : arrays) {
    if (a->size() != perm.size()) continue;
    const double* src = a->data();
#pragma omp parallel for schedule(static) if (perm.size() > 4096)
    for (std::size_t k = 0; k < perm.size(); ++k) t[k] = src[perm[k]];
    a->swap(t);
  }
}

}  // namespace armando
