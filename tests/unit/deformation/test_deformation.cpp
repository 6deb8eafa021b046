// Strain-rate invariants (src/io/deformation.hpp) of velocity fields linear in x and y, for
// which the centred and one-sided differences are exact: a pure divergence u = a x, v = a y
// (D = 2a, S = 0), a pure shear u = a y, v = a x (D = 0, S = 2a) and u = a x, v = -a y
// (D = 0, S = 2a), a rigid rotation u = -w y, v = w x and a translation (D = S = 0), on a
// grid with holes (cells without ice); then the statistics on a field of known values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "io/deformation.hpp"

using namespace floes;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const DeformationGrid kGrid{12, 9, 8e3, 6e3};

// Cell-centred velocities of (x, y) -> (u, v); cells in `holes` have none.
void sample(const std::function<void(double, double, double&, double&)>& vel,
            std::vector<double>& u, std::vector<double>& v, bool holes) {
  const std::size_t n = static_cast<std::size_t>(kGrid.nx) * kGrid.ny;
  u.assign(n, 0);
  v.assign(n, 0);
  for (int j = 0; j < kGrid.ny; ++j)
    for (int i = 0; i < kGrid.nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * kGrid.nx + i;
      const double x = (i + 0.5) * kGrid.dx + 3e5, y = (j + 0.5) * kGrid.dy - 2e5;
      vel(x, y, u[c], v[c]);
      // holes: a lead column, an isolated cell and a corner (one-sided differences beside them)
      if (holes && (i == 5 || (i == 9 && j == 4) || (i <= 1 && j <= 1))) u[c] = v[c] = kNaN;
    }
}

// Every cell with a strain rate has D and S as given to round-off (64 ulp of the largest
// velocity over the smaller cell size), and every cell with a velocity has a strain rate
// (each has a neighbour with a velocity along x and along y).
void expect_field(const std::vector<double>& u, const std::vector<double>& v, double d_exact,
                  double s_exact) {
  double umax = 0;
  for (std::size_t c = 0; c < u.size(); ++c)
    if (std::isfinite(u[c])) umax = std::max(umax, std::hypot(u[c], v[c]));
  const double tol =
      64 * std::numeric_limits<double>::epsilon() * umax / std::min(kGrid.dx, kGrid.dy);
  const StrainRateFields f = strain_rate_invariants(kGrid, u, v);
  std::size_t defined = 0;
  for (std::size_t c = 0; c < u.size(); ++c) {
    if (!std::isfinite(u[c])) {
      EXPECT_TRUE(std::isnan(f.total[c])) << c;
      continue;
    }
    ASSERT_TRUE(std::isfinite(f.total[c])) << "cell " << c;
    ++defined;
    EXPECT_NEAR(f.divergence[c], d_exact, tol) << c;
    EXPECT_NEAR(f.shear[c], s_exact, tol) << c;
    EXPECT_NEAR(f.total[c], std::hypot(d_exact, s_exact), tol) << c;
  }
  EXPECT_GT(defined, u.size() / 2);
}

}  // namespace

TEST(Deformation, PureDivergence) {
  const double a = 3e-6;  // s-1
  for (bool holes : {false, true}) {
    std::vector<double> u, v;
    sample([&](double x, double y, double& uu, double& vv) { uu = a * x, vv = a * y; }, u, v,
           holes);
    expect_field(u, v, 2 * a, 0.0);
    // convergence: the same with the sign of D
    for (auto& q : u) q = -q;
    for (auto& q : v) q = -q;
    expect_field(u, v, -2 * a, 0.0);
  }
}

TEST(Deformation, PureShear) {
  const double a = 2e-6;
  for (bool holes : {false, true}) {
    std::vector<double> u, v;
    sample([&](double x, double y, double& uu, double& vv) { uu = a * y, vv = a * x; }, u, v,
           holes);
    expect_field(u, v, 0.0, 2 * a);
    sample([&](double x, double y, double& uu, double& vv) { uu = a * x, vv = -a * y; }, u, v,
           holes);
    expect_field(u, v, 0.0, 2 * a);
    // simple shear u = a y: D = 0, S = a (half rotation, half pure shear)
    sample([&](double, double y, double& uu, double& vv) { uu = a * y, vv = 0; }, u, v, holes);
    expect_field(u, v, 0.0, a);
  }
}

