#include "forcing/external_forces.hpp"

#include <cmath>

#include "core/aligned_vector.hpp"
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
  // (Each element's kick is its own: splitting the range changes no bit.)
  const std::size_t head = a.vx ? doubles_to_line(a.vx, a.n) : 0;
  if (head > 0 && head < a.n) {
    half_kick_quartic(kind, ocean, a.slice(0, head), tau, kick_isa());
    half_kick_quartic(kind, ocean, a.slice(head, a.n - head), tau, kick_isa());
    return;
  }
  half_kick_quartic(kind, ocean, a, tau, kick_isa());
}

}  // namespace floes
