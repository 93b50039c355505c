#include "armando/parallel/domain.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "armando/parallel/comm.hpp"
#include "armando/parallel/peer_exchange.hpp"

namespace armando::parallel {

Domain::Domain(DomainSettings s, int dim)
    : settings_(s), dim_(dim), rank_(parallel::rank()), ranks_(parallel::size()) {}

void Domain::distribute(ParticleSet& ps, const Companions& comp) {
  stats_.setup_built = std::max(stats_.setup_built, static_cast<long>(ps.size()));
  stats_.setup_peak = std::max(stats_.setup_peak, static_cast<long>(ps.size()));
  if (!distributed()) return;
  ps.clear_ghosts();
  // A round-robin share first (no rank keeps more than its part while cutting), then the cut.
  std::size_t k = 0;
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(ranks_)) != rank_) continue;
    if (k != i) {
      ps.copy_particle(k, i);
      for (auto* c : comp)
        if (i < c->size()) (*c)[k] = (*c)[i];
    }
    ++k;
  }
  ps.n_real = k;
  ps.resize(k);
  for (auto* c : comp) c->resize(k);
  first_cut(ps, comp);
}

void Domain::place(ParticleSet& ps, const Companions& comp) {
  stats_.setup_built = std::max(stats_.setup_built, static_cast<long>(ps.size()));
  stats_.setup_peak = std::max(stats_.setup_peak, static_cast<long>(ps.size()));
  if (!distributed()) return;
  first_cut(ps, comp);
}

void Domain::first_cut(ParticleSet& ps, const Companions& comp) {
  ps.clear_ghosts();
  recut(ps);
  move(ps, comp, true);
  stats_.setup_peak = std::max(stats_.setup_peak, static_cast<long>(ps.size()));
}

void Domain::recut(const ParticleSet& ps, const double* weight) {
  cuts_ = Bisection::build({ps.x[0].data(), ps.x[1].data(), ps.x[2].data()}, ps.n_real, dim_,
                           ranks_, weight);
}

void Domain::migrate(ParticleSet& ps, const Companions& comp, long step,
                     std::span<const double> cost) {
  if (!distributed()) return;
  ps.clear_ghosts();
  bool recut_now = false;
  if (settings_.rebalance_every > 0 && step % settings_.rebalance_every == 0) {
    // Weighted only when every rank measured its particles (not before the first pass).
    const bool weighted =
        settings_.by_cost && min_all(std::uint64_t{cost.size() == ps.n_real ? 1u : 0u}) == 1;
    double load = static_cast<double>(ps.n_real);
    if (weighted) load = std::accumulate(cost.begin(), cost.begin() + ps.n_real, 0.0);
    const double most = max_all(load);
    const double mean = sum_all(load) / ranks_;
    if (most > (1.0 + settings_.rebalance_threshold) * mean) {
      if (rank_ == 0)
        spdlog::info("step {}: re-balancing the subdomains (largest {} {:.0f}, mean {:.1f})", step,
                     weighted ? "cost" : "particle count", most, mean);
      recut(ps, weighted ? cost.data() : nullptr);
      ++stats_.rebalances;
      recut_now = true;
    }
  }
  move(ps, comp, recut_now);
}

