#include "contact/hertz.hpp"

#include <algorithm>
#include <cmath>

#include "core/config.hpp"

namespace floes {

void HertzContact::declare_config(Schema& s) {
  s.add_double("contact.hertz.E", 1.0e9, "Pa", 0.0, std::nullopt,
               "Young's modulus of the discs (treated as spheres) in the Hertz law");
  s.add_double("contact.hertz.nu", 0.3, "1", -0.99, 0.5, "Poisson ratio of the discs");
  s.add_double("contact.hertz.mu", 0.5, "1", 0.0, std::nullopt, "Coulomb friction coefficient");
  s.add_double("contact.hertz.zeta", 0.0, "1", 0.0, 1.0,
               "normal damping ratio of the critical damping of the tangent stiffness");
}

HertzParams HertzContact::params_from_config(const Config& c) {
  HertzParams p;
  p.E = c.get_double("contact.hertz.E");
  p.nu = c.get_double("contact.hertz.nu");
  p.mu = c.get_double("contact.hertz.mu");
  p.zeta = c.get_double("contact.hertz.zeta");
  if (p.E <= 0) c.fail("contact.hertz.E", "must be > 0 Pa");
  return p;
}

void HertzContact::on_rebuild(const ElementStore& e, const PairList& pairs) {
  std::unordered_map<IdPair, History, IdPairHash> old;
  old.reserve(keys_.size());
  for (std::size_t k = 0; k < keys_.size(); ++k)
    if (hist_[k].xi != 0) old.emplace(keys_[k], hist_[k]);
  keys_.resize(pairs.size());
  hist_.assign(pairs.size(), History{});
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    keys_[k] = IdPair(e.id[pairs.i[k]], e.id[pairs.j[k]]);
    auto it = old.find(keys_[k]);
    if (it != old.end()) hist_[k] = it->second;
  }
}

void HertzContact::add_forces(ElementStore& e, const PairList& pairs, const Domain& domain,
                              double dt) {
  if (hist_.size() != pairs.size()) on_rebuild(e, pairs);
  const double es = p_.e_star(), gs = p_.g_star();
  const bool shifts = pairs.has_shifts();
  max_k_ = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::uint32_t i = pairs.i[k], j = pairs.j[k];
    double dx = e.x[j] - e.x[i], dy = e.y[j] - e.y[i];
    if (shifts) {
      dx += pairs.shift_x[k];
      dy += pairs.shift_y[k];
    }
    const double d2 = dx * dx + dy * dy, rs = e.radius[i] + e.radius[j];
    if (d2 >= rs * rs) {
      hist_[k].xi = 0;
      continue;
    }
    const double d = std::sqrt(d2), nx = dx / d, ny = dy / d, tx = -ny, ty = nx;
    const double delta = rs - d;
    const double r_star = e.radius[i] * e.radius[j] / rs;
    const double a = std::sqrt(r_star * delta);  // contact half-width, m
    const double dvx = e.vx[j] - e.vx[i], dvy = e.vy[j] - e.vy[i];
    const double vn = dvx * nx + dvy * ny;
    const double vt = dvx * tx + dvy * ty - (e.omega[i] * e.radius[i] + e.omega[j] * e.radius[j]);
    const bool fi = e.is_fixed(i), fj = e.is_fixed(j);
    const double m_red = fi   ? e.mass[j]
                         : fj ? e.mass[i]
                              : e.mass[i] * e.mass[j] / (e.mass[i] + e.mass[j]);
    const double kn_tan = 2.0 * es * a;  // dF_n/d delta, N m-1
    double fn = (4.0 / 3.0) * es * a * delta - 2.0 * p_.zeta * std::sqrt(m_red * kn_tan) * vn;
    fn = std::max(fn, 0.0);
    const double kt = 8.0 * gs * a;
    double xi = hist_[k].xi + vt * dt;
    double ft = kt * xi;
    const double cap = p_.mu * fn;
    if (std::abs(ft) > cap) {
      ft = std::copysign(cap, ft);
      xi = ft / kt;
    }
    hist_[k].xi = xi;
    max_k_ = std::max({max_k_, kn_tan, kt});
    const double fx = -fn * nx + ft * tx, fy = -fn * ny + ft * ty;
    e.fx[i] += fx;
    e.fy[i] += fy;
    e.fx[j] -= fx;
    e.fy[j] -= fy;
    e.torque[i] += e.radius[i] * ft;
    e.torque[j] += e.radius[j] * ft;
  }
}

double HertzContact::max_stiffness(const ElementStore&) const {
  return max_k_;
}

}  // namespace floes
