#pragma once
// Power diagram (radical Voronoi tessellation) of a set of discs in the model domain
// (PHYSICS §1: an element's initial ice area is the area of its cell; §4: a bond's width L is
// the edge its cell shares with the neighbour's cell).
//
// The power of a point p with respect to disc i (centre x_i, radius r_i) is
//   pow_i(p) = |p - x_i|^2 - r_i^2                                        [m2]
// and cell i is the set of points of the domain whose power is smallest for disc i. The
// boundary between cells i and j is the radical line pow_i(p) = pow_j(p), i.e. in
// coordinates relative to x_i, with u = x_j - x_i,
//   p . u = (|u|^2 + r_i^2 - r_j^2) / 2.
// Cells are convex polygons; discs that do not overlap lie inside their own cells. A disc
// may own no cell at all (fully dominated by larger overlapping discs): its area is 0.
//
// Periodic directions of the Domain are honoured: cells wrap, and a cell is described in
// coordinates unwrapped around its own centre. Closed sides clip the cells.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/domain.hpp"

namespace floes {

/// Axis-aligned rectangle, m. Used for land (e.g. land cells of the grid).
struct Rect {
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  double area() const { return (xmax - xmin) * (ymax - ymin); }
};

/// Two neighbouring elements and the length of the edge their cells share.
struct SharedEdge {
  std::size_t i = 0, j = 0;  // element indices, i < j
  double length = 0;         // L, m
};

struct PowerDiagramOptions {
  /// Keep every cell's polygon (vertex_offset, vx, vy) in the result.
  bool keep_polygons = false;
  /// Shared edges shorter than this fraction of (r_i + r_j) are not reported (such edges are
  /// the round-off remains of a vertex where four or more cells meet, as in a hexagonal
  /// lattice).
  double min_edge_fraction = 1e-9;
};

struct PowerDiagram {
  std::vector<double> area;        // cell ∩ domain, m2 (0 for a disc without a cell)
  std::vector<double> ocean_area;  // cell ∩ domain minus land, m2
  std::vector<SharedEdge> edges;   // each neighbouring pair once, sorted by (i, j)
  /// Polygons (only with keep_polygons): cell k has vertices vertex_offset[k] ..
  /// vertex_offset[k+1]-1, anticlockwise, in absolute coordinates unwrapped around x_k
  /// (they may lie outside the domain across a periodic side).
  std::vector<std::size_t> vertex_offset;
  std::vector<double> vx, vy;
};

/// The power diagram of discs (x[k], y[k], r[k]) in `domain`, with ocean areas that exclude
/// the `land` rectangles. Land rectangles must not overlap each other (grid cells do not);
/// parts outside the domain are ignored. Centres must lie inside the domain along closed
/// directions (they are wrapped along periodic ones). Cost O(N k) with k the number of
/// neighbours examined per cell (about 10-30).
/// Throws InputError for a centre outside the domain, a non-positive radius or a malformed
/// land rectangle.
PowerDiagram power_diagram(const Domain& domain, const std::vector<double>& x,
                           const std::vector<double>& y, const std::vector<double>& r,
                           const std::vector<Rect>& land = {},
                           const PowerDiagramOptions& options = {});

/// Area of the convex polygon (px, py; n vertices, anticlockwise) inside rectangle `rect`
/// (Sutherland–Hodgman clipping, then the shoelace formula), m2.
double convex_polygon_rect_area(const double* px, const double* py, std::size_t n,
                                const Rect& rect);

/// Land rectangles from a rectilinear grid's land mask: x_edges (nx+1), y_edges (ny+1),
/// ocean_mask (nx*ny, index j*nx+i, 1 = ocean, 0 = land). Runs of land cells along x are
/// merged into one rectangle, so the rectangles are disjoint and few.
std::vector<Rect> land_rects_from_mask(const std::vector<double>& x_edges,
                                       const std::vector<double>& y_edges,
                                       const std::vector<std::uint8_t>& ocean_mask);

/// Total area of the land rectangles inside the domain, m2.
double land_area(const Domain& domain, const std::vector<Rect>& land);

/// The ocean predicate of a domain with land rectangles: true where (x, y) is in the domain
/// and not on land (binned look-up, O(1) per query). Points are wrapped along periodic
/// directions first.
std::function<bool(double, double)> ocean_predicate(const Domain& domain, std::vector<Rect> land);

}  // namespace floes
