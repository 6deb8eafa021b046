// The implicit ocean-drag + Coriolis half kick (PHYSICS §2, docs/science-dynamics.md): the
// quartic solver used by half_kick solves the same backward-Euler equation
//   (m/τ)(v − v0) = F + ρ_w C_w A |Δ| R(θ_w) Δ − m f J v,   Δ = u_w − v,
// as the 2-D Newton solver, to round-off. Reference: the same equation solved in long double
// (bisection on the speed |Δ|, independent of the double iteration), and its residual.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

#include "forcing/external_forces.hpp"
#include "forcing/ocean_kick.hpp"

using namespace floes;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRhoIce = 917.0;

struct Batch {
  std::vector<double> mass, inertia, area, fx, fy, fxe, fye, torque, uw, vw, cor;
  std::vector<std::uint8_t> mobile;
  std::vector<double> vx, vy, omega, sx, sy;
  std::size_t size() const { return mass.size(); }
  void add(double h, double a, double f_contact_x, double f_contact_y, double wind, double uwx,
           double uwy, double v0x, double v0y, double f, bool mob) {
    const double m = kRhoIce * h * a;
    mass.push_back(m);
    inertia.push_back(0.5 * m * a / kPi + 1.0);
    area.push_back(a);
    fx.push_back(f_contact_x * a);
    fy.push_back(f_contact_y * a);
    AirDragParams air;
    double tx, ty;  // wind 30° north of east
    air_stress(air, wind * std::cos(kPi / 6), wind * std::sin(kPi / 6), tx, ty);
    fxe.push_back(tx * a);
    fye.push_back(ty * a);
    torque.push_back(1e3 * a);
    uw.push_back(uwx);
    vw.push_back(uwy);
    cor.push_back(f);
    mobile.push_back(mob ? 1 : 0);
    vx.push_back(mob ? v0x : 0.0);
    vy.push_back(mob ? v0y : 0.0);
    omega.push_back(mob ? 1e-6 : 0.0);
    sx.push_back(0.0);
    sy.push_back(0.0);
  }
  KickArrays arrays(double weight) {
    KickArrays k{size(),        mass.data(), inertia.data(), area.data(), fx.data(), fy.data(),
                 fxe.data(),    fye.data(),  torque.data(),  uw.data(),   vw.data(), cor.data(),
                 mobile.data(), vx.data(),   vy.data(),      omega.data()};
    k.stress_x = sx.data();
    k.stress_y = sy.data();
    k.stress_weight = weight;
    return k;
  }
};

// The sweep of the issue: thickness 0.01–10 m, wind 0–40 m/s, currents, ice velocities, contact
// forces from none to ridging-strong, Coriolis 0 and 1.4e-4 s-1, small and 25 km elements.
Batch sweep() {
  Batch b;
  const double hs[] = {0.01, 0.05, 0.2, 1.0, 3.0, 10.0};
  const double winds[] = {0.0, 2.0, 10.0, 25.0, 40.0};
  const double cur[][2] = {{0.0, 0.0}, {0.1, -0.05}, {-0.5, 0.3}};
  const double fc[][2] = {{0.0, 0.0}, {0.5, -1.2}, {-20.0, 8.0}};  // N m-2 of ice area
  for (double h : hs)
    for (double w : winds)
      for (const auto& c : cur)
        for (int iv = 0; iv < 3; ++iv)
          for (const auto& F : fc)
            for (double f : {0.0, 1.4e-4})
              for (double a : {1e6, 1.9635e9}) {
                const double v0x = iv == 0 ? 0.0 : iv == 1 ? 0.2 : c[0];
                const double v0y = iv == 0 ? 0.0 : iv == 1 ? 0.1 : c[1];
                b.add(h, a, F[0], F[1], w, c[0], c[1], v0x, v0y, f, true);
              }
  // Fixed elements (coast) and an element without ice area.
  b.add(2.0, 1e8, 3.0, -1.0, 10.0, 0.1, 0.2, 0.0, 0.0, 1.4e-4, false);
  b.add(2.0, 1e8, 0.0, 0.0, 0.0, -0.3, 0.05, 0.0, 0.0, 0.0, false);
  b.add(1.0, 0.0, 0.0, 0.0, 0.0, 0.2, 0.0, 0.1, 0.0, 1.4e-4, true);
  b.mass.back() = 5e6;  // kg (a thin sliver of ice of no drag area)
  return b;
}

