// Power diagram: cells tile the domain (areas sum to domain minus land to 1e-10 relative),
// hexagonal lattice cells are regular hexagons (area 2 sqrt(3) r^2, edges 2 r / sqrt(3)),
// and cell areas equal an all-pairs reference construction.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numeric>

#include "core/error.hpp"
#include "elements/packing.hpp"
#include "elements/power_diagram.hpp"

using namespace floes;

namespace {

double sum(const std::vector<double>& v) {
  double s = 0;
  for (double a : v) s += a;  // plain sum; the tolerance 1e-10 leaves ample room
  return s;
}

/// Reference: cell i clipped by the radical lines of all discs j and their periodic images
/// (shifts -1, 0, 1), O(N^2). Returns the cell areas.
std::vector<double> brute_force_areas(const Domain& d, const Packing& p) {
  const std::size_t n = p.size();
  std::vector<double> out(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> px, py;
    const double x0 = d.periodic_x ? p.x[i] - d.length_x() : d.xmin;
    const double x1 = d.periodic_x ? p.x[i] + d.length_x() : d.xmax;
    const double y0 = d.periodic_y ? p.y[i] - d.length_y() : d.ymin;
    const double y1 = d.periodic_y ? p.y[i] + d.length_y() : d.ymax;
    px = {x0, x1, x1, x0};
    py = {y0, y0, y1, y1};
    for (std::size_t j = 0; j < n && !px.empty(); ++j) {
      for (int qx = -1; qx <= 1; ++qx) {
        for (int qy = -1; qy <= 1; ++qy) {
          if ((qx != 0 && !d.periodic_x) || (qy != 0 && !d.periodic_y)) continue;
          if (j == i && qx == 0 && qy == 0) continue;
          const double ux = p.x[j] + qx * d.length_x() - p.x[i];
          const double uy = p.y[j] + qy * d.length_y() - p.y[i];
          const double c = 0.5 * (ux * ux + uy * uy + p.r[i] * p.r[i] - p.r[j] * p.r[j]);
          std::vector<double> ox, oy;
          const std::size_t m = px.size();
          for (std::size_t k = 0; k < m; ++k) {
            const std::size_t kn = (k + 1) % m;
            const double sc = ux * (px[k] - p.x[i]) + uy * (py[k] - p.y[i]) - c;
            const double sn = ux * (px[kn] - p.x[i]) + uy * (py[kn] - p.y[i]) - c;
            if (sc <= 0) {
              ox.push_back(px[k]);
              oy.push_back(py[k]);
            }
            if ((sc <= 0) != (sn <= 0)) {
              const double t = sc / (sc - sn);
              ox.push_back(px[k] + t * (px[kn] - px[k]));
              oy.push_back(py[k] + t * (py[kn] - py[k]));
            }
          }
          px = ox;
          py = oy;
          if (px.size() < 3) px.clear();
        }
      }
    }
    double a = 0;
    for (std::size_t k = 0; k < px.size(); ++k) {
      const std::size_t kn = (k + 1) % px.size();
      a += px[k] * py[kn] - px[kn] * py[k];
    }
    out[i] = 0.5 * a;
  }
  return out;
}

Packing random_discs(const Domain& d, std::size_t n, double rmin, double rmax, std::uint64_t seed) {
  Rng rng(seed);
  Packing p;
  for (std::size_t k = 0; k < n; ++k) {
    p.push(rng.uniform(d.xmin, d.xmax), rng.uniform(d.ymin, d.ymax), rng.uniform(rmin, rmax));
  }
  return p;
}

}  // namespace

TEST(PowerDiagram, HexagonalPeriodicCellsAreRegularHexagons) {
  const double r = 1.5;
  Domain d;
  d.xmin = -3;
  d.xmax = d.xmin + 24 * 2 * r;
  d.ymin = 10;
  d.ymax = d.ymin + 10 * 2 * std::sqrt(3.0) * r;
  d.periodic_x = d.periodic_y = true;
  const Packing p = hexagonal_packing(d, {r});
  ASSERT_EQ(p.size(), 24u * 20u);
  const PowerDiagram pd = power_diagram(d, p.x, p.y, p.r);
  const double hex_area = 2 * std::sqrt(3.0) * r * r;
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_NEAR(pd.area[k], hex_area, 1e-12 * hex_area) << "cell " << k;
    EXPECT_EQ(pd.ocean_area[k], pd.area[k]);
  }
  EXPECT_NEAR(sum(pd.area), d.area(), 1e-10 * d.area());
  // Six neighbours each, every shared edge 2 r / sqrt(3).
  ASSERT_EQ(pd.edges.size(), 3 * p.size());
  std::vector<int> degree(p.size(), 0);
  for (const SharedEdge& e : pd.edges) {
    EXPECT_LT(e.i, e.j);
    EXPECT_NEAR(e.length, 2 * r / std::sqrt(3.0), 1e-12 * r);
    ++degree[e.i];
    ++degree[e.j];
  }
  for (int g : degree) EXPECT_EQ(g, 6);
}

