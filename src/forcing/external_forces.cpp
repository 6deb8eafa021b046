#include "forcing/external_forces.hpp"

#include <cmath>

#include "core/constants.hpp"
#include "forcing/ocean_kick.hpp"

namespace floes {

void ocean_stress(const OceanDragParams& p, double uw, double vw, double vx, double vy,
                  double& taux, double& tauy) {
  const double du = uw - vx, dv = vw - vy;
  const double s = p.rho_water * p.c_water * std::sqrt(du * du + dv * dv);
  const double c = std::cos(p.turning_angle), sn = std::sin(p.turning_angle);
  taux = s * (c * du - sn * dv);
  tauy = s * (sn * du + c * dv);
}

double coriolis_parameter(double latitude_deg) {
  return 2.0 * constants::kEarthOmega * std::sin(latitude_deg * constants::kPi / 180.0);
}

void half_kick(KickKind kind, const OceanDragParams& ocean, const KickArrays& a, double tau) {
  // The quartic solver (ocean_kick.cpp): the same implicit equation as the Newton solver,
  // solved to round-off in a fixed number of vectorised steps.
  half_kick_quartic(kind, ocean, a, tau, kick_isa());
}

}  // namespace floes
