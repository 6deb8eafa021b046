// VERIFICATION D9: two bonded plates pushed together ridge at their contact (PHYSICS §5).
// Ice and snow volume are conserved to round-off (ridging never changes them), the volume
// gained by thickening equals the volume of the lost area, sum A_new dh = -sum h_old dA, the
// area lost equals L_c times the plastic overlap, and the footprint radius follows the area.
#include <gtest/gtest.h>

#include <cmath>

#include "bonds/hopkins_contact.hpp"
#include "bonds/lattice.hpp"
#include "test_scene.hpp"

using namespace floes;

namespace {

struct Plates {
  ElementStore e;
  Domain dom{-1e5, 1e5, -1e5, 1e5};
  std::size_t n_a = 0;
  double d = 100.0;
  void build(bool coast) {
    HexLatticeSpec a;
    a.nx = 8;
    a.ny = 6;
    a.spacing = d;
    a.thickness = 1.0;
    make_hex_lattice(e, a);
    n_a = e.size();
    HexLatticeSpec b = a;
    b.x0 = 8.0 * d + 1.0;  // a 1 m gap between the plates, row by row
    b.thickness = 2.0;
    make_hex_lattice(e, b);
    for (std::size_t k = n_a; k < e.size(); ++k) e.snow_volume[k] = 0.1 * e.ice_area[k];
    e.update_mass();
    // pushers: the outer column of each plate moves inwards (a coast: plate B held still)
    for (std::size_t k = 0; k < e.size(); ++k) {
      const bool left = k < n_a && e.x[k] < 0.6 * d;
      const bool right = k >= n_a && e.x[k] > b.x0 + 7.4 * d;
      if (left || right) e.kind[k] = static_cast<std::uint8_t>(ElementKind::Fixed);
      if (left) e.vx[k] = 0.2;
      if (right) e.vx[k] = coast ? 0.0 : -0.2;
      if (coast && k >= n_a) e.kind[k] = static_cast<std::uint8_t>(ElementKind::Fixed);
    }
  }
};

HopkinsParams ridge_params() {
  HopkinsParams p;
  p.E = 1.0e9;
  p.nu = 0.3;
  p.failure = false;  // the plates stay whole; ridging happens between them
  p.c_r = 2.6e4;
  p.mu = 0.3;
  return p;
}

}  // namespace

TEST(D9Ridging, VolumeConservedThicknessGainEqualsAreaLoss) {
  Plates s;
  s.build(false);
  HopkinsContact c(ridge_params());
  BondTable& bonds = c.bonds();
  // bond each plate internally (no bonds across the gap)
  for (std::size_t a = 0; a < s.e.size(); ++a)
    for (std::size_t b = a + 1; b < s.e.size(); ++b) {
      if ((a < s.n_a) != (b < s.n_a)) continue;
      if (s.e.is_fixed(a) && s.e.is_fixed(b)) continue;
      if (std::hypot(s.e.x[b] - s.e.x[a], s.e.y[b] - s.e.y[a]) < 1.01 * s.d)
        bonds.add(s.e, s.dom, {a, b, s.d / std::sqrt(3.0)});
    }
  const ElementStore before = s.e;
  double V0 = 0, Vs0 = 0, A0 = 0;
  for (std::size_t k = 0; k < s.e.size(); ++k) {
    V0 += s.e.ice_volume[k];
    Vs0 += s.e.snow_volume[k];
    A0 += s.e.ice_area[k];
  }
  const double m = s.e.mass[1];
  const double dt = 0.1 * std::sqrt(m / c.max_stiffness(s.e));
  scene::Stepper st{s.e, c, s.dom, dt, 0.2 * s.d, 20, {}, {}, {}, 0};
  st.init();
  const long n = static_cast<long>(20.0 / (0.2 * dt));  // 20 m of closing per pusher
  for (long k = 0; k < n; ++k) st.step();
  double V = 0, Vs = 0, A = 0, lhs = 0, rhs = 0, lost_a = 0, lost_b = 0;
  for (std::size_t k = 0; k < s.e.size(); ++k) {
    V += s.e.ice_volume[k];
    Vs += s.e.snow_volume[k];
    A += s.e.ice_area[k];
    const double dA = s.e.ice_area[k] - before.ice_area[k];
    const double dh = s.e.thickness(k) - before.thickness(k);
    lhs += s.e.ice_area[k] * dh;
    rhs += -before.thickness(k) * dA;
    (k < s.n_a ? lost_a : lost_b) -= dA;
    EXPECT_NEAR(s.e.radius[k], std::sqrt(s.e.eta[k] * s.e.ice_area[k] / M_PI),
                1e-12 * s.e.radius[k]);
  }
  std::printf("area lost %.6e m2 (plate A %.4e, plate B %.4e), ridged %.6e m2\n", A0 - A, lost_a,
              lost_b, c.ridged_area());
  EXPECT_EQ(V, V0);  // bit for bit: ridging never changes volumes
  EXPECT_EQ(Vs, Vs0);
  EXPECT_GT(A0 - A, 1e-3 * A0);  // ridging happened
  EXPECT_NEAR(A0 - A, c.ridged_area(), 1e-12 * A0);
  EXPECT_NEAR(lhs, rhs, 1e-12 * V0);
  EXPECT_GT(lost_a, lost_b);  // the thinner plate loses more area
  EXPECT_EQ(c.bonds().count_intact(), c.bonds().size());
}

TEST(D9Ridging, CoastKeepsItsAreaIceLosesAll) {
  Plates s;
  s.build(true);
  HopkinsContact c(ridge_params());
  for (std::size_t a = 0; a < s.n_a; ++a)
    for (std::size_t b = a + 1; b < s.n_a; ++b) {
      if (s.e.is_fixed(a) && s.e.is_fixed(b)) continue;
      if (std::hypot(s.e.x[b] - s.e.x[a], s.e.y[b] - s.e.y[a]) < 1.01 * s.d)
        c.bonds().add(s.e, s.dom, {a, b, s.d / std::sqrt(3.0)});
    }
  const ElementStore before = s.e;
  const double dt = 0.1 * std::sqrt(s.e.mass[1] / c.max_stiffness(s.e));
  scene::Stepper st{s.e, c, s.dom, dt, 0.2 * s.d, 20, {}, {}, {}, 0};
  st.init();
  const long n = static_cast<long>(10.0 / (0.2 * dt));
  for (long k = 0; k < n; ++k) st.step();
  double lost_ice = 0;
  for (std::size_t k = 0; k < s.e.size(); ++k) {
    if (k >= s.n_a)
      EXPECT_EQ(s.e.ice_area[k], before.ice_area[k]);
    else
      lost_ice += before.ice_area[k] - s.e.ice_area[k];
  }
  EXPECT_GT(lost_ice, 0.0);
  EXPECT_NEAR(lost_ice, c.ridged_area(), 1e-12 * lost_ice);
}
