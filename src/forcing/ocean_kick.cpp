#include "forcing/ocean_kick.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

// Compiled with -ffp-contract=off -fno-math-errno -fno-trapping-math (src/forcing/CMakeLists.txt):
// no fused multiply-add, so the baseline, AVX2 and AVX-512 instances of the quartic loop perform
// the same IEEE operations (+, −, ×, ÷, sqrt, selects) in the same order per element and give
// the same bits on every CPU; sqrt and the selects vectorise without the errno branch.
#if FLOES_HAVE_ISA_CLONES
#define FLOES_KICK_AVX2 FLOES_TARGET_AVX2
#define FLOES_KICK_AVX512 FLOES_TARGET_AVX512
#else
#define FLOES_KICK_AVX2
#define FLOES_KICK_AVX512
#endif

namespace floes {

namespace {

struct KickConsts {
  double cw, sw;   // cos θ_w, sin θ_w
  double rho_c;    // ρ_w C_w, kg m-3
  double inv_tau;  // 1/τ, s-1
  double tau;      // s
};

// The turning angle's cosine and sine only for the drag kinds, which alone read them: the
// kicks without drag run in blocks of 256 elements inside kick_kick_drift (model/integrator),
// where a sin and a cos per call cost as much as the kick of ~25 elements.
KickConsts kick_consts(const OceanDragParams& ocean, double tau, KickKind kind) {
  const bool drag = kind == KickKind::Drag || kind == KickKind::DragCoriolis;
  return {drag ? std::cos(ocean.turning_angle) : 1.0, drag ? std::sin(ocean.turning_angle) : 0.0,
          ocean.rho_water * ocean.c_water, 1.0 / tau, tau};
}

// ---------------------------------------------------------------------------------------------
// The 2-D Newton solve for one element. The quadratic ocean drag F_d(v) = D_c |Δ| R Δ,
// Δ = u_w − v, D_c = ρ_w C_w A, is linearised with its full Jacobian (Newton), about v_old first:
//   F_d(v) ≈ F_d(v0) − D_c R P (v − v0),  P = |Δ0| I + Δ0 Δ0ᵀ / |Δ0|,
// so that  [(m/τ) I + D_c R P + m f J] v = (m/τ) v0 + F_expl + F_d(v0) + D_c R P v0.
// PHYSICS §2 freezes D = D_c |Δ0| instead (Picard); that form is stable too but, when
// D τ / m ≫ 1 (thin ice, long sub-steps), it converges to a period-2 oscillation about the
// steady drift instead of the drift itself (12 % off for 5 cm ice under 40 m/s wind with
// τ = 30 min). The Newton form keeps the same stability (D_c R P is positive definite for
// |θ_w| < 90°) and reaches the steady state. See docs/science-dynamics.md.
template <bool kDrag, bool kCoriolis>
void newton_element(const KickConsts& q, const KickArrays& k, std::size_t i) {
  const double cw = q.cw, sw = q.sw, rho_c = q.rho_c;
  // Newton iterations on the backward-Euler half kick. One is exact for a linear system
  // (no drag); with drag the iteration converges monotonically (the drag is convex), in one
  // step at a steady drift and in a few from rest, where a single linearisation about
  // v = u_w would see no drag at all.
  constexpr int kMaxNewton = kDrag ? 30 : 1;
  const double m = k.mass[i];
  const double mt = m * q.inv_tau;
  const double vx0 = k.vx[i], vy0 = k.vy[i];
  const double bx = mt * vx0 + (k.fx[i] + k.fx_ext[i]);
  const double by = mt * vy0 + (k.fy[i] + k.fy_ext[i]);
  const double mob = k.mobile[i];
  double vx = vx0, vy = vy0;           // linearisation point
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
  k.omega[i] = mob * (k.omega[i] + q.tau * k.torque[i] / k.inertia[i]);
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

template <bool kDrag, bool kCoriolis>
void newton_all(const KickConsts& q, const KickArrays& k) {
  for (std::size_t i = 0; i < k.n; ++i) newton_element<kDrag, kCoriolis>(q, k, i);
}

// ---------------------------------------------------------------------------------------------
// The quartic solve. In complex notation (x + i y, J ≙ i, R(θ_w) ≙ e^{iθ_w}) the backward-Euler
// half kick (m/τ)(v − v0) = F + D_c |Δ| R Δ − m f J v, Δ = u_w − v, reads for Δ
//   (α + iβ + γ s e^{iθ}) Δ = c,   α = m/τ, β = m f, γ = D_c = ρ_w C_w A, s = |Δ|,
//   c = (α + iβ) u_w − (α v0 + F) = α Δ0 + β J u_w − F,   Δ0 = u_w − v0     (N).
// Its modulus gives one equation for s ≥ 0 (|D(s)|² = (γ s + p)² + e²):
//   P(s) = s² [(γ s + p)² + e²] − |c|² = 0,   p = α cos θ + β sin θ,  e = α sin θ − β cos θ,
// a quartic with P(0) = −|c|² ≤ 0 that increases and is convex for s > 0 when p ≥ 0
// (|θ_w| < 90° and f τ tan θ_w > −1), so its positive root is unique. Then
//   Δ = c / D(s),  D(s) = (α + γ s cos θ) + i (β + γ s sin θ),   v = u_w − Δ,
// evaluated as v = v0 + (F − iβ v0 + γ s e^{iθ} Δ0) / D(s) (no cancellation when v ≈ v0).
// Start: |D(s)| ≤ |α + iβ| + γ s (triangle inequality), so the root of γ s² + a s = |c|,
// a = |α + iβ|, s₀ = 2|c| / (a + sqrt(a² + 4 γ |c|)), is a lower bound; it is exact without
// drag (γ = 0) or when θ_w equals the inertial angle atan(f τ), and within 21 % of the root for
// any angle between them up to 90° (|D(s)| ≥ cos(Δangle/2) (a + γ s)). Halley's iteration
//   s ← s − 2 P P' / (2 P'² − P P'')
// converges cubically: three steps reach round-off from s₀ for every turning angle up to 90°
// and every |c| (tests/unit/forcing_kick). An element is accepted when its third step changed
// s by ≤ 1e-6 of s (the error left is then ≲ 1e-18); the rest (and p < 0, NaN) go to the
// Newton solver. Fixed elements keep v = 0 and their stress is taken at v = 0.
constexpr int kHalleySteps = 3;
constexpr double kAcceptStep = 1e-6;
constexpr std::size_t kBlock = 256;  // elements per pass; the fallback flags live on the stack

// One block of nb elements. The arrays are restrict parameters (GCC takes no-alias information
// from restrict parameters, which stays after inlining, but not from restrict locals).
template <bool kCoriolis, bool kStress>
[[gnu::always_inline]] inline std::int64_t quartic_block(
    const KickConsts& q, double stress_weight, std::size_t nb, const double* __restrict mass,
    const double* __restrict inertia, const double* __restrict area, const double* __restrict fx,
    const double* __restrict fy, const double* __restrict fxe, const double* __restrict fye,
    const double* __restrict torque, const double* __restrict uw, const double* __restrict vw,
    const double* __restrict cor, const std::uint8_t* __restrict mobile, double* __restrict vx,
    double* __restrict vy, double* __restrict omega, double* __restrict stx, double* __restrict sty,
    double* __restrict save) {
  const double cw = q.cw, sw = q.sw, rho_c = q.rho_c, inv_tau = q.inv_tau, tau = q.tau;
  const double wrho = stress_weight * rho_c;
  std::int64_t nredo = 0;  // 64-bit, as the lanes of doubles
  for (std::size_t j = 0; j < nb; ++j) {
    const double m = mass[j];
    const double al = m * inv_tau;                   // α, kg s-1
    const double be = kCoriolis ? m * cor[j] : 0.0;  // β, kg s-1
    const double ga = rho_c * area[j];               // γ, kg m-1
    const double vx0 = vx[j], vy0 = vy[j];
    const double ux = uw[j], uy = vw[j];
    const double d0x = ux - vx0, d0y = uy - vy0;  // Δ0 = u_w − v0, m s-1
    const double Fx = fx[j] + fxe[j], Fy = fy[j] + fye[j];
    const double cx = (al * d0x - be * uy) - Fx;  // c = α Δ0 + β J u_w − F, N
    const double cy = (al * d0y + be * ux) - Fy;
    const double c2 = cx * cx + cy * cy;
    const double p = al * cw + be * sw;
    const double e = al * sw - be * cw;
    const double e2 = e * e;
    const double a2 = kCoriolis ? al * al + be * be : al * al;
    const double a = kCoriolis ? std::sqrt(a2) : al;
    const double cm = std::sqrt(c2);
    double s = (2.0 * cm) / (a + std::sqrt(a2 + 4.0 * ga * cm));  // lower bound s₀, m s-1
    double step = 0.0, den = 0.0;
#pragma GCC unroll 4
    for (int it = 0; it < kHalleySteps; ++it) {
      const double w = ga * s + p;
      const double g = w * w + e2;  // |D(s)|²
      const double s2 = s * s;
      const double P0 = s2 * g - c2;
      const double P1 = 2.0 * s * (g + ga * s * w);
      const double P2 = 2.0 * g + 8.0 * ga * s * w + 2.0 * ga * ga * s2;
      den = 2.0 * P1 * P1 - P0 * P2;
      step = den > 0.0 ? (2.0 * P0 * P1) / den : 0.0;
      s -= step;
    }
    // v − v0 = (F − iβ v0 + γ s e^{iθ} Δ0) / D(s): the change of the kick, without the
    // cancellation of u_w − Δ when the ice moves with the current or barely changes.
    const double gs = ga * s;
    const double dr = al + gs * cw, di = be + gs * sw;  // D(s)
    const double inv_g = 1.0 / (dr * dr + di * di);
    const double nx = (Fx + be * vy0) + gs * (cw * d0x - sw * d0y);
    const double ny = (Fy - be * vx0) + gs * (sw * d0x + cw * d0y);
    const double kx = (nx * dr + ny * di) * inv_g;  // v − v0, m s-1
    const double ky = (ny * dr - nx * di) * inv_g;
    const double dx = d0x - kx, dy = d0y - ky;  // Δ at the new velocity
    const double mob = mobile[j];
    const bool fixed = mobile[j] == 0;
    const bool ok =
        ((std::fabs(step) <= kAcceptStep * s) & (p >= 0.0) & ((den > 0.0) | (c2 == 0.0))) | fixed;
    const double nvx = mob * (vx0 + kx), nvy = mob * (vy0 + ky);
    // Unconditional stores (a select between the new and the old value would become a
    // conditional store, which does not vectorise); the fallback restores the old values.
    const double om = omega[j];
    save[j] = vx0;
    save[kBlock + j] = vy0;
    save[2 * kBlock + j] = om;
    vx[j] = nvx;
    vy[j] = nvy;
    omega[j] = mob * (om + tau * torque[j] / inertia[j]);
    if constexpr (kStress) {
      // τ_w = ρ_w C_w s R Δ at the new velocity; at v = 0 (Δ = u_w) for fixed elements.
      const double sfix = std::sqrt(ux * ux + uy * uy);
      const double ss = fixed ? sfix : s;
      const double ddx = fixed ? ux : dx, ddy = fixed ? uy : dy;
      const double ws = (ok ? wrho : 0.0) * ss;
      stx[j] += ws * (cw * ddx - sw * ddy);
      sty[j] += ws * (sw * ddx + cw * ddy);
    }
    save[3 * kBlock + j] = ok ? 0.0 : 1.0;
    nredo |= static_cast<std::int64_t>(!ok);
  }
  return nredo;
}

template <bool kCoriolis, bool kStress>
[[gnu::always_inline]] inline std::size_t quartic_all(const KickConsts& q, const KickArrays& k) {
  std::size_t fallbacks = 0;
  // Per block: the old vx, vy, ω and the fallback flag of each element.
  double save[4 * kBlock];
  for (std::size_t i0 = 0; i0 < k.n; i0 += kBlock) {
    const std::size_t nb = std::min(kBlock, k.n - i0);
    auto at = [i0](auto* p) { return p ? p + i0 : p; };
    const std::int64_t nredo = quartic_block<kCoriolis, kStress>(
        q, k.stress_weight, nb, at(k.mass), at(k.inertia), at(k.area), at(k.fx), at(k.fy),
        at(k.fx_ext), at(k.fy_ext), at(k.torque), at(k.uw), at(k.vw),
        kCoriolis ? at(k.coriolis) : nullptr, at(k.mobile), at(k.vx), at(k.vy), at(k.omega),
        kStress ? at(k.stress_x) : nullptr, kStress ? at(k.stress_y) : nullptr, save);
    if (nredo != 0) {
      for (std::size_t j = 0; j < nb; ++j) {
        if (save[3 * kBlock + j] == 0.0) continue;
        const std::size_t i = i0 + j;
        k.vx[i] = save[j];
        k.vy[i] = save[kBlock + j];
        k.omega[i] = save[2 * kBlock + j];
        newton_element<true, kCoriolis>(q, k, i);
        ++fallbacks;
      }
    }
  }
  return fallbacks;
}

template <bool kCoriolis, bool kStress>
std::size_t quartic_baseline(const KickConsts& q, const KickArrays& k) {
  return quartic_all<kCoriolis, kStress>(q, k);
}
template <bool kCoriolis, bool kStress>
FLOES_KICK_AVX2 std::size_t quartic_avx2(const KickConsts& q, const KickArrays& k) {
  return quartic_all<kCoriolis, kStress>(q, k);
}
template <bool kCoriolis, bool kStress>
FLOES_KICK_AVX512 std::size_t quartic_avx512(const KickConsts& q, const KickArrays& k) {
  return quartic_all<kCoriolis, kStress>(q, k);
}

// ---------------------------------------------------------------------------------------------
// The kicks without drag (explicit forces, Coriolis backward Euler): the one Newton step of
// newton_element<false, kCoriolis> (exact for this linear system), written out over restrict
// arrays so that it vectorises. The operations per element are newton_element's, in its order
// (the zero Jacobian terms included: 0 · r is not folded, it is NaN for an infinite r), so
// both give the same bits; half_kick_newton keeps the per-element form as the reference.
// (Out of line and per element, this kick took ~70 % of the integrate stage of P1 at 1M by
// perf; as a loop the stage is 20-30 % shorter, the kick now running at memory speed.)
// kExt false: no external force array (KickArrays::fx_ext null, a force of +0.0 everywhere).
// The + 0.0 stays (it turns a force of -0.0 into +0.0, as adding a zero array would): the same
// bits without the 16 bytes per element of reading two zero arrays.
template <bool kCoriolis, bool kExt>
[[gnu::always_inline]] inline void linear_block(
    const KickConsts& q, std::size_t nb, const double* __restrict mass,
    const double* __restrict inertia, const double* __restrict fx, const double* __restrict fy,
    const double* __restrict fxe, const double* __restrict fye, const double* __restrict torque,
    const double* __restrict cor, const std::uint8_t* __restrict mobile, double* __restrict vx,
    double* __restrict vy, double* __restrict omega) {
  const double inv_tau = q.inv_tau, tau = q.tau;
#pragma GCC ivdep
  for (std::size_t j = 0; j < nb; ++j) {
    const double m = mass[j];
    const double mt = m * inv_tau;
    const double bx = mt * vx[j] + (fx[j] + (kExt ? fxe[j] : 0.0));
    const double by = mt * vy[j] + (fy[j] + (kExt ? fye[j] : 0.0));
    const double mob = mobile[j];
    double m01 = 0.0, m10 = 0.0;
    if constexpr (kCoriolis) {
      const double mf = m * cor[j];
      m01 -= mf;
      m10 += mf;
    }
    const double inv_det = mob / (mt * mt - m01 * m10);
    vx[j] = (mt * bx - m01 * by) * inv_det;
    vy[j] = (mt * by - m10 * bx) * inv_det;
    omega[j] = mob * (omega[j] + tau * torque[j] / inertia[j]);
  }
}

template <bool kCoriolis, bool kExt>
[[gnu::always_inline]] inline void linear_all(const KickConsts& q, const KickArrays& k) {
  linear_block<kCoriolis, kExt>(q, k.n, k.mass, k.inertia, k.fx, k.fy, k.fx_ext, k.fy_ext, k.torque,
                                kCoriolis ? k.coriolis : nullptr, k.mobile, k.vx, k.vy, k.omega);
}

template <bool kCoriolis, bool kExt>
void linear_baseline(const KickConsts& q, const KickArrays& k) {
  linear_all<kCoriolis, kExt>(q, k);
}
template <bool kCoriolis, bool kExt>
FLOES_KICK_AVX2 void linear_avx2(const KickConsts& q, const KickArrays& k) {
  linear_all<kCoriolis, kExt>(q, k);
}
template <bool kCoriolis, bool kExt>
FLOES_KICK_AVX512 void linear_avx512(const KickConsts& q, const KickArrays& k) {
  linear_all<kCoriolis, kExt>(q, k);
}

template <bool kCoriolis, bool kExt>
void linear_isa(Isa isa, const KickConsts& q, const KickArrays& k) {
#if FLOES_HAVE_ISA_CLONES
  if (isa == Isa::Avx512) return linear_avx512<kCoriolis, kExt>(q, k);
  if (isa == Isa::Avx2) return linear_avx2<kCoriolis, kExt>(q, k);
#endif
  linear_baseline<kCoriolis, kExt>(q, k);
}

template <bool kCoriolis>
void linear_at(Isa isa, const KickConsts& q, const KickArrays& k) {
  if (k.fx_ext)
    linear_isa<kCoriolis, true>(isa, q, k);
  else
    linear_isa<kCoriolis, false>(isa, q, k);
}

void require_external_force(const KickArrays& k) {
  if (!k.fx_ext || !k.fy_ext)
    throw std::logic_error("half kick with drag: the external force arrays are required");
}

template <bool kCoriolis, bool kStress>
std::size_t quartic_at(Isa isa, const KickConsts& q, const KickArrays& k) {
#if FLOES_HAVE_ISA_CLONES
  if (isa == Isa::Avx512) return quartic_avx512<kCoriolis, kStress>(q, k);
  if (isa == Isa::Avx2) return quartic_avx2<kCoriolis, kStress>(q, k);
#endif
  return quartic_baseline<kCoriolis, kStress>(q, k);
}

}  // namespace

void half_kick_newton(KickKind kind, const OceanDragParams& ocean, const KickArrays& a,
                      double tau) {
  require_external_force(a);
  const KickConsts q = kick_consts(ocean, tau, kind);
  switch (kind) {
    case KickKind::Explicit:
      newton_all<false, false>(q, a);
      break;
    case KickKind::Drag:
      newton_all<true, false>(q, a);
      break;
    case KickKind::Coriolis:
      newton_all<false, true>(q, a);
      break;
    case KickKind::DragCoriolis:
      newton_all<true, true>(q, a);
      break;
  }
}

void half_kick_quartic(KickKind kind, const OceanDragParams& ocean, const KickArrays& a, double tau,
                       Isa isa, std::size_t* fallbacks) {
  if (!isa_supported(isa)) isa = Isa::Baseline;
  const KickConsts q = kick_consts(ocean, tau, kind);
  const bool stress = a.stress_x != nullptr;
  std::size_t nf = 0;
  switch (kind) {
    case KickKind::Explicit:
      linear_at<false>(isa, q, a);
      break;
    case KickKind::Coriolis:
      linear_at<true>(isa, q, a);
      break;
    case KickKind::Drag:
      require_external_force(a);
      nf = stress ? quartic_at<false, true>(isa, q, a) : quartic_at<false, false>(isa, q, a);
      break;
    case KickKind::DragCoriolis:
      require_external_force(a);
      nf = stress ? quartic_at<true, true>(isa, q, a) : quartic_at<true, false>(isa, q, a);
      break;
  }
  if (fallbacks) *fallbacks = nf;
}

Isa kick_isa() {
  static const Isa isa = cpu_isa();
  return isa;
}

}  // namespace floes
