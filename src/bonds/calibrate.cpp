#include "bonds/calibrate.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace floes {

namespace {

// Virial stress of the bonds: sigma_ab = (1/A) sum d_a F_b (F: bond force on i).
void virial(const HopkinsContact& c, const ElementStore& e, const Domain& dom, double& sxx,
            double& syy, double& fmax) {
  const BondTable& b = c.bonds();
  sxx = syy = fmax = 0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (!b.intact[k]) continue;
    const std::uint32_t i = b.i[k], j = b.j[k];
    const double ci = std::cos(e.theta[i]), si = std::sin(e.theta[i]);
    const double cj = std::cos(e.theta[j]), sj = std::sin(e.theta[j]);
    const BondWorld w = HopkinsContact::bond_world(b, k, e, dom, ci, si, cj, sj);
    const BondStiffness ks = c.stiffness(k);
    const BondForce f = bond_force(w, bond_frame(w, ks), b.width[k], b.chi1[k], b.chi2[k]);
    sxx += w.dx * f.fx;
    syy += w.dy * f.fy;
    fmax = std::max(fmax, std::hypot(f.fx, f.fy));
  }
  sxx /= dom.area();
  syy /= dom.area();
}

}  // namespace

ElasticResponse measure_elastic_response(const ElementStore& elements, const BondTable& bonds,
                                         const Domain& domain, HopkinsParams params,
                                         const ElasticTestSpec& spec) {
  if (!domain.periodic_x || !domain.periodic_y)
    throw Error("measure_elastic_response: the packing must sit in a doubly periodic box");
  if (bonds.size() == 0) throw Error("measure_elastic_response: the packing has no bonds");
  params.failure = false;
  params.ridging = false;
  ElementStore e = elements;
  HopkinsContact c(params);
  c.bonds() = bonds;
  c.bonds().refresh_indices(e);
  Domain dom = domain;
  const double eps = spec.strain;
  for (std::size_t k = 0; k < e.size(); ++k) {
    e.x[k] = dom.xmin + (e.x[k] - dom.xmin) * (1.0 + eps);
    e.vx[k] = e.vy[k] = e.omega[k] = 0;
  }
  dom.xmax = dom.xmin + (dom.xmax - dom.xmin) * (1.0 + eps);
  PairList none;
  c.on_rebuild(e, none);
  // relaxation: damped velocity Verlet at 0.1 of the stable step, damping near critical for
  // the slowest mode of the box is not needed: we damp each element at a fixed rate.
  double kmax = c.max_stiffness(e), mmin = 1e300;
  for (std::size_t k = 0; k < e.size(); ++k) mmin = std::min(mmin, e.mass[k]);
  const double dt = 0.1 * std::sqrt(mmin / kmax);
  const double gamma = 0.05 / dt * 0.1;  // velocity damping rate, s-1
  ElasticResponse out;
  auto forces = [&]() {
    e.clear_forces();
    c.add_forces(e, none, dom, dt);
  };
  forces();
  double sxx, syy, fmax;
  virial(c, e, dom, sxx, syy, fmax);
  const double fscale = std::max(fmax, 1e-300);
  std::size_t step = 0;
  auto residual = [&]() {
    double r = 0;
    for (std::size_t k = 0; k < e.size(); ++k) r = std::max(r, std::hypot(e.fx[k], e.fy[k]));
    return r / fscale;
  };
  double res = residual();
  while (res > spec.tolerance && step < spec.max_steps) {
    const double damp = std::exp(-gamma * dt);
    for (std::size_t k = 0; k < e.size(); ++k) {
      e.vx[k] = damp * (e.vx[k] + 0.5 * dt * e.fx[k] / e.mass[k]);
      e.vy[k] = damp * (e.vy[k] + 0.5 * dt * e.fy[k] / e.mass[k]);
      e.omega[k] = damp * (e.omega[k] + 0.5 * dt * e.torque[k] / e.inertia[k]);
      e.x[k] += dt * e.vx[k];
      e.y[k] += dt * e.vy[k];
      e.theta[k] += dt * e.omega[k];
    }
    forces();
    for (std::size_t k = 0; k < e.size(); ++k) {
      e.vx[k] += 0.5 * dt * e.fx[k] / e.mass[k];
      e.vy[k] += 0.5 * dt * e.fy[k] / e.mass[k];
      e.omega[k] += 0.5 * dt * e.torque[k] / e.inertia[k];
    }
    ++step;
    if (step % 100 == 0) res = residual();
  }
  res = residual();
  virial(c, e, dom, sxx, syy, fmax);
  out.C11 = sxx / eps;
  out.C12 = syy / eps;
  out.nu = out.C12 / out.C11;
  out.E_2d = out.C11 * (1.0 - out.nu * out.nu);
  double hsum = 0, wsum = 0;
  for (std::size_t k = 0; k < c.bonds().size(); ++k) {
    hsum += c.bonds().thickness[k] * c.bonds().width[k];
    wsum += c.bonds().width[k];
  }
  out.E = out.E_2d / (hsum / wsum);
  out.relax_steps = step;
  out.residual = res;
  return out;
}

}  // namespace floes