void Domain::move(ParticleSet& ps, const Companions& comp, bool recut) {
  const std::size_t rec = record_size(ps, comp.size());
  std::vector<std::vector<double>> send(static_cast<std::size_t>(ranks_));
  std::size_t k = 0;
  double p[3];
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    for (int d = 0; d < 3; ++d) p[d] = ps.x[d][i];
    const int to = cuts_.owner(p);
    if (to != rank_) {
      pack(ps, i, comp, send[static_cast<std::size_t>(to)]);
      ++stats_.migrated;
      if (!recut) ++stats_.crossed;
      continue;
    }
    if (k != i) {
      ps.copy_particle(k, i);
      for (auto* c : comp) (*c)[k] = (*c)[i];
    }
    ++k;
  }
  for (const auto& s : send) stats_.bytes_sent += 8.0 * static_cast<double>(s.size());
  // Between re-cuts a particle moves less than the halo's reach in a step, so it goes to a
  // peer of the last halo exchange (both list each other), almost always: point to point
  // when every rank's destinations are peers (one reduction says so), else all to all.
  bool to_peers = settings_.peer_halo && !recut && !peers_.empty();
  if (settings_.peer_halo && !recut) {
    for (int r = 0; r < ranks_ && to_peers; ++r)
      to_peers = send[static_cast<std::size_t>(r)].empty() ||
                 std::binary_search(peers_.begin(), peers_.end(), r);
    to_peers = min_all(std::uint64_t{to_peers ? 1u : 0u}) == 1;
  }
  std::vector<double> in;
  if (to_peers) {
    std::vector<std::vector<double>> out;
    for (const int r : peers_) out.push_back(std::move(send[static_cast<std::size_t>(r)]));
    std::vector<std::size_t> counts;
    in = peer_exchange(peers_, out, counts, false, stats_.messages);
  } else {
    std::vector<std::size_t> counts;
    in = all_to_all(send, counts);
    stats_.messages += 2L * (ranks_ - 1);  // MPI_Alltoall of the counts, MPI_Alltoallv
  }
  const std::size_t arrived = in.size() / rec;
  ps.n_real = k + arrived;
  ps.resize(ps.n_real);
  for (auto* c : comp) c->resize(ps.n_real);
  for (std::size_t a = 0; a < arrived; ++a) unpack(ps, k + a, in.data() + a * rec, comp);
}

