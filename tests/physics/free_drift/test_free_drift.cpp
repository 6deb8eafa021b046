// D1 (VERIFICATION.md): free drift of one element under uniform wind, no current, Coriolis on.
// Steady state (PHYSICS §3): τ_a = (ρ_w C_w |v| + i ρ h f) v in complex notation, so
//   |τ_a| = |v| sqrt((ρ_w C_w |v|)² + (ρ h f)²),  and v lies atan(ρ h f / (ρ_w C_w |v|))
// to the right of τ_a (northern hemisphere).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "forcing/external_forces.hpp"

using namespace floes;

namespace {

struct Drift {
  double speed, angle_right;  // m s-1; rad, clockwise from the air stress
};

Drift analytic(double tau_a, double rho_h, double f, double rho_cw) {
  // Solve |τ| = s sqrt((ρ_w C_w s)² + (ρ h f)²) for s by bisection on a monotone function.
  double lo = 0, hi = 10;
  for (int it = 0; it < 200; ++it) {
    const double s = 0.5 * (lo + hi);
    (s * std::hypot(rho_cw * s, rho_h * f) > tau_a ? hi : lo) = s;
  }
  const double s = 0.5 * (lo + hi);
  return {s, std::atan2(rho_h * f, rho_cw * s)};
}

Drift simulate(double dt, double steps, double h, double lat) {
  const double area = 1e8, rho_i = 917.0;
  double mass = rho_i * h * area, inertia = 1.0, torque = 0.0, fx, fy;
  double uw = 0, vw = 0, vx = 0, vy = 0, omega = 0;
  const double f = coriolis_parameter(lat);
  std::uint8_t mobile = 1;
  AirDragParams air;
  OceanDragParams ocean;
  double taux, tauy, zero = 0.0;
  air_stress(air, 10.0, 0.0, taux, tauy);
  fx = taux * area;
  fy = tauy * area;
  KickArrays k{1, &mass, &inertia, &area, &zero, &zero, &fx, &fy, &torque, &uw, &vw, &f, &mobile,
               &vx, &vy, &omega};
  for (int s = 0; s < steps; ++s) {
    half_kick(KickKind::DragCoriolis, ocean, k, 0.5 * dt);
    half_kick(KickKind::DragCoriolis, ocean, k, 0.5 * dt);
  }
  return {std::hypot(vx, vy), -std::atan2(vy, vx)};
}

}  // namespace

TEST(FreeDrift, SteadySpeedAndTurningAngle) {
  const double h = 2.0, lat = 80.0;
  AirDragParams air;
  OceanDragParams ocean;
  const double tau = air.rho_air * air.c_air * 100.0;
  const Drift exact =
      analytic(tau, 917.0 * h, coriolis_parameter(lat), ocean.rho_water * ocean.c_water);
  // Several sub-steps, from short to one hour: the implicit kick is stable at any of them.
  for (double dt : {10.0, 60.0, 600.0, 3600.0}) {
    const Drift d = simulate(dt, 5.0 * 86400.0 / dt, h, lat);
    EXPECT_NEAR(d.speed / exact.speed, 1.0, 0.005) << "dt = " << dt;
    EXPECT_NEAR(d.angle_right / exact.angle_right, 1.0, 0.005) << "dt = " << dt;
  }
  // Rule of thumb: ~2 % of the wind speed, turned 20–40° to the right for 2 m ice.
  EXPECT_GT(exact.speed, 0.1);
  EXPECT_LT(exact.speed, 0.4);
}

TEST(FreeDrift, ThinIceUnderStrongWindStaysStable) {
  // 5 cm ice, 40 m/s wind, a one-hour sub-step: the implicit drag keeps it bounded (R3).
  const double area = 1e6, h = 0.05;
  double mass = 917.0 * h * area, inertia = 1.0, torque = 0, uw = 0, vw = 0, vx = 0, vy = 0,
         omega = 0, f = coriolis_parameter(85.0);
  std::uint8_t mobile = 1;
  AirDragParams air;
  OceanDragParams ocean;
  double taux, tauy, zero = 0.0;
  air_stress(air, 40.0, 0.0, taux, tauy);
  double fx = taux * area, fy = tauy * area;
  KickArrays k{1, &mass, &inertia, &area, &zero, &zero, &fx, &fy, &torque, &uw, &vw, &f, &mobile,
               &vx, &vy, &omega};
  for (int s = 0; s < 200; ++s) half_kick(KickKind::DragCoriolis, ocean, k, 1800.0);
  const Drift exact = analytic(taux, 917.0 * h, f, ocean.rho_water * ocean.c_water);
  EXPECT_NEAR(std::hypot(vx, vy) / exact.speed, 1.0, 1e-6);
}
