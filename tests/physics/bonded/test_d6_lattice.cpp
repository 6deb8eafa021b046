// VERIFICATION D6: a periodic hexagonal bonded lattice under uniaxial strain has the
// in-plane modulus E h and Poisson ratio nu of the calibration (docs/science-bonds.md §3),
// within 2 %, measured by the numerical calibration tool (measure_elastic_response).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bonds/calibrate.hpp"
#include "bonds/lattice.hpp"
#include "contact/calibration.hpp"

using namespace floes;

namespace {
struct Lattice {
  ElementStore e;
  HexLattice lat;
  BondTable bonds;
  Lattice(double spacing, double h) {
    HexLatticeSpec s;
    s.nx = 12;
    s.ny = 12;
    s.spacing = spacing;
    s.thickness = h;
    s.periodic_x = s.periodic_y = true;
    lat = make_hex_lattice(e, s);
    bonds.create_from_edges(e, lat.domain, lat.edges);
  }
};
}  // namespace

TEST(D6HexLattice, ModulusAndPoissonRatioMatchCalibration) {
  for (double nu : {-0.2, 0.0, 0.2, 0.3, 1.0 / 3.0}) {
    Lattice l(500.0, 1.5);
    HopkinsParams p;
    p.E = 2.0e9;
    p.nu = nu;
    const ElasticResponse r = measure_elastic_response(l.e, l.bonds, l.lat.domain, p);
    std::printf("nu = %+.4f: E = %.6e Pa (target %.6e), nu_eff = %+.6f\n", nu, r.E, p.E, r.nu);
    EXPECT_NEAR(r.E, p.E, 0.02 * p.E) << "nu " << nu;
    EXPECT_NEAR(r.nu, nu, 0.02 * std::max(std::abs(nu), 0.05)) << "nu " << nu;
  }
}

TEST(D6HexLattice, DirectCalibrationFollowsLatticeFormula) {
  // PHYSICS §4 literal stiffnesses: the lattice formula predicts what the tool measures
  Lattice l(100.0, 1.0);
  HopkinsParams p;
  p.E = 1.0e9;
  p.nu = 0.3;
  p.calibration = BondCalibration::Direct;
  const ElasticResponse r = measure_elastic_response(l.e, l.bonds, l.lat.domain, p);
  const double L = 100.0 / std::sqrt(3.0);
  const HexCalibrated k = direct_bond_stiffness(p.E, p.nu, 1.0, 100.0);
  const LatticeElastic el = hex_lattice_elastic(k.k_n * L, k.k_s * L);
  EXPECT_NEAR(r.E_2d, el.E_2d, 0.02 * el.E_2d);
  EXPECT_NEAR(r.nu, el.nu, 0.02 * el.nu);
}

TEST(D6HexLattice, ToolRelaxesADisorderedPacking) {
  // jittered lattice bonded by gap: non-affine relaxation is needed; the tool converges and
  // reports a positive modulus and a Poisson ratio in the representable range
  Lattice l(100.0, 1.0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.9, 1.0);
  std::uniform_real_distribution<double> j(-5.0, 5.0);
  for (std::size_t k = 0; k < l.e.size(); ++k) {
    l.e.radius[k] = 50.0 * u(rng);
    l.e.x[k] += j(rng);
    l.e.y[k] += j(rng);
  }
  BondTable gap;
  gap.create_by_gap(l.e, l.lat.domain, 25.0);
  HopkinsParams p;
  p.E = 1.0e9;
  p.nu = 0.25;
  ElasticTestSpec spec;
  spec.tolerance = 1e-6;
  const ElasticResponse r = measure_elastic_response(l.e, gap, l.lat.domain, p, spec);
  std::printf("disordered: E = %.4e Pa, nu = %.4f, steps %zu, residual %.1e\n", r.E, r.nu,
              r.relax_steps, r.residual);
  EXPECT_LT(r.residual, 1e-6);
  EXPECT_GT(r.E, 0.0);
  EXPECT_GT(r.nu, -1.0);
  EXPECT_LT(r.nu, 1.0 / 3.0 + 0.05);
}