// Long-double solve of the backward-Euler equation for one element: bisection on the speed
// s = |Δ| of |(α + iβ + γ s e^{iθ})| s = |c| (monotone in s for the angles here), then
// Δ = c / (α + iβ + γ s e^{iθ}).
void reference(const Batch& b, std::size_t i, double tau, double theta, long double& vx,
               long double& vy) {
  using L = long double;
  if (!b.mobile[i]) {
    vx = vy = 0;
    return;
  }
  const L cw = std::cos(static_cast<L>(theta)), sw = std::sin(static_cast<L>(theta));
  const L al = static_cast<L>(b.mass[i]) / tau, be = static_cast<L>(b.mass[i]) * b.cor[i];
  const L ga = static_cast<L>(1026.0 * 5.5e-3) * b.area[i];
  const L bx = al * b.vx[i] + (static_cast<L>(b.fx[i]) + b.fxe[i]);
  const L by = al * b.vy[i] + (static_cast<L>(b.fy[i]) + b.fye[i]);
  const L cx = al * b.uw[i] - be * b.vw[i] - bx, cy = al * b.vw[i] + be * b.uw[i] - by;
  const L cm = std::sqrt(cx * cx + cy * cy);
  auto modulus = [&](L s) { return std::hypot(al + ga * s * cw, be + ga * s * sw) * s; };
  L lo = 0, hi = cm / std::hypot(al, be);  // |D(s)| ≥ |α + iβ| when α cos θ + β sin θ ≥ 0
  for (int it = 0; it < 200 && hi > lo; ++it) {
    const L mid = 0.5L * (lo + hi);
    if (mid == lo || mid == hi) break;
    (modulus(mid) > cm ? hi : lo) = mid;
  }
  const L s = 0.5L * (lo + hi);
  const L dr = al + ga * s * cw, di = be + ga * s * sw, g = dr * dr + di * di;
  vx = b.uw[i] - (cx * dr + cy * di) / g;
  vy = b.vw[i] - (cy * dr - cx * di) / g;
}

// |residual of the implicit equation at v| / (sum of the magnitudes of its terms), long double.
double relative_residual(const Batch& b0, std::size_t i, double tau, double theta, double vx,
                         double vy) {
  using L = long double;
  const L cw = std::cos(static_cast<L>(theta)), sw = std::sin(static_cast<L>(theta));
  const L m = b0.mass[i], al = m / tau, be = m * static_cast<L>(b0.cor[i]);
  const L ga = static_cast<L>(1026.0 * 5.5e-3) * b0.area[i];
  const L Fx = static_cast<L>(b0.fx[i]) + b0.fxe[i], Fy = static_cast<L>(b0.fy[i]) + b0.fye[i];
  const L dx = b0.uw[i] - static_cast<L>(vx), dy = b0.vw[i] - static_cast<L>(vy);
  const L s = std::sqrt(dx * dx + dy * dy);
  const L tx = ga * s * (cw * dx - sw * dy), ty = ga * s * (sw * dx + cw * dy);
  const L rx = al * (vx - b0.vx[i]) - Fx - tx - be * vy;  // + m f J v = (−β v_y, β v_x)
  const L ry = al * (vy - b0.vy[i]) - Fy - ty + be * vx;
  const L scale = al * (std::hypot(static_cast<L>(vx), static_cast<L>(vy)) +
                        std::hypot(static_cast<L>(b0.vx[i]), static_cast<L>(b0.vy[i]))) +
                  std::hypot(Fx, Fy) + ga * s * s +
                  std::fabs(be) * std::hypot(static_cast<L>(vx), static_cast<L>(vy));
  return scale > 0 ? static_cast<double>(std::hypot(rx, ry) / scale) : 0.0;
}