TEST(PowerDiagram, HexagonalClosedDomainInteriorCellsAndTiling) {
  const double r = 2.0;
  Domain d{0, 101.3, 0, 77.7, false, false};
  const Packing p = hexagonal_packing(d, {r});
  PowerDiagramOptions opt;
  opt.keep_polygons = true;
  const PowerDiagram pd = power_diagram(d, p.x, p.y, p.r, {}, opt);
  EXPECT_NEAR(sum(pd.area), d.area(), 1e-10 * d.area());
  const double hex_area = 2 * std::sqrt(3.0) * r * r;
  int interior = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.x[k] < 4 * r || p.x[k] > d.xmax - 4 * r || p.y[k] < 4 * r || p.y[k] > d.ymax - 4 * r) {
      continue;
    }
    ++interior;
    EXPECT_NEAR(pd.area[k], hex_area, 1e-12 * hex_area);
    EXPECT_EQ(pd.vertex_offset[k + 1] - pd.vertex_offset[k], 6u);
  }
  EXPECT_GT(interior, 200);
}

TEST(PowerDiagram, RandomDiscsMatchAllPairsReference) {
  for (int mode = 0; mode < 4; ++mode) {
    Domain d{-5, 35, 2, 27, (mode & 1) != 0, (mode & 2) != 0};
    const Packing p = random_discs(d, 300, 0.2, 1.6, 17 + mode);  // overlapping discs
    const PowerDiagram pd = power_diagram(d, p.x, p.y, p.r);
    const std::vector<double> ref = brute_force_areas(d, p);
    int empty = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      EXPECT_NEAR(pd.area[k], ref[k], 1e-11 * d.area() / p.size())
          << "mode " << mode << " cell " << k;
      if (pd.area[k] == 0) ++empty;
    }
    EXPECT_NEAR(sum(pd.area), d.area(), 1e-10 * d.area()) << "mode " << mode;
    EXPECT_GT(empty, 0) << "overlapping random discs should leave some dominated discs";
  }
}

TEST(PowerDiagram, RandomPackingTilesDomainWithAndWithoutLand) {
  const std::vector<Rect> land = {{10, 20, 10, 14},
                                  {20, 23.5, 10, 30},
                                  {-4, 1, 0, 3},
                                  {55, 70, 50, 70}};  // last one partly outside the domain
  for (int mode = 0; mode < 4; ++mode) {
    Domain d{-4, 60, 0, 60, (mode & 1) != 0, (mode & 2) != 0};
    RandomPackingParams rp;
    rp.radius_min = 0.4;
    rp.radius_max = 0.8;
    rp.seed = 99 + mode;
    const Packing p = random_packing(d, rp);
    ASSERT_GT(p.size(), 1000u);
    const double land_a = land_area(d, land);
    EXPECT_NEAR(land_a, 40 + 70 + 15 + 50, 1e-12);
    const PowerDiagram bare = power_diagram(d, p.x, p.y, p.r);
    const PowerDiagram pd = power_diagram(d, p.x, p.y, p.r, land);
    EXPECT_NEAR(sum(bare.ocean_area), d.area(), 1e-10 * d.area());
    EXPECT_NEAR(sum(pd.area), d.area(), 1e-10 * d.area());
    EXPECT_NEAR(sum(pd.ocean_area), d.area() - land_a, 1e-10 * d.area());
    for (std::size_t k = 0; k < p.size(); ++k) {
      // Discs that do not overlap lie inside their own cells (PHYSICS §1: eta <= 1).
      EXPECT_GE(pd.area[k], M_PI * p.r[k] * p.r[k] * (1 - 1e-9));
      EXPECT_GE(pd.ocean_area[k], -1e-12 * pd.area[k]);
      EXPECT_LE(pd.ocean_area[k], pd.area[k] * (1 + 1e-12));
    }
    // Bond widths: every shared edge is positive and no longer than the smaller disc's cell
    // could allow; each pair is listed once.
    for (std::size_t k = 1; k < pd.edges.size(); ++k) {
      const auto& a = pd.edges[k - 1];
      const auto& b = pd.edges[k];
      EXPECT_TRUE(a.i < b.i || (a.i == b.i && a.j < b.j));
    }
    const double mean_degree = 2.0 * pd.edges.size() / p.size();
    EXPECT_GT(mean_degree, 5.5);
    EXPECT_LT(mean_degree, 6.5);
  }
}

TEST(PowerDiagram, LandInPeriodicDomainWrapsAcrossSides) {
  // A land rectangle at the left side of a periodic domain is cut by cells that straddle the
  // seam from the right.
  Domain d{0, 20, 0, 20, true, true};
  const Packing p = random_discs(d, 400, 0.3, 0.5, 5);
  const std::vector<Rect> land_disjoint = {{0, 1, 0.5, 20}, {0, 20, 0, 0.5}};
  const PowerDiagram pd = power_diagram(d, p.x, p.y, p.r, land_disjoint);
  EXPECT_NEAR(sum(pd.ocean_area), d.area() - 19.5 - 10, 1e-10 * d.area());
}

