// One particle as a flat run of doubles, for the messages of a distributed run: every core
// field, every extra field (in the set's field order, which is the same on every rank) and
// any companion arrays that travel with the real particles (the last rates).
#pragma once

#include <cstddef>
#include <vector>

#include "armando/particles.hpp"

namespace armando::parallel {

// Per-particle arrays beside a ParticleSet (one double per real particle each).
using Companions = std::vector<std::vector<double>*>;

// Doubles per record.
std::size_t record_size(const ParticleSet& ps, std::size_t companions);
// Append particle i (and companions[k][i] when i < n_real) to `out`.
void pack(const ParticleSet& ps, std::size_t i, const Companions& comp, std::vector<double>& out);
// Write a record into existing slot i of ps (and into companions when i < their size).
void unpack(ParticleSet& ps, std::size_t i, const double* rec, const Companions& comp);
// The stable particle id a record carries.
std::uint64_t record_id(const double* rec);

}  // namespace armando::parallel
