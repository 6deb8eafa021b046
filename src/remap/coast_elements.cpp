#include "remap/coast_elements.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace floes {

std::vector<ElementInit> make_coast_elements(const Grid& grid, double radius, int layers) {
  if (!(radius > 0) || layers < 1)
    throw Error("coast elements: radius must be > 0 m and layers >= 1 (got radius " +
                std::to_string(radius) + " m, layers " + std::to_string(layers) + ")");
  const double spacing = 2.0 * radius;
  const double reach = layers * spacing;  // m
  const auto& xe = grid.x_edges();
  const auto& ye = grid.y_edges();
  std::vector<ElementInit> out;
  const long nxp = static_cast<long>(std::floor((grid.xmax() - grid.xmin()) / spacing));
  const long nyp = static_cast<long>(std::floor((grid.ymax() - grid.ymin()) / spacing));
  for (long b = 0; b < nyp; ++b) {
    const double y = grid.ymin() + radius + b * spacing;
    const int j = grid.find_j(y);
    if (j < 0 || j >= grid.ny()) continue;
    for (long a = 0; a < nxp; ++a) {
      const double x = grid.xmin() + radius + a * spacing;
      const int i = grid.find_i(x);
      if (i < 0 || i >= grid.nx() || grid.is_ocean(i, j)) continue;
      // Distance to the nearest ocean cell (rectangle) among the cells within reach.
      const int ia = std::max(grid.find_i(x - reach), 0);
      const int ib = std::min(grid.find_i(x + reach), grid.nx() - 1);
      const int ja = std::max(grid.find_j(y - reach), 0);
      const int jb = std::min(grid.find_j(y + reach), grid.ny() - 1);
      double d2min = std::numeric_limits<double>::infinity();
      for (int jj = ja; jj <= jb; ++jj)
        for (int ii = ia; ii <= ib; ++ii) {
          if (!grid.is_ocean(ii, jj)) continue;
          const double ddx = std::max({xe[ii] - x, 0.0, x - xe[ii + 1]});
          const double ddy = std::max({ye[jj] - y, 0.0, y - ye[jj + 1]});
          d2min = std::min(d2min, ddx * ddx + ddy * ddy);
        }
      if (d2min < reach * reach) {
        ElementInit e;
        e.x = x;
        e.y = y;
        e.radius = radius;
        e.ice_area = spacing * spacing;
        e.ice_volume = e.ice_area * 1.0;
        e.kind = ElementKind::Fixed;
        out.push_back(e);
      }
    }
  }
  return out;
}

}  // namespace floes
