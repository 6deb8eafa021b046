#include "model/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace floes {

void InverseMass::update(const ElementStore& e) {
  const std::size_t n = e.size();
  inv_mass.resize(n);
  inv_inertia.resize(n);
  mobile.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const bool mob = !e.is_fixed(k);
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
template <bool kKick>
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
  for (std::size_t k = first; k < last; ++k) {
    double u = vx[k], v = vy[k], w = om[k];
    if constexpr (kKick) {
      u = mob[k] * u + dtk * im[k] * fx[k];
      v = mob[k] * v + dtk * im[k] * fy[k];
      w = mob[k] * w + dtk * ii[k] * tq[k];
      vx[k] = u;
      vy[k] = v;
      om[k] = w;
      fx[k] = 0.0;
      fy[k] = 0.0;
      tq[k] = 0.0;
    } else {
      u *= mob[k];
      v *= mob[k];
      w *= mob[k];
    }
    x[k] += dtd * u;
    y[k] += dtd * v;
    th[k] += dtd * w;
    const double s2 = u * u + v * v;
    v2max = s2 > v2max ? s2 : v2max;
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
  return dt * std::sqrt(kick_drift_loop<false>(e, inv, 0, e.size(), 0.0, dt));
}

double drift(ElementStore& e, const Domain& d, double dt) {
  // Mobility from the kind array (no inverse masses needed for a drift).
  const std::size_t n = e.size();
  double* __restrict x = e.x.data();
  double* __restrict y = e.y.data();
  double* __restrict th = e.theta.data();
  const double* __restrict vx = e.vx.data();
  const double* __restrict vy = e.vy.data();
  const double* __restrict om = e.omega.data();
  const std::uint8_t* __restrict kind = e.kind.data();
  const std::uint8_t mobile = static_cast<std::uint8_t>(ElementKind::Mobile);
  double v2max = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double m = kind[k] == mobile ? 1.0 : 0.0;
    const double u = m * vx[k], v = m * vy[k];
    x[k] += dt * u;
    y[k] += dt * v;
    th[k] += dt * m * om[k];
    const double s2 = u * u + v * v;
    v2max = (s2 > v2max || s2 != s2) ? s2 : v2max;  // a NaN speed stays NaN: callers see it
  }
  return dt * std::sqrt(v2max);
}

double kick_drift(ElementStore& e, const InverseMass& inv, const Domain& d, double dt_kick,
                  double dt_drift) {
  check(e, inv);
  return dt_drift * std::sqrt(kick_drift_loop<true>(e, inv, 0, e.size(), dt_kick, dt_drift));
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
