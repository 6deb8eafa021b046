#pragma once
// Calibration of Hopkins bonds to a continuum (E, nu) for the hexagonal lattice
// (docs/science-bonds.md §3 has the derivation).
//
// A bond of width L and stiffnesses k_n, k_s (N m-2) acts on a uniform face separation as a
// central spring k_c = k_n L and a shear spring k_t = k_s L (N m-1). For the triangular
// (hexagonal-packing) lattice of spacing d under a homogeneous strain (no element rotation by
// symmetry) the plane Lame constants are (N m-1, i.e. the 3D constants times h)
//   lambda = (sqrt3/4)(k_c - k_t),   mu = (sqrt3/4)(k_c + k_t),
// so  E h = 2 sqrt3 k_c (k_c + k_t) / (3 k_c + k_t),  nu = (k_c - k_t) / (3 k_c + k_t).
// Inverting: k_t / k_c = (1 - 3 nu) / (1 + nu) and k_c = E h / (sqrt3 (1 - nu)).
// k_t >= 0 needs nu <= 1/3; nu > 1/3 cannot be represented (the code refuses it, see
// hexagonal_bond_stiffness). nu = 1/3 is the central-force lattice (k_s = 0).
#include <cmath>

namespace floes {

/// Per-bond stiffnesses (N m-2) that make a hexagonal lattice of such bonds behave as a
/// continuum of modulus E (Pa), Poisson ratio nu and thickness h_b (m), for bond width L (m):
///   k_n = E h_b / (sqrt3 (1 - nu) L),  k_s = k_n (1 - 3 nu) / (1 + nu).
/// For the power-diagram width of a hexagonal packing, L = l0 / sqrt3, this is
/// k_n = E_b h_b / l0, k_s = G_b h_b / l0 with E_b = E / (1 - nu), G_b = E (1 - 3 nu)/(1 - nu^2).
/// Requires -1 < nu <= 1/3 (throws floes::ConfigError otherwise, naming the key).
struct HexCalibrated {
  double k_n, k_s;  // N m-2
};
HexCalibrated hexagonal_bond_stiffness(double E, double nu, double h_b, double L);

/// The literal PHYSICS §4 stiffnesses k_n = E h_b / l0, k_s = G h_b / l0, G = E / (2(1+nu)).
HexCalibrated direct_bond_stiffness(double E, double nu, double h_b, double l0);

/// Effective plane properties of a hexagonal lattice of central springs k_c and shear springs
/// k_t (N m-1): E_2d (= E h, N m-1) and nu.
struct LatticeElastic {
  double E_2d;  // N m-1
  double nu;    // 1
};
LatticeElastic hex_lattice_elastic(double k_c, double k_t);

/// Lattice estimate of the peak uniaxial stress (Pa) of an intact hexagonal lattice of
/// calibrated bonds, loaded by uniaxial stress at angle `angle` (rad) to the lattice rows:
/// the affine bond tractions of the three bond directions are linear in the stress, so the
/// first criterion of PHYSICS §4 to be met (tension sigma_t0 h, Mohr-Coulomb with slope
/// tan_phi and tension cut-off) gives the peak. Compression is not reached in tension.
/// k_n, k_s in N m-2, spacing d = l0 (m), h (m), sigma_t0 (Pa).
double hex_lattice_tension_peak(double k_n, double k_s, double L, double d, double h,
                                double sigma_t0, double tan_phi, double angle = 0.0);

}  // namespace floes
