// Spraying: particles on a regular lattice inside a mesh, plus virtual (boundary) particles
// on its surfaces.
//
// The result is one ParticleSet: the fluid particles first (kind fluid, lattice order with x
// fastest), then the virtual surface particles (kind wall, the v_xv.dat particles of the
// legacy code). Every particle carries the extra field "normal" (3 components): the
// outward unit normal of its face for wall particles, zero for fluid ones. All particles
// get m = rho0 dx^dim, rho = rho0, h = h_factor dx, the given material index, v = 0,
// id = their index. Lengths are those of the mesh as given (scale it first for SI).
// In 2D the particles live in the (x, y) plane (z = 0, dim = 2).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "armando/geometry/lattice.hpp"
#include "armando/geometry/mesh.hpp"
#include "armando/geometry/surface_sampling.hpp"
#include "armando/io/plane_chunks.hpp"
#include "armando/io/row_share.hpp"
#include "armando/particles.hpp"

namespace armando::geometry {

struct SprayOptions {
  double dx = 0;          // lattice spacing [m, or the mesh's unit]
  double rho0 = 1000.0;   // density of the material [kg/m^3]
  double h_factor = 1.2;  // smoothing length h = h_factor * dx
  int material = 0;       // material index given to every particle
  LatticeOffset offset = LatticeOffset::cell;
  SurfaceSelection surfaces;  // where to put virtual particles; empty: none
  std::uint64_t max_lattice_points = std::uint64_t{1} << 36;
  // The part of the particles to make (a rank of a distributed setup: ids stay those of the
  // whole spray); the stats count them all. A part locates the lattice points of its own
  // planes only (PlaneChunks: the planes of its chunks to count, then those of its rows), so
  // no part lists every point inside the mesh; the surfaces' points are sampled by every part.
  RowShare rows;
  // Adds the parts' chunk counts (MPI_Allreduce over the ranks); empty: this process counts
  // every part's chunks itself.
  PlaneChunks::SumParts sum_parts;
};

struct SprayStats {
  int dim = 3;
  std::size_t particles = 0;          // fluid particles
  std::size_t virtual_particles = 0;  // wall particles on surfaces
  double mesh_volume = 0;             // volume (area in 2D) of the mesh [unit^dim]
  double dx = 0;
  Box bbox;                        // of the mesh
  std::size_t inverted_tets = 0;   // re-oriented while reading
  std::size_t overlap_points = 0;  // lattice points two elements claimed (overlapping mesh)
  double seconds = 0;              // wall time of spray()
};

struct SprayResult {
  ParticleSet particles;
  SprayStats stats;
  std::vector<std::string> warnings;
};

SprayResult spray(const Mesh& mesh, const SprayOptions& options);

}  // namespace armando::geometry
