// Prescribed rigid motion of a wall, shared by the boundary models: a constant velocity, a
// sinusoid (wave makers, shaken tanks) or a table of displacements (pistons). The wall is
// where it was given at t = 0, displaced by displacement(t); velocity(t) is its derivative.
//   constant:    d(t) = V t
//   sinusoidal:  d(t) = A (sin(2 pi f t + phi) - sin phi),   v = 2 pi f A cos(2 pi f t + phi)
//   table:       rows (t, d_1 .. d_dim), linear in between (v: the segment's slope), held
//                at the end values outside the table (v = 0 there).
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "armando/params.hpp"

namespace armando::walls {

using Vec = std::array<double, 3>;

// A 1-, 2- or 3-component list from the case as a 3-vector; more components than the case
// has dimensions is an error naming the key.
inline Vec vec_param(const Params& p, const std::string& key, int dim) {
  const auto& v = p.reals(key);
  if (v.size() != static_cast<std::size_t>(dim) && v.size() != 3)
    p.fail(key, "needs " + std::to_string(dim) + " components (the case is " + std::to_string(dim) +
                    "D), got " + std::to_string(v.size()));
  Vec out{0, 0, 0};
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (static_cast<int>(k) >= dim && v[k] != 0.0)
      p.fail(key, "component " + std::to_string(k + 1) + " is nonzero but the case is " +
                      std::to_string(dim) + "D");
    out[k] = v[k];
  }
  return out;
}

class Motion {
 public:
  static std::vector<ParamSpec> parameters() {
    return {
        ParamSpec::choice("motion", {"constant", "sinusoidal", "table"},
                          "how the wall moves: constant velocity, sinusoid, or a table of "
                          "displacements")
            .def("constant"),
        ParamSpec::reals("velocity", "m/s", "wall velocity (motion: constant); [0, 0, 0]: at rest")
            .def(std::vector<double>{0.0, 0.0, 0.0}),
        ParamSpec::reals("amplitude", "m", "displacement amplitude (motion: sinusoidal)")
            .def(std::vector<double>{0.0, 0.0, 0.0}),
        ParamSpec::real("frequency", "Hz", "frequency f (motion: sinusoidal)")
            .def(0.0)
            .at_least(0.0),
        ParamSpec::real("phase", "rad", "phase phi (motion: sinusoidal)").def(0.0),
        ParamSpec::reals("table", "",
                         "rows t [s], displacement [m] (one value per dimension), times "
                         "increasing (motion: table)")
            .def(std::vector<double>{}),
    };
  }

  Motion() = default;
  Motion(const Params& p, int dim) : dim_(dim) {
    const std::string& m = p.string("motion");
    if (m == "constant") {
      type_ = Type::constant;
      v_ = vec_param(p, "velocity", dim);
    } else if (m == "sinusoidal") {
      type_ = Type::sinusoidal;
      a_ = vec_param(p, "amplitude", dim);
      omega_ = 2.0 * std::numbers::pi * p.real("frequency");
      phase_ = p.real("phase");
    } else {
      type_ = Type::table;
      table_ = p.reals("table");
      const std::size_t row = 1 + static_cast<std::size_t>(dim);
      if (table_.size() < 2 * row || table_.size() % row != 0)
        p.fail("table", "needs at least two rows of " + std::to_string(row) +
                            " values (t, then one displacement per dimension)");
      for (std::size_t r = row; r < table_.size(); r += row)
        if (!(table_[r] > table_[r - row])) p.fail("table", "times must increase row by row");
    }
    moving_ = type_ == Type::table || (type_ == Type::constant && v_ != Vec{0, 0, 0}) ||
              (type_ == Type::sinusoidal && a_ != Vec{0, 0, 0} && omega_ > 0);
  }

  bool moving() const { return moving_; }

  Vec displacement(double t) const {
    Vec d{0, 0, 0};
    if (type_ == Type::constant) {
      for (int k = 0; k < 3; ++k) d[k] = v_[k] * t;
    } else if (type_ == Type::sinusoidal) {
      const double s = std::sin(omega_ * t + phase_) - std::sin(phase_);
      for (int k = 0; k < 3; ++k) d[k] = a_[k] * s;
    } else if (type_ == Type::table) {
      table_at(t, &d, nullptr);
    }
    return d;
  }

  Vec velocity(double t) const {
    Vec v{0, 0, 0};
    if (type_ == Type::constant) {
      v = v_;
    } else if (type_ == Type::sinusoidal) {
      const double c = omega_ * std::cos(omega_ * t + phase_);
      for (int k = 0; k < 3; ++k) v[k] = a_[k] * c;
    } else if (type_ == Type::table) {
      table_at(t, nullptr, &v);
    }
    return v;
  }

 private:
  enum class Type { constant, sinusoidal, table };

  void table_at(double t, Vec* d, Vec* v) const {
    const std::size_t row = 1 + static_cast<std::size_t>(dim_);
    const std::size_t rows = table_.size() / row;
    auto at = [&](std::size_t r, int k) {
      return table_[r * row + 1 + static_cast<std::size_t>(k)];
    };
    if (t <= table_[0] || t >= table_[(rows - 1) * row]) {
      const std::size_t r = t <= table_[0] ? 0 : rows - 1;
      for (int k = 0; k < dim_; ++k) {
        if (d) (*d)[k] = at(r, k);
        if (v) (*v)[k] = 0.0;
      }
      return;
    }
    std::size_t r = 0;
    while (table_[(r + 1) * row] < t) ++r;
    const double t0 = table_[r * row], t1 = table_[(r + 1) * row], s = (t - t0) / (t1 - t0);
    for (int k = 0; k < dim_; ++k) {
      if (d) (*d)[k] = at(r, k) + s * (at(r + 1, k) - at(r, k));
      if (v) (*v)[k] = (at(r + 1, k) - at(r, k)) / (t1 - t0);
    }
  }

  Type type_ = Type::constant;
  int dim_ = 3;
  bool moving_ = false;
  Vec v_{0, 0, 0}, a_{0, 0, 0};
  double omega_ = 0.0, phase_ = 0.0;
  std::vector<double> table_;
};

}  // namespace armando::walls
