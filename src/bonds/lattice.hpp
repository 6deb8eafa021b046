#pragma once
// A hexagonal (triangular-lattice) packing of equal discs with its power-diagram bonds, for
// calibration, verification scenes and benchmarks. Rows run along x; odd rows are shifted by
// half a spacing. Each disc's cell is a regular hexagon of area (sqrt3/2) d^2, and each bond's
// width is the shared hexagon edge d / sqrt3.
#include <cstddef>
#include <vector>

#include "bonds/bond_table.hpp"
#include "core/domain.hpp"
#include "elements/element_store.hpp"

namespace floes {

struct HexLatticeSpec {
  std::size_t nx = 10, ny = 10;  // discs per row, rows (ny even for a periodic y direction)
  double spacing = 1.0;          // d, centre distance of neighbours, m
  double thickness = 1.0;        // h, m
  double x0 = 0, y0 = 0;         // centre of the first disc, m
  bool periodic_x = false, periodic_y = false;
};

struct HexLattice {
  Domain domain;                // the box (periodic where asked; else the bounding box + d)
  std::vector<BondSpec> edges;  // nearest-neighbour pairs with L = d / sqrt3
};

/// Append the lattice to `e` (mobile discs, radius d/2, area (sqrt3/2) d^2, volume h times
/// area) and return its domain and bond list.
HexLattice make_hex_lattice(ElementStore& e, const HexLatticeSpec& s);

}  // namespace floes
