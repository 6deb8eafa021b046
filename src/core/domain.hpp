#pragma once
// The model's plane domain: an axis-aligned rectangle in projected metres, periodic or closed
// in each direction. Closed sides are handled by walls or coast elements, not by the Domain.
#include <cmath>

namespace floes {

struct Domain {
  double xmin = 0, xmax = 1, ymin = 0, ymax = 1;  // m
  bool periodic_x = false;
  bool periodic_y = false;

  double length_x() const { return xmax - xmin; }
  double length_y() const { return ymax - ymin; }
  double area() const { return length_x() * length_y(); }
  bool contains(double x, double y) const { return x >= xmin && x < xmax && y >= ymin && y < ymax; }

  /// Minimum-image separation along x (identity when not periodic).
  double wrap_dx(double dx) const {
    if (!periodic_x) return dx;
    const double L = length_x();
    return dx - L * std::nearbyint(dx / L);
  }
  double wrap_dy(double dy) const {
    if (!periodic_y) return dy;
    const double L = length_y();
    return dy - L * std::nearbyint(dy / L);
  }
  /// Map a position back into the domain along its periodic directions.
  void wrap_position(double& x, double& y) const {
    if (periodic_x) x = xmin + (x - xmin) - length_x() * std::floor((x - xmin) / length_x());
    if (periodic_y) y = ymin + (y - ymin) - length_y() * std::floor((y - ymin) / length_y());
  }
};

}  // namespace floes