TEST(Deformation, RigidMotionHasNoDeformation) {
  const double w = 1.458e-4, a = 1e-5;  // s-1: rotation at the Coriolis rate
  for (bool holes : {false, true}) {
    std::vector<double> u, v;
    sample([&](double x, double y, double& uu, double& vv) { uu = 0.3 - w * y, vv = -0.1 + w * x; },
           u, v, holes);
    expect_field(u, v, 0.0, 0.0);  // velocities ~ w x ~ 50 m/s: round-off ~ 1e-16 u/dx
    // combined: rotation + divergence + shear -> only the deformation parts
    sample(
        [&](double x, double y, double& uu, double& vv) {
          uu = -w * y + a * x + 0.5 * a * y;
          vv = w * x + a * y + 0.5 * a * x;
        },
        u, v, holes);
    expect_field(u, v, 2 * a, a);
  }
}

TEST(Deformation, CellsWithoutNeighboursHaveNoStrainRate) {
  const DeformationGrid g{3, 3, 1e3, 1e3};
  std::vector<double> u(9, kNaN), v(9, kNaN);
  u[4] = v[4] = 1.0;  // the centre alone
  const StrainRateFields f = strain_rate_invariants(g, u, v);
  for (double e : f.total) EXPECT_TRUE(std::isnan(e));
  EXPECT_THROW(strain_rate_invariants(g, std::vector<double>(8, 0.0), v), Error);
}

TEST(Deformation, Statistics) {
  // eps known per cell: 10 cells, 4 of them above 0.1 day-1; the tail exponent from the MLE
  // alpha = 1 + n / sum ln(eps/eps_min).
  const double day = 86400.0;
  StrainRateFields f;
  const std::vector<double> eps = {0.01, 0.02, 0.05, 0.05, 0.08, 0.1, 0.2, 0.4, 0.8, kNaN, 0.15};
  for (double e : eps) {
    f.total.push_back(e / day);
    f.divergence.push_back(std::isnan(e) ? kNaN : 0.6 * e / day);
    f.shear.push_back(std::isnan(e) ? kNaN : 0.8 * e / day);
  }
  DeformationStatsParams p;
  p.lkf_threshold = 0.1 / day;
  p.tail_min = 0.1 / day;
  const DeformationStats s = deformation_statistics(f, p);
  EXPECT_EQ(s.cells, 10u);
  double sum = 0;
  for (double e : eps)
    if (!std::isnan(e)) sum += e;
  EXPECT_NEAR(s.mean_total * day, sum / 10, 1e-15);
  EXPECT_NEAR(s.mean_divergence * day, 0.6 * sum / 10, 1e-15);
  EXPECT_NEAR(s.mean_shear * day, 0.8 * sum / 10, 1e-15);
  EXPECT_DOUBLE_EQ(s.lkf_fraction, 0.4);  // 0.2, 0.4, 0.8, 0.15 (> 0.1; 0.1 itself is not)
  EXPECT_EQ(s.tail_cells, 5u);            // >= 0.1
  const double sl = std::log(1.0) + std::log(2.0) + std::log(4.0) + std::log(8.0) + std::log(1.5);
  EXPECT_NEAR(s.tail_exponent, 1 + 5 / sl, 1e-14);
  // A sample drawn from p(eps) = (alpha-1)/eps_min (eps/eps_min)^-alpha at its quantiles:
  // the MLE recovers alpha to O(1/n).
  const double alpha = 2.5;
  StrainRateFields q;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double pr = (k + 0.5) / n;
    const double e = p.tail_min * std::pow(1.0 - pr, -1.0 / (alpha - 1.0));
    q.total.push_back(e);
    q.divergence.push_back(0.0);
    q.shear.push_back(e);
  }
  EXPECT_NEAR(deformation_statistics(q, p).tail_exponent, alpha, 1e-3);
  p.tail_min = 0;
  EXPECT_THROW(deformation_statistics(f, p), Error);
}
