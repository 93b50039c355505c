// When a source deposits its energy: a normalised power profile g(t) [1/s], integral 1.
//   constant  over [start, start + duration]            (the report's DTFLUKA)
//   bunches   `count` bunches of `bunch_length`, one every `bunch_spacing` (start to start)
//   table     a two-column file (t [s], relative power), linear between rows, zero outside,
//             normalised by its own integral
// Sources hand the heating term the mean of g over the window an evaluation stands for,
// computed from the exact cumulative integral G(t), so the energy a step deposits is the
// profile's integral over that step, however short the bunches are against the step.
#pragma once

#include <string>
#include <vector>

#include "armando/params.hpp"
#include "armando/registry.hpp"

namespace armando::sources {

class TimeProfile {
 public:
  // The profile parameters every timed source declares (see parameters()).
  static std::vector<ParamSpec> parameters(const char* default_profile);
  TimeProfile(const Params& p, const ModelContext& ctx);

  double rate(double t) const;        // g(t) [1/s]
  double cumulative(double t) const;  // G(t) = integral of g up to t, in [0, 1]
  // Mean of g over the window an evaluation at time t with step dt stands for:
  // [t - dt/2, t + dt/2], cut at t = 0 where the run starts. With the predictor-corrector
  // (rates at mid-step) the windows are the steps; with leap-frog (energy at half steps)
  // they are the half-step intervals, and the first, [0, dt/2], is the first half step.
  // dt = 0 gives g(t).
  double mean_over_step(double t, double dt) const;
  double begin() const { return t_begin_; }  // first time g may be non-zero [s]
  double end() const { return t_end_; }      // last time g may be non-zero [s]
  std::string describe() const;

 private:
  enum class Kind { constant, bunches, table } kind_ = Kind::constant;
  double start_ = 0, duration_ = 0;  // constant
  long count_ = 1;
  double length_ = 0, spacing_ = 0;  // bunches
  std::vector<double> t_, g_, G_;    // table: times, normalised rates, cumulative at rows
  double t_begin_ = 0, t_end_ = 0;
};

}  // namespace armando::sources
