// The run's statistics file (output.statistics: {every: N}): statistics.csv in the output
// folder, one row every N steps, written as the run goes (see io/csv_series.hpp).
//
// Columns: step, time, dt; the conserved totals over the real particles: mass, momentum_x/y/z,
// kinetic, internal, potential (the terms' body-force fields, gravity), total; the extremes
// over the fluid particles (all real particles when there is no fluid) of rho, p, speed |v|,
// e and temperature, each min and max with the id of its particle; the neighbours per particle
// of the last rate evaluation (min, mean, max); wall_s since this process started the run and
// particle_steps_per_s since the previous row.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "armando/particles.hpp"
#include "armando/term.hpp"

namespace armando {

struct NeighbourStats {
  double min = 0, mean = 0, max = 0;
};

// One row's figures, computed from the state (tests compare them with the file).
struct StatisticsRow {
  long step = 0;
  double time = 0, dt = 0;
  double mass = 0, momentum[3] = {0, 0, 0}, kinetic = 0, internal = 0, potential = 0;
  double total() const { return kinetic + internal + potential; }
  struct Extreme {
    double min = 0, max = 0;
    std::uint64_t min_id = 0, max_id = 0;
  };
  Extreme rho, p, speed, e, temperature;  // temperature: NaN without a temperature field
  NeighbourStats neighbours;
  double wall_s = 0, particle_steps_per_s = 0;
};

// The state's totals and extremes (step, time, dt, neighbours and timings are the caller's).
StatisticsRow statistics_of(const ParticleSet& ps, const std::vector<std::shared_ptr<Term>>& terms);

// The header line of statistics.csv and one row's line (with '\n').
std::string statistics_header();
std::string statistics_line(const StatisticsRow& r);

}  // namespace armando
