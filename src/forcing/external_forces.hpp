#pragma once
// External forces on elements (PHYSICS §3) and the half kick of the integrator with ocean drag
// and Coriolis implicit (PHYSICS §2). Plain functions of plain values: no I/O, no clock.
//
// Conventions: x east, y north, angles anticlockwise, k×u = (−u_y, u_x). The ocean turning
// angle θ_w rotates the relative velocity anticlockwise (positive θ_w turns the stress to the
// left of the relative velocity, as for the northern-hemisphere boundary layer written with
// R(θ_w); CICE's "cosw/sinw" convention).
#include <cstddef>
#include <cmath>
#include <cstdint>

namespace floes {

/// Air–ice drag: τ_a = ρ_a C_a |u_a| u_a  (N m-2).
struct AirDragParams {
  double rho_air = 1.3;   // kg m-3
  double c_air = 1.2e-3;  // air–ice drag coefficient, 1
};

/// Ocean–ice drag: τ_w = ρ_w C_w |u_w − v| R(θ_w)(u_w − v)  (N m-2).
struct OceanDragParams {
  double rho_water = 1026.0;  // kg m-3
  double c_water = 5.5e-3;    // ice–ocean drag coefficient, 1
  double turning_angle = 0.0; // θ_w, rad
};

/// Air stress for wind (ua, va), m s-1 → (taux, tauy), N m-2.
inline void air_stress(const AirDragParams& p, double ua, double va, double& taux,
                       double& tauy) {
  const double s = p.rho_air * p.c_air * std::sqrt(ua * ua + va * va);
  taux = s * ua;
  tauy = s * va;
}

/// Ocean stress on the ice for current (uw, vw) and ice velocity (vx, vy), N m-2.
void ocean_stress(const OceanDragParams& p, double uw, double vw, double vx, double vy,
                  double& taux, double& tauy);

/// Per-element inputs of the half kick. Arrays of length n; `mobile` is 1 for mobile and 0 for
/// fixed elements (fixed elements keep zero velocity, branch-free).
struct KickArrays {
  std::size_t n = 0;
  const double* mass = nullptr;       // kg
  const double* inertia = nullptr;    // kg m2
  const double* area = nullptr;       // ice area A, m2
  const double* fx = nullptr;         // explicit pair force (contacts, bonds), N
  const double* fy = nullptr;
  // Explicit external force (air, tilt), N. Null for a force of +0.0 everywhere, which only
  // the kicks without drag accept (they then skip reading it).
  const double* fx_ext = nullptr;
  const double* fy_ext = nullptr;
  const double* torque = nullptr;     // N m
  const double* uw = nullptr;         // ocean current, m s-1 (used when drag is on)
  const double* vw = nullptr;
  const double* coriolis = nullptr;   // f, s-1 (used when Coriolis is on)
  const std::uint8_t* mobile = nullptr;
  double* vx = nullptr;
  double* vy = nullptr;
  double* omega = nullptr;
  // Optional (drag kicks): add stress_weight × the ocean stress on the ice at the new
  // velocity, τ_w (N m-2), to stress_x/stress_y — the time mean over sub-steps for the export.
  double* stress_x = nullptr;
  double* stress_y = nullptr;
  double stress_weight = 0.0;
  /// Elements [b, b + count) of these arrays.
  KickArrays slice(std::size_t b, std::size_t count) const {
    KickArrays s = *this;
    s.n = count;
    auto at = [b](auto*& p) {
      if (p) p += b;
    };
    at(s.mass), at(s.inertia), at(s.area), at(s.fx), at(s.fy), at(s.fx_ext), at(s.fy_ext);
    at(s.torque), at(s.uw), at(s.vw), at(s.coriolis), at(s.mobile), at(s.vx), at(s.vy);
    at(s.omega), at(s.stress_x), at(s.stress_y);
    return s;
  }
};

/// Which implicit terms are active; chosen once at initialization (STYLE rule 2).
enum class KickKind { Explicit, Drag, Coriolis, DragCoriolis };

/// One half kick over τ = dt/2 (PHYSICS §2, with the ocean drag linearised by its full
/// Jacobian: see external_forces.cpp): solves per element, in Picard notation,
///   [(m/τ) I + D R(θ_w) + m f J] v_new = (m/τ) v_old + F_expl + D R(θ_w) u_w,
///   D = ρ_w C_w A |u_w − v_old|,  J = [[0,−1],[1,0]],
/// and ω_new = ω_old + τ torque / I (explicit). Stable for any τ: drag and Coriolis are
/// backward Euler within the half kick.
void half_kick(KickKind kind, const OceanDragParams& ocean, const KickArrays& a, double tau);

/// Coriolis parameter f = 2 Ω sin(latitude), latitude in degrees.
double coriolis_parameter(double latitude_deg);

}  // namespace floes
