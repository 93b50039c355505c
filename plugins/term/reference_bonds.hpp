// The neighbour set of a total-Lagrangian solid, fixed in its reference configuration X0.
//
// Why a term-owned list and not the framework's neighbour search or prepass: the search
// finds neighbours in the current positions and is rebuilt as they move; a total-Lagrangian
// body keeps the neighbours, kernel values and corrected kernel gradients of its reference
// configuration for the whole run (what makes it free of the tensile instability: a stretched
// pair is never lost and never gained). So the list is built once from the checkpointed
// fields X0, V0, h0 and holds only what never changes. It is rebuilt only when the particles
// change places (a locality reordering, a restart): the build depends on the particles' order
// and on those fields alone, each particle's bonds sorted by neighbour index, so a rebuilt
// list is the list the uninterrupted run holds and a restart continues bit for bit.
//
// Per bond k = (i, j): j, W0_ij = W(|X0_i - X0_j|, (h0_i + h0_j)/2), the corrected gradient
//   g_k = L_i grad_i W0_ij,   L_i = (sum_j V0_j grad_i W0_ij (X0_j - X0_i)^T)^-1
// (Bonet & Lok 1999: sum_j V0_j (f_j - f_i) g_k is the exact gradient of any f linear in X0,
// free surfaces included), and the index of the reverse bond (j, i), so that a sum over i's
// bonds reads L_j grad_j W0_ji without a search.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "armando/kernel.hpp"
#include "armando/particles.hpp"

namespace armando {

struct ReferenceBonds {
  std::vector<std::uint64_t> ids;    // ps.id of the real particles at the build, in order
  std::vector<std::uint32_t> start;  // bonds of i: [start[i], start[i + 1])
  std::vector<Index> j;
  std::vector<std::uint32_t> reverse;  // the bond (j, i) of bond (i, j)
  std::vector<double> w;               // W0_ij
  std::vector<double> g;               // L_i grad_i W0_ij, x y z per bond
  std::size_t singular = 0;            // members whose moment matrix was singular (L = I)

  // True when built for these real particles in this order.
  bool built_for(const ParticleSet& ps) const;
};

// The bonds among the real particles with member[i] != 0 (a particle bonds with every member
// of its material within the kernel support of the mean h0 in the reference configuration): X0
// three values a particle, V0 the reference volume m/rho0, h0 the reference smoothing length.
ReferenceBonds build_reference_bonds(const ParticleSet& ps, const KernelTable& kernel, int dim,
                                     const std::vector<std::uint8_t>& member, const double* X0,
                                     const double* V0, const double* h0);

}  // namespace armando
