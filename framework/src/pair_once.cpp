#include "pair_once.hpp"

#include <omp.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "armando/error.hpp"
#include "armando/integrator.hpp"
#include "armando/pair_sum.hpp"
#include "armando/parallel_errors.hpp"

namespace armando {

std::string pair_once_refusal(const std::vector<std::shared_ptr<Term>>& terms,
                              const std::vector<std::string>& term_names,
                              const DensityScheme& density, bool density_rate) {
  for (std::size_t k = 0; k < terms.size(); ++k) {
    const Term& t = *terms[k];
    // A prepass runs before the pair pass either way (the viscosity switch's factors).
    if (t.pairwise() && !t.symmetric_pair())
      return "term '" + term_names[k] + "' has no pair form (Term::symmetric_pair)";
  }
  if (density_rate && !density.is_summation() && !density.symmetric_rate())
    return "the density rate has no pair form (DensityScheme::symmetric_rate)";
  return {};
}

bool choose_pairs_once(const Params& nnps_params, const std::string& refusal, bool speaks) {
  if (!nnps_params.has("pairs") || nnps_params.string("pairs") != "once") return false;
  const bool asked = nnps_params.given("pairs");
  if (!asked && nnps_params.has("stored_list") && nnps_params.boolean("stored_list")) {
    if (speaks) spdlog::info("nnps.pairs: gather, which the stored list (stored_list) serves");
    return false;
  }
  if (refusal.empty()) return true;
  if (asked && speaks)
    spdlog::warn("nnps.pairs: once: {}; the pair pass gathers each particle's whole block",
                 refusal);
  else if (speaks)
    spdlog::info("nnps.pairs: gather: {}", refusal);
  return false;
}

// Per-thread scratch (a cache line of its own).
struct alignas(64) PairOncePass::Local {
  NeighbourScratch query;
  NeighbourBlock block;
  std::vector<double> q, u, s, f;  // per pair: force, heat, drift and diffusion factors
  std::vector<std::vector<double>> peak;
  PairOnceCounts counts;  // of the current traversal
};

PairOncePass::PairOncePass() = default;
PairOncePass::~PairOncePass() = default;

namespace {

// The sums of all particles, one cache line per particle (a pair's share to j is one line):
// a_x, a_y, a_z, de/dt, drho/dt, neighbour count, two unused. The summation pass uses the
// first two for its kernel sums.
constexpr std::size_t kStride = 8;
constexpr std::size_t kDriftStride = 4;  // xsph_x, xsph_y, xsph_z, unused

// The pair pass's terms by part, and what the parts read.
struct Parts {
  std::vector<Term*> force, heat, drift;
  std::vector<double*> peak_of;  // per force term: its pair_peaks() or nullptr
  const DensityScheme* diffusion = nullptr;
  const double* volume = nullptr;  // m / rho, with a diffusion
  double* at = nullptr;            // the sums, kStride per particle
  double* drift_at = nullptr;      // kDriftStride per particle, with a drift part
};

// i's sum of w_j x[k] and j's share -w_i x[k] (an antisymmetric pair value, e.g. a heat
// flux with the mass as w) into lane `lane` of the sums.
void add_antisymmetric(std::size_t i, const BlockView& b, const double* x, const double* w,
                       std::size_t lane, double* __restrict at) {
  const double si =
      pair_sums<1>(b.n, [&](std::size_t k, double(&t)[1]) { t[0] = w[b.j[k]] * x[k]; })[0];
  at[kStride * i + lane] += si;
  const double wi = w[i];
  for (std::size_t k = 0; k < b.n; ++k) at[kStride * b.j[k] + lane] -= wi * x[k];
}

// One half block: the terms' factors, i's sums in lanes (pair_sums), then j's share pair by
// pair (the j of one block are distinct, and no other thread writes them: the schedule).
template <bool WithDensity, class Local>
void add_block(std::size_t i, const NeighbourBlock& block, const StepContext& ctx,
               const Parts& parts, Local& local, std::vector<std::vector<double>>& peaks) {
  const std::size_t n = block.n;
  local.q.assign(n, 0.0);
  double* q = local.q.data();
  for (std::size_t p = 0; p < parts.force.size(); ++p) {
    double* peak = nullptr;
    if (parts.peak_of[p] != nullptr) {
      local.peak[p].resize(n);
      peak = local.peak[p].data();
    }
    parts.force[p]->pair_factors(i, block, ctx, q, peak);
  }
  const double* m = ctx.ps.m.data();
  const BlockView b(block);
  const double mi = m[i];
  const auto s = pair_sums<5>(n, [&](std::size_t k, double(&t)[5]) {
    const double mj = m[b.j[k]];
    const double dvg = b.dvx[k] * b.gx[k] + b.dvy[k] * b.gy[k] + b.dvz[k] * b.gz[k];
    const double mq = mj * q[k];
    t[0] = mq * b.gx[k];
    t[1] = mq * b.gy[k];
    t[2] = mq * b.gz[k];
    t[3] = mq * dvg;
    t[4] = WithDensity ? mj * dvg : 0.0;
  });
  double* ti = parts.at + kStride * i;
  ti[0] -= s[0];
  ti[1] -= s[1];
  ti[2] -= s[2];
  ti[3] += 0.5 * s[3];
  if constexpr (WithDensity) ti[4] += s[4];
  ti[5] += static_cast<double>(n);
  double* __restrict at = parts.at;  // j's lines: no alias with the block's arrays
  for (std::size_t k = 0; k < n; ++k) {
    const Index j = b.j[k];
    const double dvg = b.dvx[k] * b.gx[k] + b.dvy[k] * b.gy[k] + b.dvz[k] * b.gz[k];
    const double mq = mi * q[k];
    double* tj = at + kStride * j;
    tj[0] += mq * b.gx[k];
    tj[1] += mq * b.gy[k];
    tj[2] += mq * b.gz[k];
    tj[3] += 0.5 * (mq * dvg);
    if constexpr (WithDensity) tj[4] += mi * dvg;
    tj[5] += 1.0;
  }
  for (std::size_t t = 0; t < peaks.size(); ++t) {
    if (parts.peak_of[t] == nullptr) continue;
    const double* pk = local.peak[t].data();
    double* all = peaks[t].data();
    double top = all[i];
    for (std::size_t k = 0; k < n; ++k) {
      top = pk[k] > top ? pk[k] : top;
      const Index j = b.j[k];
      all[j] = pk[k] > all[j] ? pk[k] : all[j];
    }
    all[i] = top;
  }
  if (!parts.heat.empty()) {
    local.u.assign(n, 0.0);
    for (Term* t : parts.heat) t->pair_heat(i, block, ctx, local.u.data());
    add_antisymmetric(i, b, local.u.data(), m, 3, at);
  }
  if (WithDensity && parts.diffusion != nullptr) {
    local.f.assign(n, 0.0);
    parts.diffusion->pair_diffusion(i, block, ctx, local.f.data());
    add_antisymmetric(i, b, local.f.data(), parts.volume, 4, at);
  }
  if (!parts.drift.empty()) {
    local.s.assign(n, 0.0);
    for (Term* t : parts.drift) t->pair_drift(i, block, ctx, local.s.data());
    const double* sd = local.s.data();
    const auto x = pair_sums<3>(n, [&](std::size_t k, double(&t)[3]) {
      const double ms = m[b.j[k]] * sd[k];
      t[0] = ms * b.dvx[k];
      t[1] = ms * b.dvy[k];
      t[2] = ms * b.dvz[k];
    });
    double* __restrict d = parts.drift_at;
    for (int c = 0; c < 3; ++c) d[kDriftStride * i + static_cast<std::size_t>(c)] -= x[c];
    for (std::size_t k = 0; k < n; ++k) {
      double* dj = d + kDriftStride * b.j[k];
      const double ms = mi * sd[k];
      dj[0] += ms * b.dvx[k];
      dj[1] += ms * b.dvy[k];
      dj[2] += ms * b.dvz[k];
    }
  }
}

// Particle i's half block into the counts (PairOnceCounts; a halo slot is >= halo_begin),
// and a halo particle's pairs with other halo particles taken out of it, in place, the
// others kept in order: their shares would all be dropped, and a pair's values do not
// depend on the rest of its block, so the own particles' sums are unchanged.
void count_and_skip(std::size_t i, std::size_t halo_begin, NeighbourBlock& b, PairOnceCounts& c) {
  const auto n = static_cast<long>(b.n);
  if (halo_begin == std::numeric_limits<std::size_t>::max()) {
    c.evaluated += n;
    return;
  }
  if (i < halo_begin) {
    long with_halo = 0;
    for (std::size_t k = 0; k < b.n; ++k) with_halo += b.j[k] >= halo_begin ? 1 : 0;
    c.evaluated += n;
    c.across += with_halo;
    return;
  }
  std::size_t kept = 0;
  for (std::size_t k = 0; k < b.n; ++k) {
    if (b.j[k] >= halo_begin) continue;
    if (kept != k)
      for (auto* a : {&b.dx, &b.dy, &b.dz, &b.dvx, &b.dvy, &b.dvz, &b.r, &b.w, &b.gx, &b.gy, &b.gz})
        (*a)[kept] = (*a)[k];
    b.j[kept++] = b.j[k];
  }
  b.n = kept;
  c.evaluated += static_cast<long>(kept);
  c.across += static_cast<long>(kept);
  c.halo += n - static_cast<long>(kept);
}

}  // namespace

double* PairOncePass::sums(std::size_t n_all) {
  // A line-aligned start: the vector's storage is 16-byte aligned.
  acc_.resize(kStride * n_all + kStride);
  const std::size_t skip =
      (64 - reinterpret_cast<std::uintptr_t>(acc_.data()) % 64) % 64 / sizeof(double);
  return acc_.data() + skip;
}

// In one parallel region: zero(lo, hi) over each thread's share of the particles (a static
// split, no barrier inside it), then add(i, block, local) for every particle's half block in
// the schedule's order (the colours in turn, the items of a colour in parallel), then
// finish() on every thread (a worksharing loop of its own, or nothing).
template <class Zero, class Add, class Finish>
void PairOncePass::traverse(NeighbourSearch& nnps, const StepContext& ctx, Zero&& zero, Add&& add,
                            Finish&& finish) {
  const ParticleSet& ps = ctx.ps;
  const PairSchedule* sched = nnps.pair_schedule(ps);
  if (sched == nullptr)
    throw RunError("nnps.pairs: once: this neighbour search offers no half traversal");
  const std::size_t n_all = ps.size();
  local_.resize(static_cast<std::size_t>(omp_get_max_threads()));
  const std::size_t ncolours = sched->colours.size() - 1;
  const std::size_t halo_begin =
      halo_begin_ < n_all ? halo_begin_ : std::numeric_limits<std::size_t>::max();
  for (Local& l : local_) l.counts = {};
  ParallelErrors errors;
#pragma omp parallel
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    Local& mine = local_[t];
    zero(n_all * t / nt, n_all * (t + 1) / nt);
#pragma omp barrier
    for (std::size_t c = 0; c < ncolours; ++c) {
#pragma omp for schedule(dynamic, 1)
      for (std::size_t item = sched->colours[c]; item < sched->colours[c + 1]; ++item)
        for (std::uint32_t at = sched->items[item]; at < sched->items[item + 1]; ++at) {
          const std::size_t i = sched->order[at];
          errors.capture(i, [&] {
            nnps.half_neighbours(ps, ctx.kernel, i, mine.query, mine.block);
            count_and_skip(i, halo_begin, mine.block, mine.counts);
            if (mine.block.n > 0 || i < halo_begin) add(i, mine.block, mine);
          });
        }
    }
    finish();
  }
  rethrow_naming_particle(errors);
  for (const Local& l : local_) {  // whole numbers: the same total in any order
    counts_.evaluated += l.counts.evaluated;
    counts_.across += l.counts.across;
    counts_.halo += l.counts.halo;
  }
}

