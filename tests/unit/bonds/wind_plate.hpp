#pragma once
// A test scene shared by the bond tests (test_bond_repro, test_hopkins_window): DEMSI's
// hexagonal plate of `rings` rings of discs (R = 500 m, spacing 2R, thickness 0.8-1.2 m), every
// nearest-neighbour pair bonded, the bottom row fixed, and a wind force of stress tau (Pa,
// varied by up to 30 % per disc) on the others towards (0.447, -0.894).
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "bonds/lattice.hpp"
#include "core/domain.hpp"
#include "elements/element_store.hpp"

namespace floes::test {

struct Plate {
  ElementStore e;
  Domain domain;
  std::vector<BondSpec> edges;
  std::vector<double> fwx, fwy;  // wind force on each disc, N
};

inline Plate make_plate(int rings, double tau) {
  Plate s;
  const double R = 500.0, area = M_PI * R * R;
  s.e.set_mass_params(MassParams{900.0, 330.0, 0.05});
  HexPlateSpec spec;
  spec.rings = rings;
  spec.radius = R;
  spec.bond_thickness = -1.0;  // min(h_i, h_j)
  HexLattice plate = make_hex_plate(s.e, spec);
  s.domain = plate.domain;
  s.edges = std::move(plate.edges);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double& v : s.e.ice_volume) v = area * (0.8 + 0.4 * u(rng));
  s.e.update_mass();
  s.fwx.assign(s.e.size(), 0.0);
  s.fwy.assign(s.e.size(), 0.0);
  for (std::size_t k = 0; k < s.e.size(); ++k) {
    if (s.e.is_fixed(k)) continue;
    s.fwx[k] = tau * area * 0.447 * (1.0 + 0.3 * u(rng));
    s.fwy[k] = -tau * area * 0.894 * (1.0 + 0.3 * u(rng));
  }
  return s;
}

}  // namespace floes::test
