// VERIFICATION D4: two bonded discs in tension, compression, shear and rotation. The force
// follows the linear law of PHYSICS §4 within 0.1 %, the bond fails on the step where the
// prescribed displacement first exceeds the analytic failure displacement, and partial
// breaking moves chi1 to where the tension criterion holds with equality.
#include <gtest/gtest.h>

#include <cmath>

#include "bonds/hopkins_contact.hpp"
#include "contact/calibration.hpp"
#include "test_scene.hpp"

using namespace floes;

namespace {

constexpr double kR = 50.0;  // disc radius, m
constexpr double kH = 1.2;   // thickness, m

struct BondedPair {
  ElementStore e;
  Domain dom{-1e4, 1e4, -1e4, 1e4};
  std::unique_ptr<HopkinsContact> c;
  double L = 2 * kR, kn = 0, ks = 0;
  explicit BondedPair(HopkinsParams p) {
    ElementInit a;
    a.radius = kR;
    a.ice_area = constants_area();
    a.ice_volume = a.ice_area * kH;
    a.kind = ElementKind::Fixed;  // both prescribed: the test moves j kinematically
    e.add(a);
    a.x = 2 * kR;
    e.add(a);
    p.zeta_b = 0;
    p.ridging = false;
    c = std::make_unique<HopkinsContact>(p);
    c->bonds().add(e, dom, {0, 1, L});  // L = 2 min(r_i, r_j)
    const BondStiffness k = c->stiffness(0);
    kn = k.k_n;
    ks = k.k_s;
  }
  static double constants_area() { return 3.14159265358979 * kR * kR; }
};

HopkinsParams params(double nu) {
  HopkinsParams p;
  p.E = 2.0e9;
  p.nu = nu;
  p.sigma_t0 = 4.0e5;
  p.sigma_c0 = 1.1e6;
  p.friction_angle = 35.0 * M_PI / 180.0;
  return p;
}

// Runs the prescribed motion until the bond breaks; returns the break step (or -1).
long run_until_break(BondedPair& b, double vx, double vy, double omega, double dt, long nmax,
                     const std::function<void(long, const ElementStore&)>& check) {
  b.e.vx[1] = vx;
  b.e.vy[1] = vy;
  b.e.omega[1] = omega;
  scene::Stepper st{b.e, *b.c, b.dom, 1.0, 0.0, 0, {}, {}, {}, 0};
  st.dt = dt;
  st.init();
  for (long n = 1; n <= nmax; ++n) {
    st.step();
    if (b.c->bonds().count_intact() == 0) return n;
    check(n, b.e);
  }
  return -1;
}

}  // namespace

TEST(D4BondedPair, TensionForceAndFailureStep) {
  BondedPair b(params(0.3));
  const HopkinsParams& p = b.c->params();
  const double v = 1e-3, dt = 0.37;
  const double delta_f = p.sigma_t0 * kH / b.kn;  // k_n delta = sigma_t0 h_b
  const long n_f = static_cast<long>(std::floor(delta_f / (v * dt))) + 1;
  ASSERT_GT(n_f, 20);
  const long n = run_until_break(b, v, 0, 0, dt, 10 * n_f, [&](long s, const ElementStore& e) {
    const double expect = b.kn * b.L * (e.x[1] - e.x[0] - 2 * kR);  // pull on i towards j
    ASSERT_NEAR(e.fx[0], expect, 1e-3 * std::abs(expect)) << "step " << s;
    ASSERT_NEAR(e.fy[0], 0.0, 1e-9 * std::abs(expect));
  });
  EXPECT_EQ(n, n_f);
  EXPECT_EQ(b.c->bonds().counts().full_tension, 1u);
}