void Domain::exchange_halo(ParticleSet& ps, double kappa) {
  if (!distributed()) return;
  const std::size_t n = ps.size();
  // The frame: the box, largest h and count of all ranks' particles, as the serial run's
  // grid sees them. Every rank's box, largest h and count in one MPI_Allgather (8 numbers a
  // rank: lo, hi, h_max, count); the frame is their minimum, maximum and sum, the same on
  // every rank (exact: whole counts, and min and max do not round).
  const double inf = std::numeric_limits<double>::infinity();
  constexpr std::size_t stride = 8;
  std::vector<double> mine(stride, 0.0);
  for (int d = 0; d < dim_; ++d) {
    mine[static_cast<std::size_t>(d)] = inf;
    mine[3 + static_cast<std::size_t>(d)] = -inf;
  }
  double hmax = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < dim_; ++d) {
      double& lo = mine[static_cast<std::size_t>(d)];
      double& hi = mine[3 + static_cast<std::size_t>(d)];
      lo = std::min(lo, ps.x[d][i]);
      hi = std::max(hi, ps.x[d][i]);
    }
    hmax = std::max(hmax, ps.h[i]);
  }
  mine[6] = hmax;
  mine[7] = static_cast<double>(n);
  const std::vector<double> boxes = all_gather(mine);
  std::vector<double> lo(3, inf), hi(3, -inf);
  double h_all = 0.0, count = 0.0;
  for (int r = 0; r < ranks_; ++r) {
    const double* b = boxes.data() + stride * static_cast<std::size_t>(r);
    for (int d = 0; d < dim_; ++d) {
      lo[static_cast<std::size_t>(d)] = std::min(lo[static_cast<std::size_t>(d)], b[d]);
      hi[static_cast<std::size_t>(d)] = std::max(hi[static_cast<std::size_t>(d)], b[3 + d]);
    }
    h_all = std::max(h_all, b[6]);
    count += b[7];
  }
  ps.frame.set = true;
  ps.frame.h_max = h_all;
  ps.frame.count = static_cast<std::size_t>(count);
  for (int d = 0; d < 3; ++d) {
    const bool on = d < dim_ && std::isfinite(lo[static_cast<std::size_t>(d)]);
    ps.frame.lo[d] = on ? lo[static_cast<std::size_t>(d)] : 0.0;
    ps.frame.hi[d] = on ? hi[static_cast<std::size_t>(d)] : 0.0;
  }

  // Any neighbour j of a particle i inside rank r's box is within kappa (h_i + h_j)/2 <=
  // kappa h_max of i, so at most that far from the box. A relative margin covers rounding.
  const double reach = kappa * ps.frame.h_max * (1.0 + 1e-9);
  const double reach2 = reach * reach;
  // The peers: ranks whose boxes come within reach of this one's. The test is the same
  // expression from either side (the gap of two boxes, symmetric in them), so both ranks
  // of a pair list each other, and with a wider margin than the particles' test, so that no
  // particle within reach is left out by rounding.
  const double* me = boxes.data() + stride * static_cast<std::size_t>(rank_);
  std::vector<int> near;
  for (int r = 0; r < ranks_; ++r) {
    if (r == rank_) continue;
    const double* b = boxes.data() + stride * static_cast<std::size_t>(r);
    bool overlaps = b[0] <= b[3] && me[0] <= me[3];  // an empty rank has an inverted box
    for (int d = 0; d < dim_ && overlaps; ++d)
      overlaps = std::max(me[d] - b[3 + d], b[d] - me[3 + d]) <= reach * (1.0 + 1e-6);
    if (overlaps) near.push_back(r);
  }
  halo_sent_.assign(static_cast<std::size_t>(ranks_), {});
  std::vector<std::vector<double>> send(static_cast<std::size_t>(ranks_));
  // Ghosts too: each rank mirrors only its own particles, so a ghost exists once, on its
  // source's owner, and reaches the other ranks' particles (and ghosts) through the halo. In
  // index order, so a ghost follows its source there as in the serial layout.
  const Companions none;
  for (std::size_t i = 0; i < n; ++i)
    for (const int r : near) {
      const double* b = boxes.data() + stride * static_cast<std::size_t>(r);
      double d2 = 0.0;
      for (int d = 0; d < dim_; ++d) {
        const double x = ps.x[d][i];
        const double gap = x < b[d] ? b[d] - x : x > b[3 + d] ? x - b[3 + d] : 0.0;
        d2 += gap * gap;
      }
      if (d2 <= reach2) {
        halo_sent_[static_cast<std::size_t>(r)].push_back(static_cast<Index>(i));
        pack(ps, i, none, send[static_cast<std::size_t>(r)]);
      }
    }
  for (const auto& s : send) stats_.bytes_sent += 8.0 * static_cast<double>(s.size());
  const std::size_t rec = record_size(ps, 0);
  std::vector<double> in;
  peers_ = near;
  if (settings_.peer_halo) {
    std::vector<std::vector<double>> to_peers;
    for (const int r : peers_) to_peers.push_back(std::move(send[static_cast<std::size_t>(r)]));
    std::vector<std::size_t> counts;
    in = peer_exchange(peers_, to_peers, counts, false, stats_.messages);
    halo_in_.assign(counts.size(), 0);
    for (std::size_t k = 0; k < counts.size(); ++k) halo_in_[k] = counts[k] / rec;
  } else {
    std::vector<std::size_t> counts;
    in = all_to_all(send, counts);
    stats_.messages += 2L * (ranks_ - 1);
  }
  const std::size_t arrived = in.size() / rec;
  halo_begin_ = n;
  ps.resize(n + arrived);
  for (std::size_t a = 0; a < arrived; ++a) unpack(ps, n + a, in.data() + a * rec, none);
  ++stats_.halo_exchanges;
  stats_.halo_particles += static_cast<double>(arrived);
}

void Domain::refresh_halo(const ParticleSet& ps, std::span<double> field, int components) {
  const HaloField f{field, components};
  refresh_halo(ps, std::span<const HaloField>(&f, 1));
}

