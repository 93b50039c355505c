#include "armando/parallel/particle_record.hpp"

#include <cstdint>
#include <cstring>

namespace armando::parallel {
namespace {

// Core fields: x[3] v[3] rho p e m h c material kind id.
constexpr std::size_t core_size = 15;
constexpr std::size_t id_slot = 14;

double id_bits(std::uint64_t id) {
  double d;
  std::memcpy(&d, &id, sizeof d);
  return d;
}

}  // namespace

std::size_t record_size(const ParticleSet& ps, std::size_t companions) {
  std::size_t n = core_size + companions;
  for (const auto& [name, f] : ps.extras()) n += static_cast<std::size_t>(f.components);
  return n;
}

std::uint64_t record_id(const double* rec) {
  std::uint64_t id;
  std::memcpy(&id, rec + id_slot, sizeof id);
  return id;
}

void pack(const ParticleSet& ps, std::size_t i, const Companions& comp, std::vector<double>& out) {
  for (int k = 0; k < 3; ++k) out.push_back(ps.x[k][i]);
  for (int k = 0; k < 3; ++k) out.push_back(ps.v[k][i]);
  out.insert(out.end(), {ps.rho[i], ps.p[i], ps.e[i], ps.m[i], ps.h[i], ps.c[i],
                         static_cast<double>(ps.material[i]), static_cast<double>(ps.kind[i]),
                         id_bits(ps.id[i])});
  for (const auto& [name, f] : ps.extras()) {
    const auto nc = static_cast<std::size_t>(f.components);
    out.insert(out.end(), f.data.begin() + static_cast<std::ptrdiff_t>(i * nc),
               f.data.begin() + static_cast<std::ptrdiff_t>((i + 1) * nc));
  }
  for (const auto* c : comp) out.push_back(i < c->size() ? (*c)[i] : 0.0);
}

void unpack(ParticleSet& ps, std::size_t i, const double* rec, const Companions& comp) {
  for (int k = 0; k < 3; ++k) ps.x[k][i] = rec[k];
  for (int k = 0; k < 3; ++k) ps.v[k][i] = rec[3 + k];
  ps.rho[i] = rec[6];
  ps.p[i] = rec[7];
  ps.e[i] = rec[8];
  ps.m[i] = rec[9];
  ps.h[i] = rec[10];
  ps.c[i] = rec[11];
  ps.material[i] = static_cast<int>(rec[12]);
  ps.kind[i] = static_cast<Kind>(static_cast<int>(rec[13]));
  ps.id[i] = record_id(rec);
  std::size_t o = core_size;
  for (auto& [name, f] : ps.extras()) {
    const auto nc = static_cast<std::size_t>(f.components);
    for (std::size_t q = 0; q < nc; ++q) f.data[i * nc + q] = rec[o + q];
    o += nc;
  }
  for (auto* c : comp) {
    if (i < c->size()) (*c)[i] = rec[o];
    ++o;
  }
}

}  // namespace armando::parallel
