#pragma once
// Minimal scene driver for the bonded-contact tests: a brute-force pair list and explicit
// velocity-Verlet stepping (PHYSICS §2 without drag). Fixed elements are not kicked; they move
// with their prescribed velocity (used for grips and pushers).
#include <cmath>
#include <functional>

#include "contact/contact_model.hpp"
#include "core/domain.hpp"
#include "elements/element_store.hpp"
#include "neighbors/pair_list.hpp"

namespace floes::scene {

/// Every pair with centre distance below r_i + r_j + skin (nearest image where periodic).
inline PairList all_pairs_within(const ElementStore& e, const Domain& d, double skin) {
  PairList p;
  const bool per = d.periodic_x || d.periodic_y;
  for (std::size_t i = 0; i < e.size(); ++i)
    for (std::size_t j = i + 1; j < e.size(); ++j) {
      const double rx = e.x[j] - e.x[i], ry = e.y[j] - e.y[i];
      const double dx = d.wrap_dx(rx), dy = d.wrap_dy(ry);
      const double cut = e.radius[i] + e.radius[j] + skin;
      if (dx * dx + dy * dy < cut * cut) {
        p.i.push_back(static_cast<std::uint32_t>(i));
        p.j.push_back(static_cast<std::uint32_t>(j));
        if (per) {
          p.shift_x.push_back(dx - rx);
          p.shift_y.push_back(dy - ry);
        }
      }
    }
  return p;
}

struct Stepper {
  ElementStore& e;
  ContactModel& contact;
  Domain domain;
  double dt = 1.0;
  double skin = 0.0;                                // pair-list skin, m
  int rebuild_every = 0;                            // 0: build the pair list once
  std::function<void(ElementStore&)> extra_forces;  // walls, loads (added after contacts)
  std::function<void(ElementStore&)> after_drift;   // kinematic constraints (grips)
  PairList pairs;
  long steps = 0;

  void rebuild() {
    pairs = all_pairs_within(e, domain, skin);
    contact.on_rebuild(e, pairs);
  }
  void forces() {
    e.clear_forces();
    contact.add_forces(e, pairs, domain, dt);
    if (extra_forces) extra_forces(e);
  }
  void init() {
    rebuild();
    forces();
  }
  void kick(double h) {
    for (std::size_t k = 0; k < e.size(); ++k) {
      if (e.is_fixed(k)) continue;
      e.vx[k] += h * e.fx[k] / e.mass[k];
      e.vy[k] += h * e.fy[k] / e.mass[k];
      e.omega[k] += h * e.torque[k] / e.inertia[k];
    }
  }
  void step() {
    kick(0.5 * dt);
    for (std::size_t k = 0; k < e.size(); ++k) {
      e.x[k] += dt * e.vx[k];
      e.y[k] += dt * e.vy[k];
      e.theta[k] += dt * e.omega[k];
    }
    if (after_drift) after_drift(e);
    ++steps;
    if (rebuild_every > 0 && steps % rebuild_every == 0) rebuild();
    forces();
    kick(0.5 * dt);
    contact.after_substep(e, pairs, domain, dt);
  }
  double kinetic_energy() const {
    double k = 0;
    for (std::size_t n = 0; n < e.size(); ++n) {
      if (e.is_fixed(n)) continue;
      k += 0.5 * e.mass[n] * (e.vx[n] * e.vx[n] + e.vy[n] * e.vy[n]) +
           0.5 * e.inertia[n] * e.omega[n] * e.omega[n];
    }
    return k;
  }
};

}  // namespace floes::scene
