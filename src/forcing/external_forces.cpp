#include "forcing/external_forces.hpp"

#include <cmath>

#include "core/constants.hpp"

namespace floes {

void ocean_stress(const OceanDragParams& p, double uw, double vw, double vx, double vy,
                  double& taux, double& tauy) {
  const double du = uw - vx, dv = vw - vy;
  const double s = p.rho_water * p.c_water * std::sqrt(du * du + dv * dv);
  const double c = std::cos(p.turning_angle), sn = std::sin(p.turning_angle);
  taux = s * (c * du - sn * dv);
  tauy = s * (sn * du + c * dv);
}

double coriolis_parameter(double latitude_deg) {
  return 2.0 * constants::kEarthOmega * std::sin(latitude_deg * constants::kPi / 180.0);
}

namespace {

// The 2×2 solve for one element. The quadratic ocean drag F_d(v) = D_c |Δ| R Δ, Δ = u_w − v,
// D_c = ρ_w C_w A, is linearised with its full Jacobian (Newton), about v_old first:
//   F_d(v) ≈ F_d(v0) − D_c R P (v − v0),  P = |Δ0| I + Δ0 Δ0ᵀ / |Δ0|,
// so that  [(m/τ) I + D_c R P + m f J] v = (m/τ) v0 + F_expl + F_d(v0) + D_c R P v0.
// PHYSICS §2 freezes D = D_c |Δ0| instead (Picard); that form is stable too but, when
// D τ / m ≫ 1 (thin ice, long sub-steps), it converges to a period-2 oscillation about the
// steady drift instead of the drift itself (12 % off for 5 cm ice under 40 m/s wind with
// τ = 30 min). The Newton form keeps the same stability (D_c R P is positive definite for
// |θ_w| < 90°) and reaches the steady state. See docs/science-dynamics.md.
template <bool kDrag, bool kCoriolis>
void half_kick_impl(const OceanDragParams& ocean, const KickArrays& k, double tau) {
  const double cw = std::cos(ocean.turning_angle), sw = std::sin(ocean.turning_angle);
  const double rho_c = ocean.rho_water * ocean.c_water;
  const double inv_tau = 1.0 / tau;
  // Newton iterations on the backward-Euler half kick. One is exact for a linear system
  // (no drag); with drag the iteration converges monotonically (the drag is convex), in one
  // step at a steady drift and in a few from rest, where a single linearisation about
  // v = u_w would see no drag at all.
  constexpr int kMaxNewton = kDrag ? 30 : 1;
  for (std::size_t i = 0; i < k.n; ++i) {
    const double m = k.mass[i];
    const double mt = m * inv_tau;
    const double vx0 = k.vx[i], vy0 = k.vy[i];
    const double bx = mt * vx0 + (k.fx[i] + k.fx_ext[i]);
    const double by = mt * vy0 + (k.fy[i] + k.fy_ext[i]);
    const double mob = k.mobile[i];
    double vx = vx0, vy = vy0;  // linearisation point
    double du = 0.0, dv = 0.0, s = 0.0;  // Δ = u_w − v and |Δ| at the last linearisation
    for (int it = 0; it < kMaxNewton; ++it) {
      double rx = bx, ry = by;
      double m00 = mt, m01 = 0.0, m10 = 0.0, m11 = mt;
      if constexpr (kDrag) {
        du = k.uw[i] - vx;
        dv = k.vw[i] - vy;
        s = std::sqrt(du * du + dv * dv);
        const double dc = rho_c * k.area[i];
        const double inv_s = s > 0.0 ? 1.0 / s : 0.0;
        // D_c R P with P = s I + Δ Δᵀ / s.
        const double p00 = dc * (s + du * du * inv_s), p01 = dc * du * dv * inv_s;
        const double p11 = dc * (s + dv * dv * inv_s);
        const double a00 = cw * p00 - sw * p01, a01 = cw * p01 - sw * p11;
        const double a10 = sw * p00 + cw * p01, a11 = sw * p01 + cw * p11;
        m00 += a00;
        m01 += a01;
        m10 += a10;
        m11 += a11;
        const double ds = dc * s;  // F_d(v) = D_c |Δ| R Δ at the linearisation point
        rx += ds * (cw * du - sw * dv) + a00 * vx + a01 * vy;
        ry += ds * (sw * du + cw * dv) + a10 * vx + a11 * vy;
      }
      if constexpr (kCoriolis) {
        const double mf = m * k.coriolis[i];  // + m f J v on the left, J = [[0, −1], [1, 0]]
        m01 -= mf;
        m10 += mf;
      }
      const double inv_det = mob / (m00 * m11 - m01 * m10);
      const double nx = (m11 * rx - m01 * ry) * inv_det;
      const double ny = (m00 * ry - m10 * rx) * inv_det;
      const double change = std::fabs(nx - vx) + std::fabs(ny - vy);
      vx = nx;
      vy = ny;
      // Newton converges quadratically: once a step changes v by < 1e-10 of itself, the
      // remaining error is at round-off.
      if (!(change > 1e-10 * (std::fabs(vx) + std::fabs(vy)) + 1e-300)) break;
    }
    k.vx[i] = vx;
    k.vy[i] = vy;
    k.omega[i] = mob * (k.omega[i] + tau * k.torque[i] / k.inertia[i]);
    if constexpr (kDrag) {
      // The last linearisation point is the new velocity to the Newton tolerance, so its Δ
      // gives the stress without another square root.
      if (k.stress_x) {
        const double ws = k.stress_weight * rho_c * s;
        k.stress_x[i] += ws * (cw * du - sw * dv);
        k.stress_y[i] += ws * (sw * du + cw * dv);
      }
    }
  }
}

}  // namespace

void half_kick(KickKind kind, const OceanDragParams& ocean, const KickArrays& a, double tau) {
  switch (kind) {
    case KickKind::Explicit: half_kick_impl<false, false>(ocean, a, tau); break;
    case KickKind::Drag: half_kick_impl<true, false>(ocean, a, tau); break;
    case KickKind::Coriolis: half_kick_impl<false, true>(ocean, a, tau); break;
    case KickKind::DragCoriolis: half_kick_impl<true, true>(ocean, a, tau); break;
  }
}

}  // namespace floes
