#include "model/integrator.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "core/aligned_vector.hpp"
#include "neighbors/isa.hpp"

namespace floes {

void InverseMass::update(const ElementStore& e) {
  const std::size_t n = e.size();
  inv_mass.resize(n);
  inv_inertia.resize(n);
  mobile.resize(n);
  all_mobile = true;
  for (std::size_t k = 0; k < n; ++k) {
    const bool mob = !e.is_fixed(k);
    all_mobile = all_mobile && mob;
    mobile[k] = mob ? 1.0 : 0.0;
    inv_mass[k] = mob ? 1.0 / e.mass[k] : 0.0;
    inv_inertia[k] = mob ? 1.0 / e.inertia[k] : 0.0;
  }
}

namespace {
void check(const ElementStore& e, const InverseMass& inv) {
  if (inv.size() != e.size()) {
    throw std::logic_error("InverseMass is stale: call update() after the element set changed");
  }
}

// Returns max |v|^2 over [first, last).
//
// The loop runs in blocks of kKickBlock elements, and within a block in four sweeps of at
// most six arrays each (x-velocity, y-velocity, spin, then the drift of all three). One sweep
// over all twelve arrays at once is several times slower once the arrays are large: the
// allocator then places each array at the same offset within a 4 KiB page, so element k of
// every array falls into the same L1 set (8 ways) and the lines evict each other. The
// arithmetic is the same as one sweep's, element by element (identical results).
constexpr std::size_t kKickBlock = 512;

template <bool kKick, bool kMask>
double kick_drift_loop(ElementStore& e, const InverseMass& inv, std::size_t first,
                       std::size_t last, double dtk, double dtd) {
  double* __restrict x = e.x.data();
  double* __restrict y = e.y.data();
  double* __restrict vx = e.vx.data();
  double* __restrict vy = e.vy.data();
  double* __restrict th = e.theta.data();
  double* __restrict om = e.omega.data();
  double* __restrict fx = e.fx.data();
  double* __restrict fy = e.fy.data();
  double* __restrict tq = e.torque.data();
  const double* __restrict im = inv.inv_mass.data();
  const double* __restrict ii = inv.inv_inertia.data();
  const double* __restrict mob = inv.mobile.data();
  double v2max = 0.0;
  for (std::size_t b0 = first; b0 < last; b0 += kKickBlock) {
    const std::size_t b1 = std::min(last, b0 + kKickBlock);
    if constexpr (kKick) {
      // v += dt F / m (the mask zeroes a fixed element's velocity; 1 * v is exactly v).
      for (std::size_t k = b0; k < b1; ++k) {
        vx[k] = (kMask ? mob[k] * vx[k] : vx[k]) + dtk * im[k] * fx[k];
        fx[k] = 0.0;
      }
      for (std::size_t k = b0; k < b1; ++k) {
        vy[k] = (kMask ? mob[k] * vy[k] : vy[k]) + dtk * im[k] * fy[k];
        fy[k] = 0.0;
      }
      for (std::size_t k = b0; k < b1; ++k) {
        om[k] = (kMask ? mob[k] * om[k] : om[k]) + dtk * ii[k] * tq[k];
        tq[k] = 0.0;
      }
      for (std::size_t k = b0; k < b1; ++k) {
        const double u = vx[k], v = vy[k];
        x[k] += dtd * u;
        y[k] += dtd * v;
        th[k] += dtd * om[k];
        const double s2 = u * u + v * v;
        v2max = s2 > v2max ? s2 : v2max;
      }
    } else {
      for (std::size_t k = b0; k < b1; ++k) {
        const double u = kMask ? mob[k] * vx[k] : vx[k];
        const double v = kMask ? mob[k] * vy[k] : vy[k];
        const double w = kMask ? mob[k] * om[k] : om[k];
        x[k] += dtd * u;
        y[k] += dtd * v;
        th[k] += dtd * w;
        const double s2 = u * u + v * v;
        v2max = s2 > v2max ? s2 : v2max;
      }
    }
  }
  return v2max;
}

}  // namespace

void half_kick_explicit(ElementStore& e, const InverseMass& inv, double dt_half) {
  check(e, inv);
  const std::size_t n = e.size();
  double* __restrict vx = e.vx.data();
  double* __restrict vy = e.vy.data();
  double* __restrict om = e.omega.data();
  const double* __restrict fx = e.fx.data();
  const double* __restrict fy = e.fy.data();
  const double* __restrict tq = e.torque.data();
  const double* __restrict im = inv.inv_mass.data();
  const double* __restrict ii = inv.inv_inertia.data();
  const double* __restrict mob = inv.mobile.data();
  for (std::size_t k = 0; k < n; ++k) {
    vx[k] = mob[k] * vx[k] + dt_half * im[k] * fx[k];
    vy[k] = mob[k] * vy[k] + dt_half * im[k] * fy[k];
    om[k] = mob[k] * om[k] + dt_half * ii[k] * tq[k];
  }
}

void half_kick_explicit(ElementStore& e, double dt_half) {
  InverseMass inv;
  inv.update(e);
  half_kick_explicit(e, inv, dt_half);
}

double drift(ElementStore& e, const InverseMass& inv, const Domain& d, double dt) {
  check(e, inv);
  const double v2 = inv.all_mobile ? kick_drift_loop<false, false>(e, inv, 0, e.size(), 0.0, dt)
                                   : kick_drift_loop<false, true>(e, inv, 0, e.size(), 0.0, dt);
  return dt * std::sqrt(v2);
}

double drift(ElementStore& e, const Domain& d, double dt) {
  return drift_range(e, 0, e.size(), dt);
}

namespace {

// The drift loop of drift_range at each instruction-set level (neighbors/isa.hpp; no FMA
// contraction in this file, so every level gives the same bits). The largest |v|² is taken
// over the bit patterns: s2 = u² + v² is +0 or more, or NaN, and the bits of such doubles,
// read as unsigned integers, order like their values, with every NaN (of either sign) above
// all of them. An integer maximum vectorises where the select chain of a floating-point one
// (kept NaN-sticky) ran scalar at ~4 ns per element, as long as the two half kicks.
[[gnu::always_inline]] inline std::uint64_t drift_body(
    double* __restrict x, double* __restrict y, double* __restrict th, const double* __restrict vx,
    const double* __restrict vy, const double* __restrict om, const std::uint8_t* __restrict kind,
    std::size_t n, double dt) {
  const std::uint8_t mobile = static_cast<std::uint8_t>(ElementKind::Mobile);
  std::uint64_t most = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double m = kind[k] == mobile ? 1.0 : 0.0;
    const double u = m * vx[k], v = m * vy[k];
    x[k] += dt * u;
    y[k] += dt * v;
    th[k] += dt * m * om[k];
    const std::uint64_t s2 = std::bit_cast<std::uint64_t>(u * u + v * v);
    most = s2 > most ? s2 : most;
  }
  return most;
}

using DriftFn = std::uint64_t (*)(double*, double*, double*, const double*, const double*,
                                  const double*, const std::uint8_t*, std::size_t, double);
std::uint64_t drift_baseline(double* x, double* y, double* th, const double* vx, const double* vy,
                             const double* om, const std::uint8_t* kind, std::size_t n, double dt) {
  return drift_body(x, y, th, vx, vy, om, kind, n, dt);
}
FLOES_TARGET_AVX2 std::uint64_t drift_avx2(double* x, double* y, double* th, const double* vx,
                                           const double* vy, const double* om,
                                           const std::uint8_t* kind, std::size_t n, double dt) {
  return drift_body(x, y, th, vx, vy, om, kind, n, dt);
}
FLOES_TARGET_AVX512 std::uint64_t drift_avx512(double* x, double* y, double* th, const double* vx,
                                               const double* vy, const double* om,
                                               const std::uint8_t* kind, std::size_t n, double dt) {
  return drift_body(x, y, th, vx, vy, om, kind, n, dt);
}

DriftFn drift_fn() {
  static const DriftFn fn = [] {
    switch (cpu_isa()) {
      case Isa::Avx512:
        return &drift_avx512;
      case Isa::Avx2:
        return &drift_avx2;
      default:
        return &drift_baseline;
    }
  }();
  return fn;
}

}  // namespace