TEST(D4BondedPair, CompressionForceAndFailureStep) {
  BondedPair b(params(0.3));
  const HopkinsParams& p = b.c->params();
  const double v = -1e-3, dt = 0.53;
  const double delta_f = p.sigma_c0 * kH / b.kn;
  const long n_f = static_cast<long>(std::floor(delta_f / (-v * dt))) + 1;
  const long n = run_until_break(b, v, 0, 0, dt, 10 * n_f, [&](long s, const ElementStore& e) {
    const double expect = b.kn * b.L * (e.x[1] - e.x[0] - 2 * kR);  // negative: pushes i away
    // the unbonded contact does not act on a bonded pair
    ASSERT_NEAR(e.fx[0], expect, 1e-3 * std::abs(expect)) << "step " << s;
  });
  EXPECT_EQ(n, n_f);
  EXPECT_EQ(b.c->bonds().counts().full_compression, 1u);
}

TEST(D4BondedPair, ShearForceAndFailureStep) {
  BondedPair b(params(0.2));
  const HopkinsParams& p = b.c->params();
  const double v = 1e-3, dt = 0.29;
  // |sigma_s| = tan(phi) (sigma_n + sigma_t) with sigma_n = 0: k_s delta = tan(phi) sigma_t0 h
  const double delta_f = std::tan(p.friction_angle) * p.sigma_t0 * kH / b.ks;
  const long n_f = static_cast<long>(std::floor(delta_f / (v * dt))) + 1;
  const long n = run_until_break(b, 0, v, 0, dt, 10 * n_f, [&](long s, const ElementStore& e) {
    const double d = e.y[1] - e.y[0];
    ASSERT_NEAR(e.fy[0], b.ks * b.L * d, 1e-3 * b.ks * b.L * d) << "step " << s;
    // torques: the shear force acts at the bond centre, half-way between the centres
    ASSERT_NEAR(e.torque[0], kR * b.ks * b.L * d, 1e-3 * kR * b.ks * b.L * d);
  });
  EXPECT_EQ(n, n_f);
  EXPECT_EQ(b.c->bonds().counts().full_shear, 1u);
}

TEST(D4BondedPair, RotationMomentAndPartialBreak) {
  // nu = 1/3: central bonds (k_s = 0), so only the tension criterion acts in bending
  HopkinsParams p0 = params(1.0 / 3.0);
  p0.sigma_c0 = 1e7;  // the compressed end holds; only the tension end moves
  BondedPair b(p0);
  ASSERT_EQ(b.ks, 0.0);
  const HopkinsParams& p = b.c->params();
  const double omega = 1e-6, dt = 0.41;
  const double sig_tension = p.sigma_t0 * kH;
  // sigma_n(chi) = k_n theta L (chi - 1/2): the end chi = 0 reaches -sigma_t at theta_f
  const double theta_f = 2 * sig_tension / (b.kn * b.L);
  const long n_f = static_cast<long>(std::floor(theta_f / (omega * dt))) + 1;
  long first_partial = -1;
  run_until_break(b, 0, 0, omega, dt, 3 * n_f, [&](long s, const ElementStore& e) {
    const double theta = e.theta[1];
    const double chi1 = b.c->bonds().chi1[0];
    if (chi1 > 0 && first_partial < 0) first_partial = s;
    if (chi1 == 0) {
      // elastic bending moment on j: k_n L^3 theta / 12 (restoring)
      const double m = b.kn * b.L * b.L * b.L * theta / 12;
      ASSERT_NEAR(e.torque[1], -m, 1e-3 * m) << "step " << s;
    } else {
      // the linear criterion: chi1 = 1/2 - sigma_t / (k_n theta L)
      ASSERT_NEAR(chi1, 0.5 - sig_tension / (b.kn * theta * b.L), 1e-4) << "step " << s;
      ASSERT_DOUBLE_EQ(b.c->bonds().chi2[0], 1.0);
    }
  });
  EXPECT_EQ(first_partial, n_f);
  EXPECT_GT(b.c->bonds().counts().partial, 0u);
  EXPECT_EQ(b.c->bonds().counts().full(), 0u);
}
