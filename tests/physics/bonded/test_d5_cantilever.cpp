// VERIFICATION D5: a cantilever of bonded discs with a tip load deflects as Euler-Bernoulli,
// delta = P l^3 / (3 E I), within 5 %, with the calibrated bond parameters.
//
// One row of N mobile discs (spacing d) bonded to a clamped (fixed) disc; bonds by gap, width
// L = 2 min(r_i, r_j) = d. Bending of a bond by a relative rotation theta gives the moment
// k_n L^3 theta / 12, so the beam has E I = k_n l0 L^3 / 12 with k_n from the hexagonal
// calibration (k_n = E h / (sqrt3 (1 - nu) L)); l = N d from the clamp centre to the tip.
// The shear springs add a Timoshenko part ~ (k_n / k_s) L^2 / (4 N^2 l0^2) (3 % at N = 10).
#include <gtest/gtest.h>

#include <cmath>

#include "bonds/hopkins_contact.hpp"
#include "test_scene.hpp"

using namespace floes;

namespace {
double tip_deflection(int n, double nu, double& expected) {
  const double d = 100.0, h = 1.0, P = 1.0e4;  // m, m, N
  ElementStore e;
  for (int k = 0; k <= n; ++k) {
    ElementInit a;
    a.x = k * d;
    a.radius = 0.5 * d;
    a.ice_area = d * d;
    a.ice_volume = a.ice_area * h;
    a.kind = k == 0 ? ElementKind::Fixed : ElementKind::Mobile;
    e.add(a);
  }
  Domain dom{-1e4, 1e5, -1e5, 1e5};
  HopkinsParams p;
  p.E = 1.0e9;
  p.nu = nu;
  p.failure = false;
  p.ridging = false;
  p.zeta_b = 0.5;
  HopkinsContact c(p);
  c.bonds().create_by_gap(e, dom, 1e-6);
  EXPECT_EQ(c.bonds().size(), static_cast<std::size_t>(n));
  const BondStiffness k = c.stiffness(0);
  const double L = c.bonds().width[0], EI = k.k_n * d * L * L * L / 12.0, l = n * d;
  expected = P * l * l * l / (3.0 * EI);
  const double m = e.mass[1];
  const double dt = 0.1 * std::sqrt(m / c.max_stiffness(e));
  // global viscous damping near critical for the first bending mode
  const double w1 = 3.516 * std::sqrt(EI / (m / d * std::pow(l, 4)));
  scene::Stepper st{e, c, dom, dt, 0.0, 0, {}, {}, {}, 0};
  st.extra_forces = [&](ElementStore& s) {
    s.fy[n] -= P;
    for (int q = 1; q <= n; ++q) {
      s.fx[q] -= 2 * w1 * s.mass[q] * s.vx[q];
      s.fy[q] -= 2 * w1 * s.mass[q] * s.vy[q];
      s.torque[q] -= 2 * w1 * s.inertia[q] * s.omega[q];
    }
  };
  st.init();
  double prev = 0;
  const long per = static_cast<long>(2 * M_PI / w1 / dt);
  for (long it = 1; it < 200 * per; ++it) {
    st.step();
    if (it % per == 0) {
      const double y = -e.y[n];
      if (std::abs(y - prev) < 1e-6 * std::abs(y)) break;
      prev = y;
    }
  }
  return -e.y[n];
}
}  // namespace

TEST(D5Cantilever, TipDeflectionMatchesEulerBernoulli) {
  for (int n : {10, 20}) {
    for (double nu : {0.2, 0.3}) {  // nu = 1/3 has k_s = 0: a one-row beam is a mechanism
      double expected = 0;
      const double got = tip_deflection(n, nu, expected);
      std::printf("N = %d, nu = %.3f: tip deflection %.6e m, P l^3/(3EI) = %.6e m, ratio %.4f\n", n,
                  nu, got, expected, got / expected);
      EXPECT_NEAR(got, expected, 0.05 * expected) << "N " << n << " nu " << nu;
    }
  }
}
