// ParticleSet: struct-of-arrays storage of every particle the simulation knows.
//
// Layout: real particles (fluid and wall) occupy [0, n_real); ghost particles made by
// boundary handlers each step follow them in [n_real, size()). Positions and velocities
// always have three components; components beyond `dim` stay zero, so pair loops can be
// written once for 1D, 2D and 3D. All values are SI (m, m/s, kg, kg/m^3, Pa, J/kg).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace armando {

using Index = std::uint32_t;

enum class Kind : std::int8_t {
  fluid = 0,  // moves with the flow
  wall = 1,   // fixed boundary particle: keeps its place, evolves rho and p
  ghost = 2,  // mirror made by a boundary handler for one step
};

// A named per-particle field registered by a plugin (temperature, damage, ...).
struct ExtraField {
  int components = 1;        // values per particle, stored interleaved
  std::string unit;          // SI unit, for writers and docs
  bool checkpoint = true;    // saved in checkpoints (needed for bit-for-bit restart)
  bool output = true;        // offered to writers
  bool evolved = false;      // advanced in time by the integrators with Rates::fields[name]
  std::vector<double> data;  // size() * components values
};

class ParticleSet {
 public:
  int dim = 3;
  std::size_t n_real = 0;

  std::array<std::vector<double>, 3> x;  // position [m]
  std::array<std::vector<double>, 3> v;  // velocity [m/s]
  std::vector<double> rho;               // density [kg/m^3]
  std::vector<double> p;                 // pressure [Pa]
  std::vector<double> e;                 // specific internal energy [J/kg]
  std::vector<double> m;                 // mass [kg]
  std::vector<double> h;                 // smoothing length [m]
  std::vector<double> c;                 // sound speed [m/s]
  std::vector<int> material;             // index into the case's material list
  std::vector<Kind> kind;
  std::vector<std::uint64_t> id;  // stable particle id, survives reordering

  // In a distributed run, the box, largest h and count of all ranks' particles (ghosts
  // included, halos not), set before each neighbour search build: every rank's grid then
  // has the serial run's cells. Unset (serial): a search uses this set's own extent.
  struct Frame {
    bool set = false;
    double lo[3] = {0.0, 0.0, 0.0}, hi[3] = {0.0, 0.0, 0.0};
    double h_max = 0.0;
    std::size_t count = 0;
  } frame;

  std::size_t size() const { return rho.size(); }
  std::size_t ghosts() const { return size() - n_real; }

  // Resize every field (core and extra); new entries are zero, kind fluid.
  void resize(std::size_t n);
  // Drop all ghosts (keeps [0, n_real)).
  void clear_ghosts() { resize(n_real); }
  // Append one ghost copying particle `src`; caller then sets its x and v. Returns its index.
  std::size_t add_ghost(std::size_t src);
  // Append a real particle before any ghost exists (setup only). Returns its index.
  std::size_t add_real();

  // Extra fields. add_field is idempotent for the same component count.
  ExtraField& add_field(const std::string& name, int components = 1, const std::string& unit = "",
                        bool checkpoint = true, bool output = true);
  bool has_field(const std::string& name) const { return extras_.count(name) != 0; }
  ExtraField& field(const std::string& name);
  const ExtraField& field(const std::string& name) const;
  const std::map<std::string, ExtraField>& extras() const { return extras_; }
  std::map<std::string, ExtraField>& extras() { return extras_; }

  // Reorder real particles: new position k holds old particle perm[k]. Ghosts are dropped.
  void permute(const std::vector<Index>& perm);

  // Copy all fields of particle `src` into slot `dst` (both already exist).
  void copy_particle(std::size_t dst, std::size_t src);

 private:
  std::map<std::string, ExtraField> extras_;
};

}  // namespace armando
