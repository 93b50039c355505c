#include "time_profile.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "armando/error.hpp"

namespace armando::sources {

std::vector<ParamSpec> TimeProfile::parameters(const char* default_profile) {
  return {ParamSpec::choice("profile", {"constant", "bunches", "table"},
                            "deposition in time: constant over `duration` (DTFLUKA), a train "
                            "of bunches, or a tabulated profile from `profile_file`")
              .def(default_profile),
          ParamSpec::real("start", "s", "time the deposition starts").def(0.0).at_least(0.0),
          ParamSpec::real("duration", "s", "constant: deposition time (DTFLUKA)")
              .def(0.0)
              .at_least(0.0),
          ParamSpec::integer("bunches", "bunches: number of bunches").def(1L).at_least(1),
          ParamSpec::real("bunch_length", "s", "bunches: length of one bunch (constant power)")
              .def(0.0)
              .at_least(0.0),
          ParamSpec::real("bunch_spacing", "s",
                          "bunches: time from the start of one bunch to the start of the next")
              .def(0.0)
              .at_least(0.0),
          ParamSpec::string("profile_file",
                            "table: file of rows 't [s]  relative power' (relative to the case "
                            "file; '#' starts a comment), normalised by its integral")
              .def("")};
}

TimeProfile::TimeProfile(const Params& p, const ModelContext& ctx) {
  const std::string kind = p.string("profile");
  start_ = p.real("start");
  if (kind == "constant") {
    kind_ = Kind::constant;
    duration_ = p.real("duration");
    if (!(duration_ > 0))
      p.fail("duration", "profile 'constant' needs a deposition time duration > 0 s (DTFLUKA)");
    t_begin_ = start_;
    t_end_ = start_ + duration_;
  } else if (kind == "bunches") {
    kind_ = Kind::bunches;
    count_ = p.integer("bunches");
    length_ = p.real("bunch_length");
    spacing_ = p.real("bunch_spacing");
    if (!(length_ > 0)) p.fail("bunch_length", "profile 'bunches' needs bunch_length > 0 s");
    if (count_ > 1 && spacing_ < length_)
      p.fail("bunch_spacing", "bunch_spacing (start to start) must be at least bunch_length; got " +
                                  std::to_string(spacing_) + " s < " + std::to_string(length_) +
                                  " s");
    t_begin_ = start_;
    t_end_ = start_ + static_cast<double>(count_ - 1) * spacing_ + length_;
  } else {
    kind_ = Kind::table;
    const std::string name = p.string("profile_file");
    if (name.empty()) p.fail("profile_file", "profile 'table' needs profile_file");
    const std::filesystem::path file = std::filesystem::path(name).is_absolute()
                                           ? std::filesystem::path(name)
                                           : ctx.case_dir / name;
    std::ifstream in(file);
    if (!in) p.fail("profile_file", "cannot open '" + file.string() + "'");
    std::string line;
    int ln = 0;
    while (std::getline(in, line)) {
      ++ln;
      const auto hash = line.find('#');
      if (hash != std::string::npos) line.resize(hash);
      std::istringstream ls(line);
      double t, g;
      if (!(ls >> t)) {
        if (line.find_first_not_of(" \t\r,") == std::string::npos) continue;
        throw InputError(file.string() + ":" + std::to_string(ln) + ": expected 't power', got '" +
                         line + "'");
      }
      if (ls.peek() == ',') ls.get();
      std::string rest;
      if (!(ls >> g) || (ls >> rest) || !std::isfinite(t) || !std::isfinite(g))
        throw InputError(file.string() + ":" + std::to_string(ln) +
                         ": expected two numbers 't power', got '" + line + "'");
      if (g < 0)
        throw InputError(file.string() + ":" + std::to_string(ln) + ": relative power " +
                         std::to_string(g) + " is negative");
      if (!t_.empty() && !(t > t_.back()))
        throw InputError(file.string() + ":" + std::to_string(ln) + ": time " + std::to_string(t) +
                         " s does not increase (previous " + std::to_string(t_.back()) + " s)");
      t_.push_back(start_ + t);
      g_.push_back(g);
    }
    if (t_.size() < 2)
      throw InputError(file.string() + ": a profile needs at least two rows 't power'");
    G_.assign(t_.size(), 0.0);
    for (std::size_t k = 1; k < t_.size(); ++k)
      G_[k] = G_[k - 1] + 0.5 * (g_[k] + g_[k - 1]) * (t_[k] - t_[k - 1]);
    const double total = G_.back();
    if (!(total > 0)) throw InputError(file.string() + ": the profile's integral is zero");
    for (auto& v : g_) v /= total;
    for (auto& v : G_) v /= total;
    if (t_.front() < 0)
      throw InputError(file.string() + ": the profile starts at t = " + std::to_string(t_.front()) +
                       " s, before the run (t = 0)");
    t_begin_ = t_.front();
    t_end_ = t_.back();
  }
}

double TimeProfile::rate(double t) const {
  switch (kind_) {
    case Kind::constant:
      return t >= start_ && t < t_end_ ? 1.0 / duration_ : 0.0;
    case Kind::bunches: {
      if (t < start_ || t >= t_end_) return 0.0;
      const double s = t - start_;
      const long k = count_ > 1 ? std::min(count_ - 1, static_cast<long>(s / spacing_)) : 0;
      return s - static_cast<double>(k) * spacing_ < length_
                 ? 1.0 / (static_cast<double>(count_) * length_)
                 : 0.0;
    }
    case Kind::table: {
      if (t < t_.front() || t >= t_.back()) return 0.0;
      const auto k =
          static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
      const double f = (t - t_[k]) / (t_[k + 1] - t_[k]);
      return (1 - f) * g_[k] + f * g_[k + 1];
    }
  }
  return 0.0;
}

double TimeProfile::cumulative(double t) const {
  switch (kind_) {
    case Kind::constant:
      return std::clamp((t - start_) / duration_, 0.0, 1.0);
    case Kind::bunches: {
      if (t <= start_) return 0.0;
      if (t >= t_end_) return 1.0;
      const double s = t - start_;
      const long k = count_ > 1 ? std::min(count_ - 1, static_cast<long>(s / spacing_)) : 0;
      const double in_bunch = std::min(length_, s - static_cast<double>(k) * spacing_);
      return (static_cast<double>(k) * length_ + in_bunch) /
             (static_cast<double>(count_) * length_);
    }
    case Kind::table: {
      if (t <= t_.front()) return 0.0;
      if (t >= t_.back()) return 1.0;
      const auto k =
          static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
      const double dt = t - t_[k];
      const double slope = (g_[k + 1] - g_[k]) / (t_[k + 1] - t_[k]);
      return G_[k] + g_[k] * dt + 0.5 * slope * dt * dt;
    }
  }
  return 0.0;
}

double TimeProfile::mean_over_step(double t, double dt) const {
  if (!(dt > 0)) return rate(t);
  const double a = std::max(0.0, t - 0.5 * dt), b = t + 0.5 * dt;
  if (b <= t_begin_ || a >= t_end_) return 0.0;
  return (cumulative(b) - cumulative(a)) / (b - a);
}

std::string TimeProfile::describe() const {
  std::ostringstream o;
  switch (kind_) {
    case Kind::constant:
      o << "constant power over " << duration_ << " s from " << start_ << " s";
      break;
    case Kind::bunches:
      o << count_ << " bunches of " << length_ << " s every " << spacing_ << " s from " << start_
        << " s";
      break;
    case Kind::table:
      o << "tabulated profile of " << t_.size() << " rows from " << t_begin_ << " s to " << t_end_
        << " s";
      break;
  }
  return o.str();
}

}  // namespace armando::sources