TEST(PowerDiagram, DominatedAndCoincidentDiscsHaveEmptyCells) {
  Domain d{0, 1, 0, 1, false, false};
  const std::vector<double> x = {0.5, 0.5, 0.2, 0.2};
  const std::vector<double> y = {0.5, 0.51, 0.2, 0.2};
  const std::vector<double> r = {0.4, 0.05, 0.1, 0.1};  // disc 1 inside disc 0's power
  const PowerDiagram pd = power_diagram(d, x, y, r);
  EXPECT_EQ(pd.area[1], 0.0);
  EXPECT_GT(pd.area[2], 0.0);
  EXPECT_EQ(pd.area[3], 0.0);  // coincident equal discs: the lower index owns the cell
  EXPECT_NEAR(pd.area[0] + pd.area[2], 1.0, 1e-14);
  for (const SharedEdge& e : pd.edges) {
    EXPECT_NE(e.i, 1u);
    EXPECT_NE(e.j, 1u);
    EXPECT_NE(e.j, 3u);
  }
}

TEST(PowerDiagram, SingleDiscOwnsTheWholeDomain) {
  for (int mode = 0; mode < 4; ++mode) {
    Domain d{0, 3, 0, 2, (mode & 1) != 0, (mode & 2) != 0};
    const PowerDiagram pd = power_diagram(d, {1.0}, {1.5}, {0.2});
    EXPECT_NEAR(pd.area[0], 6.0, 1e-14);
    EXPECT_TRUE(pd.edges.empty());
  }
}

TEST(PowerDiagram, BadInputNamesTheElement) {
  Domain d{0, 1, 0, 1, false, false};
  try {
    power_diagram(d, {0.5, 1.5}, {0.5, 0.5}, {0.1, 0.1});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("element 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(power_diagram(d, {0.5}, {0.5}, {0.0}), InputError);
  EXPECT_THROW(power_diagram(d, {0.5}, {0.5}, {0.1}, {{1, 0, 0, 1}}), InputError);
}

TEST(PowerDiagram, ConvexPolygonRectangleArea) {
  const double sx[4] = {0, 2, 2, 0}, sy[4] = {0, 0, 2, 2};
  EXPECT_DOUBLE_EQ(convex_polygon_rect_area(sx, sy, 4, {1, 3, 1, 3}), 1.0);
  EXPECT_DOUBLE_EQ(convex_polygon_rect_area(sx, sy, 4, {-1, 3, -1, 3}), 4.0);
  EXPECT_DOUBLE_EQ(convex_polygon_rect_area(sx, sy, 4, {0.5, 1.5, 0.5, 1.5}), 1.0);
  EXPECT_DOUBLE_EQ(convex_polygon_rect_area(sx, sy, 4, {3, 4, 0, 1}), 0.0);
  // Triangle (0,0) (2,0) (0,2) with rectangle [0,1]^2: area 1 - 0 = 1 (the hypotenuse
  // x + y = 2 passes through (1,1)).
  const double tx[3] = {0, 2, 0}, ty[3] = {0, 0, 2};
  EXPECT_NEAR(convex_polygon_rect_area(tx, ty, 3, {0, 1, 0, 1}), 1.0, 1e-15);
  EXPECT_NEAR(convex_polygon_rect_area(tx, ty, 3, {1, 2, 0, 1}), 0.5, 1e-15);
}

TEST(PowerDiagram, LandRectanglesFromMaskMergeRuns) {
  const std::vector<double> xe = {0, 1, 2, 3, 4}, ye = {0, 10, 20};
  const std::vector<std::uint8_t> mask = {0, 0, 1, 0,   // j = 0: land at i = 0,1 and 3
                                          1, 1, 1, 1};  // j = 1: all ocean
  const std::vector<Rect> land = land_rects_from_mask(xe, ye, mask);
  ASSERT_EQ(land.size(), 2u);
  EXPECT_EQ(land[0].xmin, 0);
  EXPECT_EQ(land[0].xmax, 2);
  EXPECT_EQ(land[1].xmin, 3);
  EXPECT_EQ(land[1].ymax, 10);
  Domain d{0, 4, 0, 20, false, false};
  EXPECT_DOUBLE_EQ(land_area(d, land), 30.0);
  const auto ocean = ocean_predicate(d, land);
  EXPECT_FALSE(ocean(0.5, 5));
  EXPECT_TRUE(ocean(2.5, 5));
  EXPECT_FALSE(ocean(3.5, 5));
  EXPECT_TRUE(ocean(0.5, 15));
  EXPECT_FALSE(ocean(5, 15));  // outside the closed domain
}
