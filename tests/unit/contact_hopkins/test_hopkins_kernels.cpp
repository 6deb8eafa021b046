// Unit tests of the Hopkins bond, unbonded-contact, Hertz and calibration kernels (PHYSICS §4-5).
#include <gtest/gtest.h>

#include <cmath>

#include "bonds/bond_table.hpp"
#include "contact/calibration.hpp"
#include "contact/hertz.hpp"
#include "contact/hopkins_bond.hpp"
#include "contact/hopkins_ridge.hpp"
#include "core/error.hpp"

using namespace floes;

namespace {

// World state of bond b (world points from the body-frame end points).
BondWorld world_of(const BondTable& t, const ElementStore& e, std::size_t b) {
  const auto i = t.i[b], j = t.j[b];
  auto rot = [](double th, double px, double py, double& ox, double& oy) {
    ox = std::cos(th) * px - std::sin(th) * py;
    oy = std::sin(th) * px + std::cos(th) * py;
  };
  BondWorld w;
  rot(e.theta[i], t.p1ix[b], t.p1iy[b], w.a1x, w.a1y);
  rot(e.theta[i], t.p2ix[b], t.p2iy[b], w.a2x, w.a2y);
  rot(e.theta[j], t.p1jx[b], t.p1jy[b], w.c1x, w.c1y);
  rot(e.theta[j], t.p2jx[b], t.p2jy[b], w.c2x, w.c2y);
  w.dx = e.x[j] - e.x[i];
  w.dy = e.y[j] - e.y[i];
  return w;
}

struct Pair {
  ElementStore e;
  BondTable t;
  Domain dom{-10, 10, -10, 10};
  double L = 0.6;
  Pair() {
    ElementInit a;
    a.radius = 0.5;
    a.ice_area = 1.0;
    a.ice_volume = 1.0;
    e.add(a);
    a.x = 1.0;
    e.add(a);
    t.add(e, dom, {0, 1, L});
  }
};

// Numerical quadrature (Simpson, 2000 panels) of the bond integrals, from the definitions.
BondForce quadrature(const BondWorld& w, const BondFrame& f, double L, double c1, double c2) {
  BondForce out;
  const int n = 2000;
  for (int k = 0; k <= n; ++k) {
    const double chi = c1 + (c2 - c1) * k / n;
    const double wgt = (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) * (c2 - c1) / (3.0 * n);
    const double sn = f.sn1 + chi * (f.sn2 - f.sn1), ss = f.ss1 + chi * (f.ss2 - f.ss1);
    const double gx = sn * f.bx + ss * f.mx, gy = sn * f.by + ss * f.my;
    const double ax = w.a1x + chi * (w.a2x - w.a1x), ay = w.a1y + chi * (w.a2y - w.a1y);
    const double cx = w.c1x + chi * (w.c2x - w.c1x), cy = w.c1y + chi * (w.c2y - w.c1y);
    out.fx += wgt * L * gx;
    out.fy += wgt * L * gy;
    out.ti += wgt * L * (ax * gy - ay * gx);
    out.tj -= wgt * L * (cx * gy - cy * gx);
  }
  return out;
}

}  // namespace

TEST(BondKernel, EndPointsCoincideAtCreation) {
  Pair p;
  const BondFrame f = bond_frame(world_of(p.t, p.e, 0), {1.0, 1.0});
  EXPECT_NEAR(f.s1x, 0, 1e-15);
  EXPECT_NEAR(f.s2y, 0, 1e-15);
  EXPECT_NEAR(f.mx, 0, 1e-15);
  EXPECT_NEAR(f.my, 1, 1e-15);
  EXPECT_NEAR(f.bx, -1, 1e-15);  // from j towards i
  EXPECT_DOUBLE_EQ(p.t.rest_length[0], 1.0);
}

