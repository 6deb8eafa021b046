#pragma once
// Numerical calibration test: the effective in-plane modulus and Poisson ratio of any bonded
// packing in a doubly periodic box, measured by a uniaxial-strain test (docs/science-bonds.md §4).
//
// The box and every element centre are stretched affinely by eps along x (eps_yy = 0), the
// elements then relax to equilibrium (damped dynamics with the box held, needed for
// disordered packings; a hexagonal lattice is in equilibrium already), and the virial stress
//   sigma_ab = (1/A_box) sum_bonds d_a F_b   (d = x_j - x_i, F = force on i, tension positive)
// gives C11 = sigma_xx / eps and C12 = sigma_yy / eps. For an isotropic plane medium
//   nu = C12 / C11,  E h = C11 (1 - nu^2).
#include <cstddef>

#include "bonds/hopkins_contact.hpp"

namespace floes {

struct ElasticResponse {
  double C11 = 0, C12 = 0;  // N m-1
  double E_2d = 0;          // E h, N m-1
  double nu = 0;            // 1
  double E = 0;             // E_2d / mean bond thickness, Pa
  std::size_t relax_steps = 0;
  double residual = 0;  // max |F| / (largest bond force) after relaxation
};

struct ElasticTestSpec {
  double strain = 1e-5;  // eps, 1 (small: the response is linear)
  std::size_t max_steps = 200000;
  double tolerance = 1e-7;  // stop when max |F| < tolerance * largest bond force
};

/// `elements` and `bonds` describe the packing in the doubly periodic `domain`; they are
/// copied, not changed. Bond failure and ridging are off during the test.
ElasticResponse measure_elastic_response(const ElementStore& elements, const BondTable& bonds,
                                         const Domain& domain, HopkinsParams params,
                                         const ElasticTestSpec& spec = {});

}  // namespace floes