PairOnceStats PairOncePass::run(NeighbourSearch& nnps, const StepContext& ctx,
                                const std::vector<std::shared_ptr<Term>>& all_terms,
                                const DensityScheme& density, bool with_density, Rates& rates,
                                double* cost, const std::vector<Term*>& begun) {
  const ParticleSet& ps = ctx.ps;
  const std::size_t n_all = ps.size(), n_real = ps.n_real;
  Parts parts;
  for (const auto& t : all_terms) {
    if (!t->pairwise()) continue;
    const unsigned has = t->pair_parts();
    if (has & Term::kPairForce) {
      parts.force.push_back(t.get());
      parts.peak_of.push_back(t->pair_peaks());
    }
    if (has & Term::kPairHeat) parts.heat.push_back(t.get());
    if (has & Term::kPairDrift) parts.drift.push_back(t.get());
  }
  peaks_.resize(parts.force.size());
  for (std::size_t t = 0; t < parts.force.size(); ++t)
    if (parts.peak_of[t] != nullptr) peaks_[t].resize(n_all);
  parts.at = sums(n_all);
  if (with_density && !density.is_summation() && density.has_pair_diffusion()) {
    parts.diffusion = &density;
    volume_.resize(n_all);
    parts.volume = volume_.data();
  }
  if (!parts.drift.empty()) {
    drift_.resize(kDriftStride * n_all);
    parts.drift_at = drift_.data();
  }
  double* const acc = parts.at;
  const double *m = ps.m.data(), *rho = ps.rho.data();
  const auto zero = [&](std::size_t lo, std::size_t hi) {
    for (Term* t : begun) t->begin_range(ctx, lo, hi);
    for (std::size_t i = lo; i < hi; ++i) {
      for (std::size_t f = 0; f < kStride; ++f) acc[kStride * i + f] = 0.0;
      for (std::size_t t = 0; t < parts.force.size(); ++t)
        if (parts.peak_of[t] != nullptr) peaks_[t][i] = 0.0;
      if (parts.volume != nullptr) volume_[i] = m[i] / rho[i];
      if (parts.drift_at != nullptr)
        for (std::size_t f = 0; f < kDriftStride; ++f) parts.drift_at[kDriftStride * i + f] = 0.0;
    }
  };
  const auto add = [&](std::size_t i, const NeighbourBlock& block, Local& mine) {
    mine.peak.resize(parts.force.size());
    if (with_density)
      add_block<true>(i, block, ctx, parts, mine, peaks_);
    else
      add_block<false>(i, block, ctx, parts, mine, peaks_);
  };

  // Then, in the same region, the real particles' rates; fixed particles keep only the
  // density rate.
  double pairs = 0;
  std::size_t fewest = SIZE_MAX, most = 0;
  const Kind* kind = ps.kind.data();
  const double* drift = parts.drift_at;
  if (drift != nullptr && !rates.drift)
    throw std::logic_error("nnps.pairs: once: a drift part without Rates::xsph (Term::drifts())");
  const bool with_xsph = rates.drift;
  const auto finish = [&] {
#pragma omp for schedule(static) reduction(+ : pairs) reduction(min : fewest) reduction(max : most)
    for (std::size_t i = 0; i < n_real; ++i) {
      const bool keep = moves(kind[i]);
      for (std::size_t d = 0; d < 3; ++d) {
        rates.a[d][i] = keep ? acc[kStride * i + d] : 0.0;
        if (with_xsph)
          rates.xsph[d][i] = keep && drift != nullptr ? drift[kDriftStride * i + d] : 0.0;
      }
      const double* ti = acc + kStride * i;
      rates.dedt[i] = keep ? ti[3] : 0.0;
      rates.drhodt[i] = with_density ? ti[4] : 0.0;
      for (std::size_t t = 0; t < parts.force.size(); ++t)
        if (parts.peak_of[t] != nullptr) parts.peak_of[t][i] = keep ? peaks_[t][i] : 0.0;
      const auto c = static_cast<std::size_t>(ti[5]);
      if (cost != nullptr) cost[i] = 1.0 + ti[5];
      pairs += ti[5];  // whole numbers: exact in any order
      fewest = std::min(fewest, c);
      most = std::max(most, c);
    }
  };
  traverse(nnps, ctx, zero, add, finish);
  return {pairs, fewest, most};
}