TEST(BondKernel, TensionCompressionShearRotationClosedForm) {
  const BondStiffness k{2.0e6, 7.0e5};
  for (int mode = 0; mode < 4; ++mode) {
    Pair p;
    const double d = 1e-6;
    if (mode == 0) p.e.x[1] += d;
    if (mode == 1) p.e.x[1] -= d;
    if (mode == 2) p.e.y[1] += d;
    if (mode == 3) p.e.theta[1] += d;
    const BondWorld w = world_of(p.t, p.e, 0);
    const BondFrame f = bond_frame(w, k);
    const BondForce F = bond_force(w, f, p.L, 0, 1);
    const double L = p.L;
    double fx = 0, fy = 0, ti = 0;
    if (mode == 0) {
      fx = k.k_n * L * d;
      ti = 0;
    }
    if (mode == 1) {
      fx = -k.k_n * L * d;
    }
    if (mode == 2) {
      fy = k.k_s * L * d;
      ti = 0.5 * k.k_s * L * d;
    }
    if (mode == 3) {
      fy = -0.5 * d * k.k_s * L;
      ti = d * L * (k.k_n * L * L / 12 - k.k_s / 4);
    }
    const double scale = k.k_n * L * d;  // second-order (geometric) terms are ~1e-7 of it
    EXPECT_NEAR(F.fx, fx, 1e-3 * std::abs(fx) + 1e-6 * scale) << "mode " << mode;
    EXPECT_NEAR(F.fy, fy, 1e-3 * std::abs(fy) + 1e-6 * scale) << "mode " << mode;
    EXPECT_NEAR(F.ti, ti, 1e-3 * std::abs(ti) + 1e-6 * scale) << "mode " << mode;
    // total angular momentum about x_i: T_i + T_j + (x_j - x_i) x F_j = L int (P^i - P^j) x sigma
    // which vanishes to first order in the displacement
    const double tot = F.ti + F.tj + (w.dx * -F.fy - w.dy * -F.fx);
    EXPECT_NEAR(tot, 0.0, 1e-6 * scale) << "mode " << mode;
  }
}

TEST(BondKernel, ClosedFormEqualsQuadratureOnPartialSpan) {
  Pair p;
  p.e.x[1] += 0.013;
  p.e.y[1] -= 0.021;
  p.e.theta[0] = 0.07;
  p.e.theta[1] = -0.11;
  const BondWorld w = world_of(p.t, p.e, 0);
  const BondFrame f = bond_frame(w, {3.0e6, 1.0e6});
  const BondForce a = bond_force(w, f, p.L, 0.17, 0.83);
  const BondForce q = quadrature(w, f, p.L, 0.17, 0.83);
  EXPECT_NEAR(a.fx, q.fx, 1e-10 * std::abs(q.fx));
  EXPECT_NEAR(a.fy, q.fy, 1e-10 * std::abs(q.fy));
  EXPECT_NEAR(a.ti, q.ti, 1e-10 * std::abs(q.ti));
  EXPECT_NEAR(a.tj, q.tj, 1e-10 * std::abs(q.tj));
}

TEST(BondKernel, PartialBreakMovesEndToLinearCriterion) {
  Pair p;
  p.e.theta[1] = 1e-3;  // bending: tension at chi = 0, compression at chi = 1
  const BondStiffness k{2.0e6, 0.0};
  const BondFrame f = bond_frame(world_of(p.t, p.e, 0), k);
  ASSERT_LT(f.sn1, 0);
  ASSERT_GT(f.sn2, 0);
  const BondStrength s{0.25 * -f.sn1, 10 * f.sn2, std::tan(0.5)};
  const BondFailure r = bond_failure(f, s, 0.0, 1.0, 1e-3);
  EXPECT_FALSE(r.broken);
  EXPECT_EQ(r.mode, BondFailureMode::Tension);
  const double chi_exact = (-s.sigma_t - f.sn1) / (f.sn2 - f.sn1);
  EXPECT_NEAR(r.chi1, chi_exact, 1e-14);
  EXPECT_DOUBLE_EQ(r.chi2, 1.0);
  EXPECT_NEAR(f.sn1 + r.chi1 * (f.sn2 - f.sn1), -s.sigma_t, 1e-12 * s.sigma_t);
  // a second check on the new span changes nothing
  const BondFailure again = bond_failure(f, s, r.chi1, r.chi2, 1e-3);
  EXPECT_EQ(again.mode, BondFailureMode::None);
  EXPECT_DOUBLE_EQ(again.chi1, r.chi1);
}