std::vector<Isa> levels() {
  std::vector<Isa> l{Isa::Baseline};
  if (isa_supported(Isa::Avx2)) l.push_back(Isa::Avx2);
  if (isa_supported(Isa::Avx512)) l.push_back(Isa::Avx512);
  return l;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST(OceanKick, QuarticSolvesTheImplicitEquationToRoundOff) {
  const Batch b0 = sweep();
  double worst_new = 0, worst_old = 0, worst_res = 0, worst_res_old = 0, worst_stress = 0;
  std::size_t elements = 0;
  for (double theta_deg : {-30.0, -10.0, 0.0, 10.0, 30.0}) {
    for (double dt : {1.0, 10.0, 60.0, 600.0, 3600.0}) {
      OceanDragParams ocean;
      ocean.turning_angle = theta_deg * kPi / 180.0;
      const double tau = 0.5 * dt;
      Batch bn = b0, bo = b0;
      std::size_t fallbacks = 99;
      half_kick_quartic(KickKind::DragCoriolis, ocean, bn.arrays(0.5), tau, Isa::Baseline,
                        &fallbacks);
      half_kick_newton(KickKind::DragCoriolis, ocean, bo.arrays(0.5), tau);
      EXPECT_EQ(fallbacks, 0u) << "theta " << theta_deg << " dt " << dt;
      for (std::size_t i = 0; i < b0.size(); ++i) {
        long double rx, ry;
        reference(b0, i, tau, ocean.turning_angle, rx, ry);
        const long double ddx = b0.uw[i] - rx, ddy = b0.vw[i] - ry;
        const double scale =
            static_cast<double>(std::hypot(rx, ry) + std::hypot(ddx, ddy)) + 1e-300;
        const double en = static_cast<double>(std::hypot(bn.vx[i] - rx, bn.vy[i] - ry)) / scale;
        const double eo = static_cast<double>(std::hypot(bo.vx[i] - rx, bo.vy[i] - ry)) / scale;
        worst_new = std::max(worst_new, en);
        worst_old = std::max(worst_old, eo);
        EXPECT_LE(en, 1e-12) << "element " << i << " theta " << theta_deg << " dt " << dt;
        if (b0.mobile[i]) {
          const double r = relative_residual(b0, i, tau, ocean.turning_angle, bn.vx[i], bn.vy[i]);
          worst_res = std::max(worst_res, r);
          worst_res_old = std::max(worst_res_old, relative_residual(b0, i, tau, ocean.turning_angle,
                                                                    bo.vx[i], bo.vy[i]));
          EXPECT_LE(r, 1e-12) << "element " << i;
        } else {
          EXPECT_EQ(bn.vx[i], 0.0);
          EXPECT_EQ(bn.vy[i], 0.0);
        }
        // The stress is the ocean stress at the new velocity, weighted: against the reference
        // τ_w(v_ref), relative to the stress change that the velocity scale above gives.
        {
          const long double rc = 1026.0L * 5.5e-3L, cw = std::cos(ocean.turning_angle),
                            sw = std::sin(ocean.turning_angle), sd = std::hypot(ddx, ddy);
          const long double tx = 0.5L * rc * sd * (cw * ddx - sw * ddy);
          const long double ty = 0.5L * rc * sd * (sw * ddx + cw * ddy);
          const double es = static_cast<double>(std::hypot(bn.sx[i] - tx, bn.sy[i] - ty) /
                                                (0.5L * rc * (sd + 1e-300L) * scale));
          worst_stress = std::max(worst_stress, es);
          EXPECT_LE(es, 1e-12) << "element " << i;
        }
        // The angular velocity is kicked explicitly, the same bits as the Newton solver.
        EXPECT_EQ(bn.omega[i], bo.omega[i]);
      }
      elements += b0.size();
    }
  }
  std::printf(
      "%zu element-kicks: max |v - v_ref| / (|v_ref| + |u_w - v_ref|): quartic %.2e, "
      "Newton %.2e; max relative residual: quartic %.2e, Newton %.2e; stress %.2e\n",
      elements, worst_new, worst_old, worst_res, worst_res_old, worst_stress);
}

TEST(OceanKick, EveryInstructionSetLevelGivesTheSameBits) {
  const Batch b0 = sweep();
  OceanDragParams ocean;
  ocean.turning_angle = 20.0 * kPi / 180.0;
  for (KickKind kind : {KickKind::Drag, KickKind::DragCoriolis}) {
    for (double tau : {0.5, 7.0, 1800.0}) {
      Batch ref = b0;
      half_kick_quartic(kind, ocean, ref.arrays(0.25), tau, Isa::Baseline);
      for (Isa isa : levels()) {
        Batch b = b0;
        half_kick_quartic(kind, ocean, b.arrays(0.25), tau, isa);
        EXPECT_TRUE(same_bits(b.vx, ref.vx) && same_bits(b.vy, ref.vy) &&
                    same_bits(b.omega, ref.omega) && same_bits(b.sx, ref.sx) &&
                    same_bits(b.sy, ref.sy))
            << isa_name(isa) << " tau " << tau;
        // Without the stress output too.
        Batch c = b0;
        KickArrays k = c.arrays(0.0);
        k.stress_x = k.stress_y = nullptr;
        half_kick_quartic(kind, ocean, k, tau, isa);
        EXPECT_TRUE(same_bits(c.vx, ref.vx) && same_bits(c.vy, ref.vy)) << isa_name(isa);
      }
    }
  }
}

TEST(OceanKick, TheLinearKicksGiveNewtonsBitsAtEveryLevel) {
  // The kicks without drag run a vectorised loop (ocean_kick.cpp, linear_block): the same
  // operations as the per-element Newton step, so the same bits at every level, also for
  // signed zeros, infinite and NaN forces (0 · inf is NaN in both) and fixed elements.
  Batch b0 = sweep();
  b0.add(1.0, 1e6, 0.0, 0.0, 0.0, 0.0, 0.0, -0.0, -0.0, 0.0, true);  // -0 velocity, no force
  b0.vx.back() = -0.0;
  b0.vy.back() = -0.0;
  b0.fx.back() = -0.0;
  b0.fxe.back() = -0.0;
  b0.add(1.0, 1e6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.1, 0.2, 1.4e-4, true);
  b0.fx.back() = std::numeric_limits<double>::infinity();
  b0.add(1.0, 1e6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.1, 0.2, 0.0, true);
  b0.fy.back() = std::numeric_limits<double>::quiet_NaN();
  OceanDragParams ocean;
  for (KickKind kind : {KickKind::Explicit, KickKind::Coriolis}) {
    for (double tau : {0.5, 1800.0}) {
      Batch ref = b0;
      half_kick_newton(kind, ocean, ref.arrays(0.0), tau);
      for (Isa isa : levels()) {
        Batch b = b0;
        half_kick_quartic(kind, ocean, b.arrays(0.0), tau, isa);
        EXPECT_TRUE(same_bits(b.vx, ref.vx) && same_bits(b.vy, ref.vy) &&
                    same_bits(b.omega, ref.omega))
            << isa_name(isa) << " tau " << tau;
      }
      // The analytic answer of the explicit kick: v0 + tau F / m (one rounding of each
      // operation off), and a fixed element stays at rest.
      if (kind == KickKind::Explicit) {
        for (std::size_t i = 0; i + 3 < b0.size(); ++i) {
          const double ex =
              b0.mobile[i] ? b0.vx[i] + tau * (b0.fx[i] + b0.fxe[i]) / b0.mass[i] : 0.0;
          EXPECT_NEAR(ref.vx[i], ex, 1e-13 * (std::fabs(ex) + std::fabs(b0.vx[i])) + 1e-300) << i;
        }
      }
    }
  }
}

TEST(OceanKick, WithoutExternalForceArraysTheLinearKicksGiveTheBitsOfZeroArrays) {
  // KickArrays::fx_ext null stands for +0.0 everywhere: the kicks without drag then skip the
  // two loads but keep the addition (-0.0 + +0.0 is +0.0), so every sign of zero comes out as
  // with arrays of +0.0. All 16 sign patterns of a zero (vx, fx, vy, fy).
  Batch b0 = sweep();
  for (int bits = 0; bits < 16; ++bits) {
    b0.add(1.0, 1e6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, bits % 3 == 0 ? 1.4e-4 : 0.0, true);
    b0.vx.back() = bits & 1 ? -0.0 : 0.0;
    b0.fx.back() = bits & 2 ? -0.0 : 0.0;
    b0.vy.back() = bits & 4 ? -0.0 : 0.0;
    b0.fy.back() = bits & 8 ? -0.0 : 0.0;
  }
  std::fill(b0.fxe.begin(), b0.fxe.end(), 0.0);
  std::fill(b0.fye.begin(), b0.fye.end(), 0.0);
  OceanDragParams ocean;
  for (KickKind kind : {KickKind::Explicit, KickKind::Coriolis}) {
    for (double tau : {0.5, 1800.0}) {
      for (Isa isa : levels()) {
        Batch ref = b0, b = b0;
        half_kick_quartic(kind, ocean, ref.arrays(0.0), tau, isa);
        KickArrays k = b.arrays(0.0);
        k.fx_ext = k.fy_ext = nullptr;
        half_kick_quartic(kind, ocean, k, tau, isa);
        EXPECT_TRUE(same_bits(b.vx, ref.vx) && same_bits(b.vy, ref.vy) &&
                    same_bits(b.omega, ref.omega))
            << isa_name(isa) << " tau " << tau;
      }
    }
  }
  // The drag kicks need the arrays.
  for (KickKind kind : {KickKind::Drag, KickKind::DragCoriolis}) {
    Batch b = b0;
    KickArrays k = b.arrays(0.0);
    k.fx_ext = k.fy_ext = nullptr;
    EXPECT_THROW(half_kick_quartic(kind, ocean, k, 0.5, Isa::Baseline), std::logic_error);
    EXPECT_THROW(half_kick_newton(kind, ocean, k, 0.5), std::logic_error);
  }
}

TEST(OceanKick, OutsideTheMonotoneRangeTheNewtonSolverTakesOver) {
  // θ_w = 80° with f = −1.4e-4 s-1 and τ = 30 min: p = m (cos θ / τ + f sin θ) < 0, where the
  // quartic need not be monotone. Those elements are solved by the Newton fallback, bit for
  // bit as half_kick_newton.
  const Batch b0 = sweep();
  Batch bq = b0, bo = b0;
  for (double& f : bq.cor) f = f != 0.0 ? -f : f;
  for (double& f : bo.cor) f = f != 0.0 ? -f : f;
  OceanDragParams ocean;
  ocean.turning_angle = 80.0 * kPi / 180.0;
  std::size_t fallbacks = 0;
  half_kick_quartic(KickKind::DragCoriolis, ocean, bq.arrays(1.0), 1800.0, Isa::Baseline,
                    &fallbacks);
  half_kick_newton(KickKind::DragCoriolis, ocean, bo.arrays(1.0), 1800.0);
  EXPECT_GT(fallbacks, 0u);
  std::size_t same = 0, fixed_or_negative = 0;
  for (std::size_t i = 0; i < b0.size(); ++i) {
    const double p = b0.mass[i] * (std::cos(ocean.turning_angle) / 1800.0 +
                                   bq.cor[i] * std::sin(ocean.turning_angle));
    if (p < 0.0 && b0.mobile[i]) {
      ++fixed_or_negative;
      same += bq.vx[i] == bo.vx[i] && bq.vy[i] == bo.vy[i] && bq.sx[i] == bo.sx[i];
    }
  }
  EXPECT_EQ(fallbacks, fixed_or_negative);
  EXPECT_EQ(same, fixed_or_negative);
}

TEST(OceanKick, FixedElementsStayAtRestAndFeelTheCurrent) {
  Batch b;
  b.add(2.0, 1e8, 3.0, -1.0, 10.0, 0.1, 0.2, 0.0, 0.0, 1.4e-4, false);
  OceanDragParams ocean;
  ocean.turning_angle = 0.3;
  half_kick(KickKind::DragCoriolis, ocean, b.arrays(0.5), 3.0);
  EXPECT_EQ(b.vx[0], 0.0);
  EXPECT_EQ(b.vy[0], 0.0);
  EXPECT_EQ(b.omega[0], 0.0);
  double tx, ty;
  ocean_stress(ocean, 0.1, 0.2, 0.0, 0.0, tx, ty);
  EXPECT_NEAR(b.sx[0], 0.5 * tx, 1e-15 * std::fabs(tx));
  EXPECT_NEAR(b.sy[0], 0.5 * ty, 1e-15 * std::fabs(ty));
}

TEST(OceanKick, WithoutIceAreaTheKickIsTheLinearSolve) {
  // γ = 0: no drag; the kick is [(m/τ) I + m f J] v = (m/τ) v0 + F.
  Batch b;
  b.add(1.0, 0.0, 0.0, 0.0, 0.0, 0.2, 0.0, 0.1, -0.05, 1.4e-4, true);
  b.fx[0] = 2e3;
  b.fy[0] = -1e3;
  b.mass[0] = 5e6;
  const double tau = 600.0, m = 5e6, f = 1.4e-4;
  const double al = m / tau, be = m * f;
  const double bx = al * 0.1 + 2e3, by = al * -0.05 - 1e3;
  const double det = al * al + be * be;
  const double ex = (al * bx + be * by) / det, ey = (al * by - be * bx) / det;
  half_kick(KickKind::DragCoriolis, OceanDragParams{}, b.arrays(0.0), tau);
  EXPECT_NEAR(b.vx[0], ex, 1e-15 * std::hypot(ex, ey));
  EXPECT_NEAR(b.vy[0], ey, 1e-15 * std::hypot(ex, ey));
}

TEST(OceanKick, HalfKickIsTheQuarticSolverAndLeavesTheOtherKindsAlone) {
  // half_kick (the Model's entry) runs the quartic solver at the CPU's level for the drag
  // kicks, and the unchanged linear solve for the explicit and Coriolis kicks.
  const Batch b0 = sweep();
  OceanDragParams ocean;
  ocean.turning_angle = -0.2;
  for (KickKind kind :
       {KickKind::Explicit, KickKind::Drag, KickKind::Coriolis, KickKind::DragCoriolis}) {
    Batch a = b0, q = b0, o = b0;
    half_kick(kind, ocean, a.arrays(0.5), 30.0);
    half_kick_quartic(kind, ocean, q.arrays(0.5), 30.0, kick_isa());
    half_kick_newton(kind, ocean, o.arrays(0.5), 30.0);
    EXPECT_TRUE(same_bits(a.vx, q.vx) && same_bits(a.vy, q.vy) && same_bits(a.sx, q.sx));
    if (kind == KickKind::Explicit || kind == KickKind::Coriolis) {
      EXPECT_TRUE(same_bits(a.vx, o.vx) && same_bits(a.vy, o.vy) && same_bits(a.omega, o.omega));
    }
  }
}
