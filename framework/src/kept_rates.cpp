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
  std::size_t total = 0;
  for (std::size_t k = 0; k < in.size(); ++k) {
    out[k].resize(in[k]->size());
    total += in[k]->size();
  }
  // One parallel region for all the arrays (no barrier between them: they are disjoint).
#pragma omp parallel if (total > 65536)
  for (std::size_t k = 0; k < in.size(); ++k) {
    const std::size_t n = in[k]->size();
    const double* src = in[k]->data();
    double* dst = out[k].data();
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) dst[i] = src[i];
  }
}

void permute_rates(const std::vector<std::vector<double>*>& arrays,
                   const std::vector<Index>& perm) {
  std::vector<std::vector<double>> t(arrays.size());
  for (std::size_t k = 0; k < arrays.size(); ++k)
    if (arrays[k]->size() == perm.size()) t[k].resize(perm.size());
  const Index* p = perm.data();
  const std::size_t n = perm.size();
  // One parallel region for all the arrays (each permuted into its own new storage).
#pragma omp parallel if (n > 4096)
  for (std::size_t k = 0; k < arrays.size(); ++k) {
    if (t[k].empty()) continue;
    const double* src = arrays[k]->data();
    double* dst = t[k].data();
#pragma omp for schedule(static) nowait
    for (std::size_t q = 0; q < n; ++q) dst[q] = src[p[q]];
  }
  for (std::size_t k = 0; k < arrays.size(); ++k)
    if (!t[k].empty()) arrays[k]->swap(t[k]);
}

}  // namespace armando