TEST(BondKernel, MohrCoulombShearWithTensionCutoff) {
  Pair p;
  p.e.y[1] += 1e-3;     // shear
  p.e.theta[1] = 2e-4;  // plus a little bending
  const BondStiffness k{2.0e6, 1.5e6};
  const BondFrame f = bond_frame(world_of(p.t, p.e, 0), k);
  const double tphi = std::tan(30.0 * M_PI / 180.0);
  // tension strength chosen so that the shear criterion holds with equality mid-span:
  // the end where tension from bending adds to the shear fails, the other end holds
  const double sn_mid = 0.5 * (f.sn1 + f.sn2), ss_mid = 0.5 * (f.ss1 + f.ss2);
  const BondStrength s{std::abs(ss_mid) / tphi - sn_mid, 1e9, tphi};
  const BondFailure r = bond_failure(f, s, 0.0, 1.0, 1e-3);
  ASSERT_FALSE(r.broken);
  EXPECT_EQ(r.mode, BondFailureMode::Shear);
  // both new ends satisfy every criterion; the moved end with equality
  for (double chi : {r.chi1, r.chi2}) {
    const double sn = f.sn1 + chi * (f.sn2 - f.sn1), ss = f.ss1 + chi * (f.ss2 - f.ss1);
    EXPECT_GE(sn, -s.sigma_t * (1 + 1e-12));
    EXPECT_LE(std::abs(ss), tphi * (sn + s.sigma_t) * (1 + 1e-12) + 1e-9);
  }
  const double chi = r.chi_at;
  const double sn = f.sn1 + chi * (f.sn2 - f.sn1), ss = f.ss1 + chi * (f.ss2 - f.ss1);
  EXPECT_NEAR(std::abs(ss), tphi * (sn + s.sigma_t), 1e-9 * std::abs(ss));
}

TEST(BondKernel, UniformTensionBreaksWholeBond) {
  Pair p;
  p.e.x[1] += 1e-3;
  const BondFrame f = bond_frame(world_of(p.t, p.e, 0), {2.0e6, 1.0e6});
  const BondFailure r = bond_failure(f, {1000.0, 1e9, 0.5}, 0.0, 1.0, 1e-3);
  EXPECT_TRUE(r.broken);
  EXPECT_EQ(r.mode, BondFailureMode::Tension);
}

TEST(BondKernel, EnergyIsPotentialOfForceForTranslation) {
  // F_i = -dU/dx_i for a translation of i (the frame does not turn under translation)
  Pair p;
  p.e.x[1] += 2e-4;
  p.e.y[1] += 1e-4;
  const BondStiffness k{2.0e6, 6.0e5};
  auto energy = [&](double dxi) {
    Pair q = p;
    q.e.x[0] += dxi;
    const BondWorld w = world_of(q.t, q.e, 0);
    return bond_energy(bond_frame(w, k), k, q.L, 0, 1);
  };
  const double h = 1e-8;
  const double dUdx = (energy(h) - energy(-h)) / (2 * h);
  const BondWorld w = world_of(p.t, p.e, 0);
  const BondForce F = bond_force(w, bond_frame(w, k), p.L, 0, 1);
  EXPECT_NEAR(F.fx, -dUdx, 1e-3 * std::abs(F.fx));
}

TEST(HopkinsContactKernel, ElasticUpToRidgingStrengthThenPlastic) {
  HopkinsContactParams p;
  p.E = 1e8;
  p.G = 4e7;
  p.c_r = 2.6e4;
  p.zeta = 0;
  const double ri = 100, rj = 50, hi = 1.0, hj = 2.0;
  const HopkinsContactGeometry g = hopkins_contact_geometry(p, ri, rj, hi, hj);
  EXPECT_DOUBLE_EQ(g.L_c, 4 * ri * rj / (ri + rj));
  EXPECT_DOUBLE_EQ(g.k_e, p.E * 1.0 / (ri + rj));
  EXPECT_DOUBLE_EQ(g.P_r, p.c_r * 1.0);
  ContactKinematics k{1, 0, 1e-5, 0, 0};
  HopkinsContactHistory h;
  ContactForce F = hopkins_contact_force(p, g, k, ri, rj, 1e6, 1.0, h);
  EXPECT_NEAR(F.fn, g.L_c * g.k_e * 1e-5, 1e-12 * F.fn);
  EXPECT_NEAR(F.fx, -F.fn, 1e-12 * F.fn);
  // beyond the yield overlap the force is capped at L_c P_r and ridging takes the excess
  const double dy = g.P_r / g.k_e;
  k.delta = 3 * dy;
  F = hopkins_contact_force(p, g, k, ri, rj, 1e6, 1.0, h);
  EXPECT_NEAR(F.fn, g.L_c * g.P_r, 1e-12 * F.fn);
  const double dA = hopkins_ridge_area_loss(g, k.delta, h);
  EXPECT_NEAR(dA, g.L_c * 2 * dy, 1e-12 * dA);
  EXPECT_NEAR(h.delta_p, 2 * dy, 1e-15);
  EXPECT_DOUBLE_EQ(ridge_share_i(hi, hj), 2.0 / 3.0);  // the thinner one loses more
}

