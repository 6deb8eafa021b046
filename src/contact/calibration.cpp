#include "contact/calibration.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "core/constants.hpp"
#include "core/error.hpp"

namespace floes {

HexCalibrated hexagonal_bond_stiffness(double E, double nu, double h_b, double L) {
  if (!(nu > -1.0) || nu > 1.0 / 3.0 + 1e-12)
    throw ConfigError("contact.hopkins.nu = " + std::to_string(nu) +
                      ": a hexagonal lattice of Hopkins bonds (central + shear springs) can only "
                      "represent -1 < nu <= 1/3; choose nu in that range or set "
                      "contact.hopkins.calibration: direct");
  if (!(E > 0) || !(h_b > 0) || !(L > 0))
    throw ConfigError(
        "hexagonal bond calibration needs E > 0, h_b > 0 and L > 0 (got E = " + std::to_string(E) +
        " Pa, h_b = " + std::to_string(h_b) + " m, L = " + std::to_string(L) + " m)");
  const double kn = E * h_b / (std::sqrt(3.0) * (1.0 - nu) * L);
  return {kn, kn * std::max(0.0, (1.0 - 3.0 * nu) / (1.0 + nu))};
}

HexCalibrated direct_bond_stiffness(double E, double nu, double h_b, double l0) {
  const double G = E / (2.0 * (1.0 + nu));
  return {E * h_b / l0, G * h_b / l0};
}

LatticeElastic hex_lattice_elastic(double kc, double kt) {
  const double s3 = std::sqrt(3.0);
  return {2.0 * s3 * kc * (kc + kt) / (3.0 * kc + kt), (kc - kt) / (3.0 * kc + kt)};
}

double hex_lattice_tension_peak(double k_n, double k_s, double L, double d, double h,
                                double sigma_t0, double tan_phi, double angle) {
  const LatticeElastic el = hex_lattice_elastic(k_n * L, k_s * L);
  const double ux = std::cos(angle), uy = std::sin(angle);
  const double sig_t = sigma_t0 * h;                      // N m-1
  double peak = std::numeric_limits<double>::infinity();  // in N m-1
  for (int b = 0; b < 3; ++b) {
    const double a = b * constants::kPi / 3.0;
    const double nx = std::cos(a), ny = std::sin(a), tx = -ny, tyy = nx;
    const double un = ux * nx + uy * ny, ut = ux * tx + uy * tyy;
    // tractions per unit applied plane stress sigma (N m-1): compression positive
    const double an = -k_n * d * ((1.0 + el.nu) * un * un - el.nu) / el.E_2d;
    const double as = std::abs(k_s * d * (1.0 + el.nu) * un * ut / el.E_2d);
    if (an < 0) peak = std::min(peak, sig_t / -an);  // sigma_n = -sigma_t
    const double den = as - tan_phi * an;            // |s| = tan(phi)(n + t)
    if (den > 0) peak = std::min(peak, tan_phi * sig_t / den);
  }
  return peak / h;
}

}  // namespace floes
