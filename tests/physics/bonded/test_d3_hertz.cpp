// VERIFICATION D3: the `hertz` lab contact follows the Hertz law F = (4/3) E* sqrt(R*) d^(3/2)
// within 1 % over a quasi-static loading curve, and a head-on collision lasts the Hertz
// contact time t_c = 2 I d_max / v (I = int_0^1 (1 - x^(5/2))^(-1/2) dx,
// d_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5); Johnson 1985, §11.4) within 1 %.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/hertz.hpp"
#include "test_scene.hpp"

using namespace floes;

namespace {
ElementInit sphere(double x, double r, ElementKind kind) {
  ElementInit a;
  a.x = x;
  a.radius = r;
  a.ice_area = 3.14159265358979 * r * r;
  a.ice_volume = a.ice_area * 0.1;
  a.kind = kind;
  return a;
}
}  // namespace

TEST(D3Hertz, LoadDisplacementCurve) {
  const HertzParams p{7.0e10, 0.3, 0.5, 0.0};
  ElementStore e;
  e.add(sphere(0.0, 0.01, ElementKind::Fixed));
  e.add(sphere(0.025, 0.015, ElementKind::Fixed));
  e.vx[1] = -1e-4;  // pressed in slowly (prescribed)
  HertzContact c(p);
  scene::Stepper st{e, c, Domain{-1, 1, -1, 1}, 1e-3, 0.01, 0, {}, {}, {}, 0};
  st.init();
  const double r_star = 0.01 * 0.015 / 0.025;
  int loaded = 0;
  for (int n = 0; n < 1000; ++n) {
    st.step();
    const double delta = 0.025 - (e.x[1] - e.x[0]);
    if (delta <= 0) continue;
    const double exact = (4.0 / 3.0) * p.e_star() * std::sqrt(r_star) * std::pow(delta, 1.5);
    ASSERT_NEAR(-e.fx[0], exact, 0.01 * exact) << "delta " << delta;
    ++loaded;
  }
  EXPECT_GT(loaded, 400);
}

TEST(D3Hertz, CollisionContactTime) {
  const HertzParams p{1.0e8, 0.3, 0.0, 0.0};
  ElementStore e;
  const double r = 0.05, v = 0.5;
  e.add(sphere(0.0, r, ElementKind::Mobile));
  e.add(sphere(2 * r + 1e-4, r, ElementKind::Mobile));
  e.vx[0] = 0.5 * v;
  e.vx[1] = -0.5 * v;
  HertzContact c(p);
  const double m_star = 0.5 * e.mass[0], r_star = 0.5 * r;
  const double d_max = std::pow(15 * m_star * v * v / (16 * p.e_star() * std::sqrt(r_star)), 0.4);
  // I by Simpson after x = 1 - u^2 (regular integrand)
  double I = 0;
  const int nq = 20000;
  for (int k = 0; k <= nq; ++k) {
    const double u = static_cast<double>(k) / nq;
    const double x = 1 - u * u;
    const double den = 1 - std::pow(x, 2.5);
    const double f = k == 0 ? 2.0 / std::sqrt(2.5) : 2 * u / std::sqrt(den);
    I += (k == 0 || k == nq ? 1 : (k % 2 ? 4 : 2)) * f / (3.0 * nq);
  }
  const double t_c = 2 * I * d_max / v;
  const double dt = t_c / 2000;
  scene::Stepper st{e, c, Domain{-1, 1, -1, 1}, dt, 0.01, 0, {}, {}, {}, 0};
  st.init();
  double t = 0, t_in = -1, t_out = -1;
  for (int n = 0; n < 100000 && t_out < 0; ++n) {
    st.step();
    t += dt;
    const bool touching = e.x[1] - e.x[0] < 2 * r;
    if (touching && t_in < 0) t_in = t;
    if (!touching && t_in >= 0) t_out = t;
  }
  ASSERT_GT(t_out, 0);
  std::printf("contact time %.6e s, Hertz %.6e s (I = %.6f)\n", t_out - t_in, t_c, I);
  EXPECT_NEAR(t_out - t_in, t_c, 0.01 * t_c);
  EXPECT_NEAR(e.vx[1] - e.vx[0], v, 1e-3 * v);  // elastic: restitution 1
}
