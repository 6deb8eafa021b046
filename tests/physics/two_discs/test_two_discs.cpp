// VERIFICATION D2: two-disc head-on collision with the `hooke` contact and damping ratio zeta.
// The normal motion in contact is a damped linear oscillator of reduced mass m_red:
//   restitution  e   = exp(-zeta pi / sqrt(1 - zeta^2))
//   contact time t_c = pi / sqrt(kn / m_red (1 - zeta^2))
// asserted within 1 %; with zeta = 0 the total energy (kinetic + kn delta^2 / 2) drifts by
// less than 1e-6 (relative) over 1e5 sub-steps of repeated collisions.
// The scene runs the full pipeline: NeighborList, HookeContact, velocity Verlet.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "contact/hooke.hpp"
#include "core/constants.hpp"
#include "model/integrator.hpp"
#include "neighbors/neighbor_list.hpp"

namespace floes {
namespace {

constexpr double kPi = constants::kPi;

struct Scene {
  ElementStore e;
  Domain d;
  double m_red = 0;
};

// Two discs of radius 1 m, ice 1 m thick (m = 917 pi kg each), approaching head-on along x
// at +-v0 with a gap of `gap` m.
Scene make_scene(double v0, double gap, Domain d) {
  Scene s;
  s.d = d;
  for (int side = -1; side <= 1; side += 2) {
    ElementInit in;
    in.radius = 1.0;
    in.ice_area = kPi;
    in.ice_volume = kPi;
    in.x = side * (1.0 + 0.5 * gap);
    in.y = 0.0;
    in.vx = -side * v0;
    s.e.add(in);
  }
  s.m_red = 0.5 * s.e.mass[0];
  return s;
}

double overlap(const ElementStore& e, const Domain& d) {
  const double dx = d.wrap_dx(e.x[1] - e.x[0]), dy = d.wrap_dy(e.y[1] - e.y[0]);
  return e.radius[0] + e.radius[1] - std::hypot(dx, dy);
}

// One velocity-Verlet sub-step: kick, drift, rebuild if needed, forces, kick.
struct Stepper {
  Scene& s;
  NeighborList nl{NeighborParams{0.2, true}};
  HookeContact contact;
  InverseMass inv;
  double dt;
  Stepper(Scene& sc, const HookeParams& p, double dt_) : s(sc), contact(p), dt(dt_) {
    rebuild();
    s.e.clear_forces();
    contact.add_forces(s.e, nl.pairs(), s.d, dt);
  }
  void rebuild() {
    nl.build(s.e, s.d);
    inv.update(s.e);
    contact.on_rebuild(s.e, nl.pairs());
  }
  void step() {
    half_kick_explicit(s.e, inv, 0.5 * dt);
    const double moved = drift(s.e, inv, s.d, dt);
    if (nl.needs_rebuild(s.e, s.d, moved)) rebuild();
    s.e.clear_forces();
    contact.add_forces(s.e, nl.pairs(), s.d, dt);
    half_kick_explicit(s.e, inv, 0.5 * dt);
  }
};

class Restitution : public ::testing::TestWithParam<double> {};

TEST_P(Restitution, MatchesDampedOscillator) {
  const double zeta = GetParam();
  const double kn = 1e6;  // N/m
  Scene s = make_scene(0.5, 0.05, Domain{-50, 50, -50, 50, false, false});
  const HookeParams p = HookeParams::from_damping_ratio(kn, zeta, s.m_red, 0.3);
  const double t_c = kPi / std::sqrt(kn / s.m_red * (1 - zeta * zeta));
  const double e_exact = std::exp(-zeta * kPi / std::sqrt(1 - zeta * zeta));
  const double dt = t_c / 2000.0;
  Stepper st(s, p, dt);
  const double v_in = s.e.vx[1] - s.e.vx[0];  // relative velocity, < 0 (approaching)
  double t = 0, t_start = -1, t_end = -1, prev = overlap(s.e, s.d);
  for (int k = 0; k < 200000 && t_end < 0; ++k) {
    st.step();
    t += dt;
    const double now = overlap(s.e, s.d);
    // Crossings of delta = 0, interpolated linearly within the sub-step.
    if (prev <= 0 && now > 0) t_start = t - dt * now / (now - prev);
    if (prev > 0 && now <= 0 && t_start >= 0) t_end = t - dt * now / (now - prev);
    prev = now;
  }
  ASSERT_GT(t_end, 0.0) << "the discs did not separate";
  for (int k = 0; k < 10; ++k) st.step();  // out of contact: velocities are final
  const double v_out = s.e.vx[1] - s.e.vx[0];
  const double e_num = -v_out / v_in;
  EXPECT_NEAR(e_num / e_exact, 1.0, 0.01) << "e = " << e_num << " exact " << e_exact;
  EXPECT_NEAR((t_end - t_start) / t_c, 1.0, 0.01) << "t_c = " << t_end - t_start;
  // Momentum is conserved exactly by the pair forces.
  EXPECT_NEAR(s.e.vx[0] + s.e.vx[1], 0.0, 1e-12);
  std::printf("zeta %.2f: e = %.6f (exact %.6f), t_c = %.6e s (exact %.6e s)\n", zeta, e_num,
              e_exact, t_end - t_start, t_c);
  RecordProperty("restitution", std::to_string(e_num));
  RecordProperty("contact_time", std::to_string(t_end - t_start));
}

INSTANTIATE_TEST_SUITE_P(DampingRatios, Restitution, ::testing::Values(0.0, 0.1, 0.3, 0.6));

TEST(TwoDiscs, EnergyDriftWithoutDamping) {
  // A periodic strip: the pair collides, separates, and meets again through the boundary.
  const double kn = 1e6;
  Scene s = make_scene(0.5, 0.3, Domain{-2.3, 2.3, -20, 20, true, false});
  const HookeParams p = HookeParams::from_damping_ratio(kn, 0.0, s.m_red, 0.3);
  const double t_c = kPi / std::sqrt(kn / s.m_red);
  const double dt = t_c / 2000.0;
  Stepper st(s, p, dt);
  auto energy = [&] {
    const double d = std::max(0.0, overlap(s.e, s.d));
    return kinetic_energy(s.e) + 0.5 * kn * d * d;
  };
  const double e0 = energy();
  int collisions = 0;
  bool in_contact = false;
  double worst_separated = 0;
  for (int k = 0; k < 100000; ++k) {
    st.step();
    const bool c = overlap(s.e, s.d) > 0;
    collisions += c && !in_contact;
    in_contact = c;
    if (!c) worst_separated = std::max(worst_separated, std::fabs(energy() / e0 - 1.0));
  }
  EXPECT_GE(collisions, 5);
  EXPECT_LT(worst_separated, 1e-6);
  EXPECT_LT(std::fabs(energy() / e0 - 1.0), 1e-6);
  std::printf("%d collisions, largest relative energy change out of contact %.3e\n",
              collisions, worst_separated);
  RecordProperty("energy_drift", std::to_string(worst_separated));
}

}  // namespace
}  // namespace floes
