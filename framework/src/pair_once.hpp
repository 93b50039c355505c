// Each pair once (nnps `pairs: once`): the pair terms, the density rate and the summation
// density over half blocks, each pair added to both particles (Newton's third law).
//
// Terms give their pair parts (Term::pair_parts): the factor q_ij = q_ji (pair_factors), a
// heat flux u_ij = -u_ji (pair_heat) and a drift factor s_ij = s_ji (pair_drift); per pair
// the pass adds, with g = grad_i W_ij and dv = v_i - v_j,
//   a_i -= m_j q g,   a_j += m_i q g,   de_i += m_j q dv.g / 2,   de_j += m_i q dv.g / 2,
//   de_i += m_j u,    de_j -= m_i u,    xsph_i -= m_j s dv,       xsph_j += m_i s dv,
//   drho_i += m_j dv.g + V_j F,   drho_j += m_i dv.g - V_i F   (V = m / rho, F_ij = -F_ji
//   the density scheme's diffusion flux, DensityScheme::pair_diffusion).
// The summation pass adds u_a,j W_ij to i's and u_a,i W_ij to j's kernel sums
// (DensityScheme::summation_weights). Contributions to ghosts are dropped; fixed particles
// (walls) keep only their density rate, as in the gather pass, which skips their force terms.
// The search's schedule (PairSchedule) runs the items of a colour in parallel and the colours
// in turn, every item in its own order, so each particle's sums are one fixed sequence of
// additions on any thread count; against the gather pass they differ by round-off (another
// order of the same terms).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "armando/density.hpp"
#include "armando/neighbours.hpp"
#include "armando/params.hpp"
#include "armando/step_context.hpp"
#include "armando/term.hpp"

namespace armando {

// Empty when the once pass can take this case's pair work, else why not (the first term or
// density scheme without a pair form).
std::string pair_once_refusal(const std::vector<std::shared_ptr<Term>>& terms,
                              const std::vector<std::string>& term_names,
                              const DensityScheme& density, bool density_rate);

// Whether a run takes each pair once, from the search's `pairs` parameter (nnps_params; a
// search without it gathers) and pair_once_refusal(): `once`, the default, where every term
// and the density have a pair form and the search does not keep a stored list; else the
// gather pass, with a warning when `pairs: once` was given (an info line when it was the
// default). The same under mpirun: a rank takes every pair with one of its own particles, a
// pair across a cut on both ranks (docs/mpi.md). `speaks`: this rank logs.
bool choose_pairs_once(const Params& nnps_params, const std::string& refusal, bool speaks);

// The pair evaluations of the once passes (force and summation) since construction, each
// half block entry once. Under mpirun (halo slots from set_halo_begin()): `across`, those of
// an own particle (real or ghost) with a halo particle, whose halo share is dropped and whose
// owner evaluates the pair too (a pair across a cut is evaluated on both of its ranks); and
// `halo`, the pairs of two halo particles that the search found and the pass skipped (their
// shares would all be dropped; their kernel values are computed, their terms not). Without
// a halo both 0.
struct PairOnceCounts {
  long evaluated = 0, across = 0, halo = 0;
};

struct PairOnceStats {
  double pairs = 0;  // neighbour pairs of the real particles, counted from both sides
  std::size_t fewest = 0, most = 0;
};

class PairOncePass {
 public:
  PairOncePass();
  ~PairOncePass();
  // Fills rates.a, dedt, xsph and drhodt (with_density; else 0) of the real particles, and
  // the terms' pair_peaks(). The density scheme's diffusion is added when it is a continuity
  // scheme with has_pair_diffusion(). `cost` (optional): each real particle's neighbour count
  // plus one, the balance's weight. `begun`: terms (splits_begin(), begin_size() done) whose
  // begin_range() the pass runs in its parallel region, before any pair: the whole pass, the
  // zeroing and the copy into `rates` included, is one parallel region.
  PairOnceStats run(NeighbourSearch& nnps, const StepContext& ctx,
                    const std::vector<std::shared_ptr<Term>>& terms, const DensityScheme& density,
                    bool with_density, Rates& rates, double* cost = nullptr,
                    const std::vector<Term*>& begun = {});
  // The summation density of the real particles into rho[0, n_real); false (nothing done)
  // when the scheme has no pair form (summation_weights().count == 0).
  bool summation(NeighbourSearch& nnps, const StepContext& ctx, const DensityScheme& density,
                 std::vector<double>& rho);
  // The first halo slot of the particle set the next passes see (its size without a halo).
  void set_halo_begin(std::size_t halo_begin) { halo_begin_ = halo_begin; }
  const PairOnceCounts& counts() const { return counts_; }

 private:
  struct Local;
  template <class Zero, class Add, class Finish>
  void traverse(NeighbourSearch& nnps, const StepContext& ctx, Zero&& zero, Add&& add,
                Finish&& finish);
  double* sums(std::size_t n_all);

  std::vector<double> acc_;    // per particle (ghosts included): a, de/dt, drho/dt, count
  std::vector<double> drift_;  // per particle: xsph (when a term has a drift part)
  std::vector<double> volume_;
  std::vector<std::vector<double>> peaks_;
  std::vector<Local> local_;  // per thread
  std::size_t halo_begin_ = static_cast<std::size_t>(-1);
  PairOnceCounts counts_;
};

}  // namespace armando
