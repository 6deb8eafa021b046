#include "contact/hooke.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"

namespace floes {

HookeParams HookeParams::lammps(double kn, double gamma_n, double mu, bool tangential_damping) {
  HookeParams p;
  p.kn = kn;
  p.kt = 2.0 / 7.0 * kn;
  p.gamma_n = gamma_n;
  p.gamma_t = tangential_damping ? 0.5 * gamma_n : 0.0;
  p.mu = mu;
  p.tangential_damping = tangential_damping;
  return p;
}

HookeParams HookeParams::from_damping_ratio(double kn, double zeta, double m_eff, double mu) {
  if (!(zeta >= 0 && zeta < 1)) {
    std::ostringstream msg;
    msg << "hooke damping ratio zeta must be in [0, 1) (got " << zeta << ")";
    throw ConfigError(msg.str());
  }
  if (!(m_eff > 0) || !(kn > 0)) {
    throw ConfigError("hooke: kn and the reduced mass must be > 0 to set gamma_n from zeta");
  }
  return lammps(kn, 2.0 * zeta * std::sqrt(kn / m_eff), mu, true);
}

void HookeParams::validate() const {
  auto check = [](double v, const char* name, const char* units) {
    if (!(v >= 0) || !std::isfinite(v)) {
      std::ostringstream msg;
      msg << "hooke contact parameter " << name << " must be finite and >= 0 " << units
          << " (got " << v << ")";
      throw ConfigError(msg.str());
    }
  };
  check(kn, "kn", "N m-1");
  check(kt, "kt", "N m-1");
  check(gamma_n, "gamma_n", "s-1");
  check(gamma_t, "gamma_t", "s-1");
  check(mu, "mu", "");
}

HookeContact::HookeContact(const HookeParams& params) : params_(params) {
  params_.validate();
  if (!params_.tangential_damping) params_.gamma_t = 0.0;
}

void HookeContact::update_masses(const ElementStore& e, const PairList& pairs) {
  const std::size_t np = pairs.size();
  m_eff_.resize(np);
  const std::uint8_t fixed = static_cast<std::uint8_t>(ElementKind::Fixed);
  for (std::size_t k = 0; k < np; ++k) {
    const std::uint32_t i = pairs.i[k], j = pairs.j[k];
    // 1 / m_eff = 1/m_i + 1/m_j, a fixed element contributing 0.
    const double ii = e.kind[i] == fixed ? 0.0 : 1.0 / e.mass[i];
    const double ij = e.kind[j] == fixed ? 0.0 : 1.0 / e.mass[j];
    m_eff_[k] = 1.0 / (ii + ij);
  }
}

void HookeContact::on_rebuild(const ElementStore& e, const PairList& pairs) {
  if (!tracking_) {
    history_.reset(e, pairs);
    xi_x_.assign(pairs.size(), 0.0);
    xi_y_.assign(pairs.size(), 0.0);
    tracking_ = true;
  } else {
    history_.remap(e, pairs, {&xi_x_, &xi_y_});
  }
  update_masses(e, pairs);
}

namespace {

// The pair loop: CSR over i (the i-element's force and torque stay in registers), scatter to
// j. kShift: the list carries periodic image shifts.
template <bool kShift>
void hooke_loop(const HookeParams& p, ElementStore& e, const PairList& pairs,
                const double* __restrict m_eff, double* __restrict xi_x,
                double* __restrict xi_y, double dt) {
  const double* __restrict x = e.x.data();
  const double* __restrict y = e.y.data();
  const double* __restrict vx = e.vx.data();
  const double* __restrict vy = e.vy.data();
  const double* __restrict om = e.omega.data();
  const double* __restrict rad = e.radius.data();
  double* __restrict fx = e.fx.data();
  double* __restrict fy = e.fy.data();
  double* __restrict tq = e.torque.data();
  const std::uint32_t* __restrict jj = pairs.j.data();
  const std::uint32_t* __restrict off = pairs.offset.data();
  const double* __restrict sx = kShift ? pairs.shift_x.data() : nullptr;
  const double* __restrict sy = kShift ? pairs.shift_y.data() : nullptr;
  const std::size_t n = e.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t k0 = off[i], k1 = off[i + 1];
    if (k0 == k1) continue;
    const double xi = x[i], yi = y[i], vxi = vx[i], vyi = vy[i], omi = om[i], ri = rad[i];
    double fxi = 0, fyi = 0, tqi = 0;
    for (std::uint32_t k = k0; k < k1; ++k) {
      const std::uint32_t j = jj[k];
      HookePairState s;
      s.dx = xi - x[j];
      s.dy = yi - y[j];
      if constexpr (kShift) {
        s.dx -= sx[k];
        s.dy -= sy[k];
      }
      s.dvx = vxi - vx[j];
      s.dvy = vyi - vy[j];
      s.r_i = ri;
      s.r_j = rad[j];
      s.omega_i = omi;
      s.omega_j = om[j];
      s.m_eff = m_eff[k];
      s.xi_x = xi_x[k];
      s.xi_y = xi_y[k];
      const HookePairResult r = hooke_pair(p, s, dt);
      xi_x[k] = r.xi_x;
      xi_y[k] = r.xi_y;
      fxi += r.fx;
      fyi += r.fy;
      tqi += r.torque_i;
      fx[j] -= r.fx;
      fy[j] -= r.fy;
      tq[j] += r.torque_j;
    }
    fx[i] += fxi;
    fy[i] += fyi;
    tq[i] += tqi;
  }
}

// The same for a list that is not grouped by i (no CSR offsets).
void hooke_loop_flat(const HookeParams& p, ElementStore& e, const PairList& pairs,
                     const double* m_eff, double* xi_x, double* xi_y, double dt) {
  const bool shift = pairs.has_shifts();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::uint32_t i = pairs.i[k], j = pairs.j[k];
    HookePairState s;
    s.dx = e.x[i] - e.x[j] - (shift ? pairs.shift_x[k] : 0.0);
    s.dy = e.y[i] - e.y[j] - (shift ? pairs.shift_y[k] : 0.0);
    s.dvx = e.vx[i] - e.vx[j];
    s.dvy = e.vy[i] - e.vy[j];
    s.r_i = e.radius[i];
    s.r_j = e.radius[j];
    s.omega_i = e.omega[i];
    s.omega_j = e.omega[j];
    s.m_eff = m_eff[k];
    s.xi_x = xi_x[k];
    s.xi_y = xi_y[k];
    const HookePairResult r = hooke_pair(p, s, dt);
    xi_x[k] = r.xi_x;
    xi_y[k] = r.xi_y;
    e.fx[i] += r.fx;
    e.fy[i] += r.fy;
    e.torque[i] += r.torque_i;
    e.fx[j] -= r.fx;
    e.fy[j] -= r.fy;
    e.torque[j] += r.torque_j;
  }
}

}  // namespace

