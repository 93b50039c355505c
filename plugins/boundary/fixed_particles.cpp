// Fixed boundary particles: the dynamic boundary condition (DBC) of DualSPHysics
// (Crespo, Gomez-Gesteira & Dalrymple 2007; Dominguez et al. 2022, DualSPHysics v5 §3.6).
//
// Wall particles are ordinary SPH particles that never move: they take part in every pair
// sum, evolve their density with the continuity equation (and e with the energy equation),
// get their pressure from their material's EOS, and so push approaching fluid away through
// the pressure term alone -- no repulsive force, no ghosts. What this model adds:
//   - setup(): every particle of the listed `materials` becomes a wall (kind: wall regions
//     are walls already), with zero velocity;
//   - before each evaluation, wall density is clamped to rho >= rho_w0 (`clamp`, default on),
//     rho_w0 being the wall particle's density at setup, and a wall at its floor gets no
//     negative density rate. DualSPHysics does the same with
//     RhopZero after each update: a wall below its rest density would have p < 0 and pull
//     the fluid into it (the "absorption" of fluid by boundaries). With the clamp a wall
//     pushes or does nothing, never pulls.
// With a motion (wall_motion.hpp: constant, sinusoidal, table) the model's wall particles --
// those of its `materials`, or every wall when none is listed -- are moved to x0 + d(t)
// with velocity v(t) before each evaluation (a lid, a piston); x0 is field
// `fixed_particles.x0`. Their velocity enters the pair terms, so a moving lid drags fluid.
// The floor is stored per particle (field `fixed_particles.rho0`, checkpointed), so it
// follows reordering, restarts, and walls of several materials. The framework already
// zeroes wall accelerations and the integrators do not move Kind::wall particles.
#include <algorithm>
#include <string>
#include <vector>

#include "armando/boundary.hpp"
#include "wall_motion.hpp"

namespace armando {
namespace {

constexpr const char* kFloorField = "fixed_particles.rho0";
constexpr const char* kRestField = "fixed_particles.x0";

class FixedParticles final : public Boundary {
 public:
  static std::vector<ParamSpec> parameters() {
    std::vector<ParamSpec> specs{
        ParamSpec::strings("materials",
                           "materials whose particles become fixed wall particles (in addition "
                           "to regions with kind: wall)")
            .def(std::vector<std::string>{}),
        ParamSpec::boolean("clamp",
                           "keep wall density at or above its initial value, so walls never pull "
                           "the fluid (DualSPHysics's RhopZero floor)")
            .def(true),
    };
    for (auto& s : walls::Motion::parameters()) specs.push_back(std::move(s));
    return specs;
  }

  FixedParticles(const Params& p, const ModelContext& ctx)
      : clamp_(p.boolean("clamp")), motion_(p, ctx.dim) {
    for (const auto& name : p.strings("materials")) {
      const auto it = std::find(ctx.materials.begin(), ctx.materials.end(), name);
      if (it == ctx.materials.end()) {
        std::string known;
        for (const auto& m : ctx.materials) known += (known.empty() ? "" : ", ") + m;
        p.fail("materials", "unknown material '" + name + "' (the case defines: " + known + ")");
      }
      wall_materials_.push_back(static_cast<int>(it - ctx.materials.begin()));
    }
  }

  void setup(ParticleSet& ps, const GhostContext&) override {
    for (std::size_t i = 0; i < ps.n_real; ++i)
      if (std::find(wall_materials_.begin(), wall_materials_.end(), ps.material[i]) !=
          wall_materials_.end()) {
        ps.kind[i] = Kind::wall;
        for (int k = 0; k < 3; ++k) ps.v[k][i] = 0.0;
      }
    auto& floor = ps.add_field(kFloorField, 1, "kg/m^3", true, false).data;
    for (std::size_t i = 0; i < ps.n_real; ++i)
      floor[i] = ps.kind[i] == Kind::wall ? ps.rho[i] : 0.0;
    if (motion_.moving()) {
      auto& x0 = ps.add_field(kRestField, 3, "m", true, false).data;
      for (std::size_t i = 0; i < ps.n_real; ++i)
        for (int k = 0; k < 3; ++k) x0[3 * i + static_cast<std::size_t>(k)] = ps.x[k][i];
    }
  }

  // After the terms: a wall at its floor that would lose density keeps it. Together with the
  // clamp above this bounds the state the integrator stores (e.g. leap-frog's half-step
  // density, which the clamp never sees) to within one step's change of the floor.
  void apply(const StepContext& ctx, Rates& rates) const override {
    if (!clamp_ || !ctx.ps.has_field(kFloorField)) return;
    const ParticleSet& ps = ctx.ps;
    const double* floor = ps.field(kFloorField).data.data();
    const std::size_t n = std::min(ps.n_real, rates.drhodt.size());
    for (std::size_t i = 0; i < n; ++i)
      if (ps.kind[i] == Kind::wall && ps.rho[i] <= floor[i] && rates.drhodt[i] < 0.0)
        rates.drhodt[i] = 0.0;
  }

  // Runs before the neighbour search and the EOS of every evaluation: the state the pressure
  // term sees has no wall below its rest density.
  void make_ghosts(ParticleSet& ps, const GhostContext& g) override {
    if (motion_.moving() && ps.has_field(kRestField)) move(ps, g.t);
    if (!clamp_ || !ps.has_field(kFloorField)) return;
    const double* floor = ps.field(kFloorField).data.data();
    const std::size_t n = ps.n_real;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (ps.kind[i] == Kind::wall && ps.rho[i] < floor[i]) ps.rho[i] = floor[i];
  }

 private:
  bool mine(const ParticleSet& ps, std::size_t i) const {
    return ps.kind[i] == Kind::wall &&
           (wall_materials_.empty() || std::find(wall_materials_.begin(), wall_materials_.end(),
                                                 ps.material[i]) != wall_materials_.end());
  }

  void move(ParticleSet& ps, double t) const {
    const walls::Vec d = motion_.displacement(t), v = motion_.velocity(t);
    const double* x0 = ps.field(kRestField).data.data();
    for (std::size_t i = 0; i < ps.n_real; ++i)
      if (mine(ps, i))
        for (int k = 0; k < 3; ++k) {
          ps.x[k][i] = x0[3 * i + static_cast<std::size_t>(k)] + d[k];
          ps.v[k][i] = v[k];
        }
  }

  bool clamp_;
  walls::Motion motion_;
  std::vector<int> wall_materials_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::FixedParticles, "fixed_particles",
                 "fixed wall particles with evolving density and pressure (DualSPHysics dynamic "
                 "boundary condition), density floored at its initial value")
