#pragma once
// Fixed coast elements along the land mask: the solid boundary that mobile ice collides with.
#include <vector>

#include "elements/element_store.hpp"
#include "grid/grid.hpp"

namespace floes {

/// Fixed elements (ElementKind::Fixed) of radius `radius` (m) on a square lattice of spacing
/// 2 radius aligned with the grid's lower-left corner, kept where the lattice point lies in a
/// land cell within `layers` element diameters (layers * 2 radius) of the nearest ocean cell.
/// Interior land further from the ocean is left empty; nothing is placed outside the grid
/// (the grid's outer edges are the Domain's business: walls or periodicity).
/// Each element gets ice_area = (2 radius)^2 (its lattice cell), thickness 1 m, no snow,
/// zero velocity and id -1 (the store assigns ids). Fixed elements are skipped by the remap.
std::vector<ElementInit> make_coast_elements(const Grid& grid, double radius, int layers);

}  // namespace floes