void HookeContact::add_forces(ElementStore& e, const PairList& pairs, const Domain& domain,
                              double dt) {
  if (!tracking_ || xi_x_.size() != pairs.size() || m_eff_.size() != pairs.size()) {
    throw std::logic_error("HookeContact::add_forces: on_rebuild was not called for this list");
  }
  const bool csr = pairs.offset.size() == e.size() + 1;
  if (!csr) {
    hooke_loop_flat(params_, e, pairs, m_eff_.data(), xi_x_.data(), xi_y_.data(), dt);
  } else if (pairs.has_shifts()) {
    hooke_loop<true>(params_, e, pairs, m_eff_.data(), xi_x_.data(), xi_y_.data(), dt);
  } else {
    hooke_loop<false>(params_, e, pairs, m_eff_.data(), xi_x_.data(), xi_y_.data(), dt);
  }
}

double HookeContact::max_stiffness(const ElementStore&) const {
  return std::max(params_.kn, params_.kt);
}

std::size_t HookeContact::count_contacts(const ElementStore& e, const PairList& pairs) {
  std::size_t c = 0;
  const bool shift = pairs.has_shifts();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::uint32_t i = pairs.i[k], j = pairs.j[k];
    const double dx = e.x[i] - e.x[j] - (shift ? pairs.shift_x[k] : 0.0);
    const double dy = e.y[i] - e.y[j] - (shift ? pairs.shift_y[k] : 0.0);
    const double rs = e.radius[i] + e.radius[j];
    c += dx * dx + dy * dy < rs * rs;
  }
  return c;
}

}  // namespace floes