double drift_range(ElementStore& e, std::size_t begin, std::size_t end, double dt) {
  // Mobility from the kind array (no inverse masses needed for a drift).
  if (end <= begin) return 0.0;
  auto run = [&](std::size_t b, std::size_t count) {
    return drift_fn()(e.x.data() + b, e.y.data() + b, e.theta.data() + b, e.vx.data() + b,
                      e.vy.data() + b, e.omega.data() + b, e.kind.data() + b, count, dt);
  };
  // The head before the first cache line on its own (aligned_vector.hpp, doubles_to_line).
  // The bit patterns order like the values, every NaN above: their maximum is the range's.
  const std::size_t head = doubles_to_line(e.x.data() + begin, end - begin);
  std::uint64_t most = head > 0 ? run(begin, head) : 0;
  if (begin + head < end) most = std::max(most, run(begin + head, end - begin - head));
  return dt * std::sqrt(std::bit_cast<double>(most));  // NaN when a speed was NaN
}

double kick_drift(ElementStore& e, const InverseMass& inv, const Domain& d, double dt_kick,
                  double dt_drift) {
  check(e, inv);
  const double v2 =
      inv.all_mobile ? kick_drift_loop<true, false>(e, inv, 0, e.size(), dt_kick, dt_drift)
                     : kick_drift_loop<true, true>(e, inv, 0, e.size(), dt_kick, dt_drift);
  return dt_drift * std::sqrt(v2);
}