TEST(HopkinsContactKernel, CoulombCapAndTorques) {
  HopkinsContactParams p;
  p.E = 1e8;
  p.G = 4e7;
  p.mu = 0.3;
  p.zeta = 0;
  const HopkinsContactGeometry g = hopkins_contact_geometry(p, 1.0, 1.0, 1.0, 1.0);
  HopkinsContactHistory h;
  ContactKinematics k{1, 0, 1e-4, 0, 1.0};  // j's contact point slides along +y
  ContactForce F = hopkins_contact_force(p, g, k, 1.0, 1.0, 1.0, 1e-7, h);
  EXPECT_NEAR(F.fy, g.L_c * g.k_t * 1e-7, 1e-12);  // spring, below the cap
  EXPECT_GT(F.ti, 0);                              // drags i's right side up: anticlockwise
  F = hopkins_contact_force(p, g, k, 1.0, 1.0, 1.0, 1.0, h);  // large slip
  EXPECT_NEAR(F.fy, 0.3 * F.fn, 1e-12 * F.fn);
  EXPECT_NEAR(h.xi_y * g.L_c * g.k_t, 0.3 * F.fn, 1e-9 * F.fn);  // spring rescaled on slip
}

TEST(HertzKernel, NormalLaw) {
  HertzParams p{7e10, 0.25, 0.3, 0};
  const double r_star = 0.5 * 0.01;
  for (double d : {1e-7, 1e-6, 1e-5}) {
    const double e_star = p.E / (2 * (1 - p.nu * p.nu));
    EXPECT_NEAR(hertz_normal_force(p, r_star, d),
                4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(d, 1.5),
                1e-12 * hertz_normal_force(p, r_star, d));
  }
}

TEST(Calibration, HexagonalRoundTripAndRange) {
  for (double nu : {-0.5, 0.0, 0.1, 0.25, 0.3, 1.0 / 3.0}) {
    const double E = 3e9, h = 1.3, d = 250.0, L = d / std::sqrt(3.0);
    const HexCalibrated k = hexagonal_bond_stiffness(E, nu, h, L);
    const LatticeElastic el = hex_lattice_elastic(k.k_n * L, k.k_s * L);
    EXPECT_NEAR(el.E_2d, E * h, 1e-12 * E * h) << nu;
    EXPECT_NEAR(el.nu, nu, 1e-12) << nu;
    // E_b = E/(1-nu), G_b = E(1-3nu)/(1-nu^2) for L = l0/sqrt3
    EXPECT_NEAR(k.k_n * d / h, E / (1 - nu), 1e-9 * E);
    EXPECT_NEAR(k.k_s * d / h, E * (1 - 3 * nu) / (1 - nu * nu), 1e-9 * E);
  }
  EXPECT_THROW(hexagonal_bond_stiffness(1e9, 0.35, 1, 1), ConfigError);
  EXPECT_THROW(hexagonal_bond_stiffness(1e9, -1.0, 1, 1), ConfigError);
}

TEST(Calibration, LatticePeakOfCentralLattice) {
  // nu = 1/3 (k_s = 0): 0-degree bonds carry k_n d eps_xx = E_b h eps with E_b = 1.5 E and
  // eps = sigma/E under uniaxial stress, so they reach sigma_t0 h at sigma = sigma_t0 / 1.5.
  const double E = 1e9, h = 1, d = 1, L = d / std::sqrt(3.0);
  const HexCalibrated k = hexagonal_bond_stiffness(E, 1.0 / 3.0, h, L);
  EXPECT_NEAR(hex_lattice_tension_peak(k.k_n, k.k_s, L, d, h, 1e6, 0.5), 1e6 / 1.5, 1e-6);
}
