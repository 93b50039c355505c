// Probe interpolation (armando/probes.hpp) on a 2D lattice: Shepard normalisation returns a
// uniform field exactly anywhere in reach, a linear field within the SPH error (inside the
// fluid the error is the lattice's discrete first moment between particles, measured at most
// 0.0036 of the field's change over one spacing for h = 1.3 dx; near the edge, where the
// support is cut, it grows to a fraction of a spacing), and a point beyond every particle's
// reach reads weight 0 and NaN.
#include "armando/probes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "armando/output_diagnostics.hpp"
#include "sph_fixture.hpp"

namespace {

using armando::Point3;

struct Lattice {
  armando::ParticleSet ps = armando::testing::lattice(2, 30, 0.01, 1000.0, 1.3);
  armando::testing::CubicSplineKernel kernel{2};
  armando::KernelTable table{kernel};
};

}  // namespace

TEST(Probes, UniformFieldIsReturnedExactly) {
  Lattice l;
  for (std::size_t i = 0; i < l.ps.n_real; ++i) {
    l.ps.p[i] = 2.5e5;
    l.ps.e[i] = 3.0e3;
    l.ps.v[0][i] = 1.5;
    l.ps.v[1][i] = -0.25;
  }
  // Inside, near the edge and at a corner particle: wherever any particle reaches.
  const std::vector<Point3> pts = {{0.137, 0.152, 0}, {0.004, 0.21, 0}, {0.29, 0.29, 0}};
  const auto s = armando::sample_probes(l.ps, l.table, pts);
  for (const auto& x : s) {
    EXPECT_GT(x.weight, 0.0);
    EXPECT_NEAR(x.rho, 1000.0, 1e-12 * 1000.0);
    EXPECT_NEAR(x.p, 2.5e5, 1e-12 * 2.5e5);
    EXPECT_NEAR(x.e, 3.0e3, 1e-12 * 3.0e3);
    EXPECT_NEAR(x.v[0], 1.5, 1e-12);
    EXPECT_NEAR(x.v[1], -0.25, 1e-12);
    EXPECT_TRUE(std::isnan(x.temperature));  // no temperature field
  }
  // Inside the fluid the weight is the lattice's partition of unity.
  EXPECT_NEAR(s[0].weight, 1.0, 2e-3);
}

TEST(Probes, LinearFieldWithinTheSphError) {
  Lattice l;
  for (std::size_t i = 0; i < l.ps.n_real; ++i)
    l.ps.p[i] = 1e5 + 2e6 * l.ps.x[0][i] - 5e5 * l.ps.x[1][i];
  const auto exact = [](const Point3& x) { return 1e5 + 2e6 * x[0] - 5e5 * x[1]; };
  const double step = 2e6 * 0.01;  // the field's change over one spacing
  // A line across the inside (more than a support from the edges) and one near the edge.
  const auto inside = armando::line_points({0.08, 0.1, 0}, {0.21, 0.17, 0}, 25);
  const auto s_in = armando::sample_probes(l.ps, l.table, inside);
  for (std::size_t k = 0; k < inside.size(); ++k)
    EXPECT_NEAR(s_in[k].p, exact(inside[k]), 1e-2 * step) << k;
  const std::vector<Point3> edge = {{0.002, 0.15, 0}, {0.15, 0.289, 0}};
  const auto s_edge = armando::sample_probes(l.ps, l.table, edge);
  for (std::size_t k = 0; k < edge.size(); ++k)
    EXPECT_NEAR(s_edge[k].p, exact(edge[k]), 0.5 * step) << k;
}

TEST(Probes, PointOutOfReachReadsNothing) {
  Lattice l;
  const auto s = armando::sample_probes(l.ps, l.table, {{1.0, 1.0, 0}});
  EXPECT_EQ(s[0].weight, 0.0);
  EXPECT_TRUE(std::isnan(s[0].rho));
}

TEST(Probes, LineAndPlanePoints) {
  const auto line = armando::line_points({0, 0, 0}, {1, 2, 0}, 5);
  ASSERT_EQ(line.size(), 5u);
  EXPECT_DOUBLE_EQ(line[4][1], 2.0);
  EXPECT_DOUBLE_EQ(line[1][0], 0.25);
  const auto plane = armando::plane_points({0, 0, 0}, {1, 0, 0}, {0, 0, 2}, 4, 2);
  ASSERT_EQ(plane.size(), 8u);
  EXPECT_DOUBLE_EQ(plane[0][0], 0.125);  // cell centres, u fastest
  EXPECT_DOUBLE_EQ(plane[1][0], 0.375);
  EXPECT_DOUBLE_EQ(plane[4][2], 1.5);
}