bool PairOncePass::summation(NeighbourSearch& nnps, const StepContext& ctx,
                             const DensityScheme& density, std::vector<double>& rho) {
  const ParticleSet& ps = ctx.ps;
  const DensityScheme::SummationWeights w = density.summation_weights(ps);
  if (w.count < 1 || w.count > 2) return false;
  const std::size_t n_all = ps.size(), n_real = ps.n_real;
  double* const acc = sums(n_all);
  const double* u0 = w.u[0];
  const double* u1 = w.u[1];
  const auto zero = [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      acc[kStride * i] = 0.0;
      acc[kStride * i + 1] = 0.0;
    }
  };
  // S sums (1 or 2): i's in lanes, then j's share.
  const auto with_sums = [&](auto count) {
    constexpr std::size_t S = decltype(count)::value;
    const double* u[2] = {u0, S > 1 ? u1 : u0};
    traverse(
        nnps, ctx, zero,
        [&](std::size_t i, const NeighbourBlock& block, Local&) {
          const BlockView b(block);
          const auto s = pair_sums<S>(b.n, [&](std::size_t k, double(&t)[S]) {
            for (std::size_t a = 0; a < S; ++a) t[a] = u[a][b.j[k]] * b.w[k];
          });
          for (std::size_t a = 0; a < S; ++a) acc[kStride * i + a] += s[a];
          double* __restrict at = acc;
          for (std::size_t a = 0; a < S; ++a) {
            const double ui = u[a][i];
            for (std::size_t k = 0; k < b.n; ++k) at[kStride * b.j[k] + a] += ui * b.w[k];
          }
        },
        [] {});
  };
  if (w.count == 2)
    with_sums(std::integral_constant<std::size_t, 2>{});
  else
    with_sums(std::integral_constant<std::size_t, 1>{});
  rho.resize(n_real);
  const double* h = ps.h.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n_real; ++i) {
    double g = 0.0;
    const double w0 = ctx.kernel.eval(0.0, h[i], g);
    double s[2] = {u0[i] * w0 + acc[kStride * i], 0.0};
    if (w.count == 2) s[1] = u1[i] * w0 + acc[kStride * i + 1];
    rho[i] = density.density_from_sums(i, s);
  }
  return true;
}

}  // namespace armando
