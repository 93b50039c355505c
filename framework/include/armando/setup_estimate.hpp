// Before any particle is made: how many particles a case's regions hold and the memory a run
// of them needs, so a case that cannot fit is refused with the figures instead of allocating
// until the machine runs out.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "armando/case.hpp"

namespace armando {

struct SetupEstimate {
  std::vector<double> region_particles;  // per `particles:` entry (lattices: counted, not made)
  double particles = 0;
  double bytes = 0;            // resident memory of a run of them
  double available_bytes = 0;  // what this process may still use (0: unknown)
};

// Resident bytes of a run per particle and the fixed part, from peak RSS: 647 B a particle
// for the 3D gas sphere (65,752 and 268,096 particles: 55.4 and 180.2 MiB), 852 B for the
// FLUKA-heated mercury curtain (595,508 particles, 514 MiB: source, heating and temperature
// fields). Rounded up from the larger.
inline constexpr double estimate_bytes_per_particle = 900.0;
inline constexpr double estimate_base_bytes = 40.0 * 1048576.0;

// Count the particles of every region (lattices from their shape and dx, particle files from
// their dataset shape, meshes from their volume) and the memory. InputError for a region that
// is ill-defined (the same checks the setup makes) or whose count overflows.
SetupEstimate estimate_setup(const Case& c);

// Memory this process can still take: MemAvailable, the cgroup's limit and RLIMIT_AS, the
// least of them (0 when none can be read).
double available_memory_bytes();
// The part of it that the processes of one machine share: the environment's
// ARMANDO_NODE_MEMORY when set (bytes, or with a K/M/G/T suffix, powers of 1024: the memory a
// job may take on a node, and how the tests set a limit), else MemAvailable and the cgroup's
// limit, the lesser (0: unknown). InputError for a value that is not a size.
double node_memory_bytes();
// The address-space limit of this process (RLIMIT_AS; 0: none).
double process_memory_limit();
// "1.5 GiB", "512 MiB".
std::string human_bytes(double b);
// "12345" below 1e7, else "1.23e+08".
std::string human_count(double n);

// InputError with the estimate when it exceeds the available memory (unless `allow`).
void check_memory(const SetupEstimate& e, bool allow);

// "12,345 particles, about 48 MiB (7.8 GiB available)".
std::string describe_estimate(const SetupEstimate& e);

}  // namespace armando