void Domain::refresh_halo(const ParticleSet& ps, std::span<const HaloField> fields) {
  if (!distributed() || fields.empty()) return;
  // One record a particle: every field's values, in the order of `fields`.
  std::size_t nc = 0;
  for (const auto& f : fields) {
    nc += static_cast<std::size_t>(f.components);
    if (f.values.size() < static_cast<std::size_t>(f.components) * ps.size())
      throw std::logic_error("Domain::refresh_halo: a field shorter than the particle set");
  }
  auto pack_into = [&](const std::vector<Index>& sent, std::vector<double>& out) {
    out.reserve(nc * sent.size());
    for (const Index i : sent)
      for (const auto& f : fields) {
        const auto c = static_cast<std::size_t>(f.components);
        for (std::size_t q = 0; q < c; ++q) out.push_back(f.values[c * i + q]);
      }
    stats_.bytes_sent += 8.0 * static_cast<double>(out.size());
  };
  std::vector<double> in;
  if (settings_.peer_halo) {
    // The sizes are the halo exchange's: no counts go first, no empty message goes at all.
    std::vector<std::vector<double>> send(peers_.size());
    std::vector<std::size_t> counts(peers_.size());
    for (std::size_t k = 0; k < peers_.size(); ++k) {
      pack_into(halo_sent_[static_cast<std::size_t>(peers_[k])], send[k]);
      counts[k] = nc * halo_in_[k];
    }
    in = peer_exchange(peers_, send, counts, true, stats_.messages);
  } else {
    std::vector<std::vector<double>> send(static_cast<std::size_t>(ranks_));
    for (std::size_t r = 0; r < send.size(); ++r) pack_into(halo_sent_[r], send[r]);
    std::vector<std::size_t> counts;
    in = all_to_all(send, counts);
    stats_.messages += 2L * (ranks_ - 1);
  }
  if (nc * halo_begin_ + in.size() != nc * ps.size())
    throw std::logic_error("Domain::refresh_halo: the halo changed since the exchange");
  const std::size_t arrived = ps.size() - halo_begin_;
  const double* at = in.data();
  for (std::size_t a = 0; a < arrived; ++a)
    for (const auto& f : fields) {
      const auto c = static_cast<std::size_t>(f.components);
      std::copy(at, at + c, f.values.begin() + static_cast<std::ptrdiff_t>(c * (halo_begin_ + a)));
      at += c;
    }
}

ParticleSet Domain::gather(const ParticleSet& ps, const Companions& comp,
                           std::vector<std::vector<double>>* comp_out) const {
  std::vector<double> mine;
  const std::size_t rec = record_size(ps, comp.size());
  mine.reserve(ps.n_real * rec);
  for (std::size_t i = 0; i < ps.n_real; ++i) pack(ps, i, comp, mine);
  const std::vector<double> all = gather_to_root(mine);
  ParticleSet out = ps;  // the same fields, emptied
  out.n_real = 0;
  out.resize(0);
  out.frame = {};
  if (rank_ != 0) return out;
  const std::size_t total = all.size() / rec;
  out.resize(total);
  out.n_real = total;
  std::vector<std::vector<double>> cv(comp.size(), std::vector<double>(total));
  Companions cp;
  for (auto& c : cv) cp.push_back(&c);
  for (std::size_t a = 0; a < total; ++a) unpack(out, a, all.data() + a * rec, cp);
  // Id order: the layout a serial run writes after setup, whatever the number of ranks.
  std::vector<Index> perm(total);
  std::iota(perm.begin(), perm.end(), Index{0});
  std::sort(perm.begin(), perm.end(), [&](Index a, Index b) { return out.id[a] < out.id[b]; });
  out.permute(perm);
  if (comp_out) {
    comp_out->assign(comp.size(), std::vector<double>(total));
    for (std::size_t c = 0; c < cv.size(); ++c)
      for (std::size_t k = 0; k < total; ++k) (*comp_out)[c][k] = cv[c][perm[k]];
  }
  return out;
}

}  // namespace armando::parallel