KickArrays kick_arrays_of(ElementStore& e, std::vector<double>& fext_x, std::vector<double>& fext_y,
                          std::vector<double>& uw, std::vector<double>& vw,
                          std::vector<double>& coriolis, std::vector<std::uint8_t>& mobile) {
  KickArrays k;
  k.n = e.size();
  k.mass = e.mass.data();
  k.inertia = e.inertia.data();
  k.area = e.ice_area.data();
  k.fx = e.fx.data();
  k.fy = e.fy.data();
  k.fx_ext = fext_x.data();
  k.fy_ext = fext_y.data();
  k.torque = e.torque.data();
  k.uw = uw.data();
  k.vw = vw.data();
  k.coriolis = coriolis.data();
  k.mobile = mobile.data();
  k.vx = e.vx.data();
  k.vy = e.vy.data();
  k.omega = e.omega.data();
  return k;
}

double kick_kick_drift(KickKind kind, const OceanDragParams& ocean, const KickArrays& k,
                       ElementStore& e, std::size_t begin, double tau, double dt) {
  if (kind == KickKind::Drag || kind == KickKind::DragCoriolis || k.stress_x)
    throw std::logic_error("kick_kick_drift: only for kicks without drag");
  // 256 elements: the ~14 arrays of a block (28 KB) stay in L1 between the sweeps.
  constexpr std::size_t kBlock = 256;
  double moved = 0.0;
  // The first block ends at a cache line (aligned_vector.hpp, doubles_to_line).
  const std::size_t head = doubles_to_line(e.x.data() + begin, k.n);
  for (std::size_t b0 = 0; b0 < k.n;) {
    const std::size_t nb = b0 == 0 && head > 0 ? head : std::min(kBlock, k.n - b0);
    const KickArrays b = k.slice(b0, nb);
    half_kick(kind, ocean, b, tau);
    half_kick(kind, ocean, b, tau);
    e.clear_forces(begin + b0, begin + b0 + nb);  // read by the kicks: in cache
    // dt · sqrt(.) is monotone, so the largest block value is drift_range's over the whole
    // range; a NaN (an unstable step) is kept, as drift_range keeps it.
    const double m = drift_range(e, begin + b0, begin + b0 + nb, dt);
    moved = (m > moved || m != m) ? m : moved;
    b0 += nb;
  }
  return moved;
}

void wrap_positions(ElementStore& e, const Domain& d) {
  if (!d.periodic_x && !d.periodic_y) return;
  for (std::size_t k = 0; k < e.size(); ++k) d.wrap_position(e.x[k], e.y[k]);
}

double kinetic_energy(const ElementStore& e) {
  double ke = 0.0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    if (e.is_fixed(k)) continue;
    ke += 0.5 * e.mass[k] * (e.vx[k] * e.vx[k] + e.vy[k] * e.vy[k]) +
          0.5 * e.inertia[k] * e.omega[k] * e.omega[k];
  }
  return ke;
}

}  // namespace floes
