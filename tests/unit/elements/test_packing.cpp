// Initial packings: hexagonal lattice geometry, random polydisperse packing without overlaps
// beyond tolerance, reproducible bit for bit for a seed, placed only in ocean and clear of
// existing elements; elements built from a packing carry the cell areas.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/config.hpp"
#include "core/error.hpp"
#include "elements/element_store.hpp"
#include "elements/packing.hpp"
#include "elements/power_diagram.hpp"

using namespace floes;

namespace {

/// All-pairs largest overlap, minimum image along periodic directions, m.
double brute_max_overlap(const Domain& d, const Packing& p) {
  double w = -1e300;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double dx = d.wrap_dx(p.x[j] - p.x[i]), dy = d.wrap_dy(p.y[j] - p.y[i]);
      w = std::max(w, p.r[i] + p.r[j] - std::hypot(dx, dy));
    }
  }
  return w;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST(Rng, SplitmixSeededXoshiroIsUniform) {
  Rng a(42), b(42), c(43);
  const std::uint64_t first = a.next();
  EXPECT_EQ(first, b.next());
  EXPECT_NE(first, c.next());
  Rng u(7);
  double lo = 1, hi = 0, mean = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double v = u.uniform();
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    mean += v / n;
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_NEAR(mean, 0.5, 5 * std::sqrt(1.0 / 12 / n));
}

TEST(HexagonalPacking, TouchingNeighboursAndCount) {
  const double r = 0.5;
  Domain d{0, 20, 0, 10, false, false};
  const Packing p = hexagonal_packing(d, {r});
  // Rows at y = r + k sqrt(3) r <= 10 - r: k = 0..10 (11 rows); 20 discs on even rows, 19 on
  // odd rows.
  EXPECT_EQ(p.size(), 6u * 20u + 5u * 19u);
  EXPECT_NEAR(brute_max_overlap(d, p), 0.0, 1e-12);
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_GE(p.x[k] - r, -1e-12);
    EXPECT_LE(p.x[k] + r, 20 + 1e-12);
    EXPECT_GE(p.y[k] - r, -1e-12);
    EXPECT_LE(p.y[k] + r, 10 + 1e-12);
  }
  // The block is centred between closed sides: equal margins.
  const auto [ymin_it, ymax_it] = std::minmax_element(p.y.begin(), p.y.end());
  EXPECT_NEAR(*ymin_it - r, 10 - *ymax_it - r, 1e-12);
  EXPECT_NEAR(*ymin_it - r, 0.5 * (10 - 1 - 10 * std::sqrt(3.0) * r), 1e-12);
  Domain per{0, 20, 0, 8 * std::sqrt(3.0) * r, true, true};
  const Packing q = hexagonal_packing(per, {r});
  EXPECT_EQ(q.size(), 20u * 8u);
  EXPECT_NEAR(brute_max_overlap(per, q), 0.0, 1e-12);
  EXPECT_NEAR(max_overlap(per, q), 0.0, 1e-12);
}

TEST(HexagonalPacking, OnlyInOceanAndClearOfExistingElements) {
  const double r = 0.5;
  Domain d{0, 30, 0, 30, false, false};
  const std::vector<Rect> land = {{10, 20, 10, 20}};
  Packing coast;
  coast.push(5, 25, 2.0);
  for (int how = 0; how < 2; ++how) {
    Placement place;
    if (how == 0) {
      place.land = land;  // exact disc-rectangle test
    } else {
      place.ocean = ocean_predicate(d, land);  // centre and 8 rim points
    }
    place.existing = &coast;
    const Packing p = hexagonal_packing(d, {r}, place);
    ASSERT_GT(p.size(), 500u);
    for (std::size_t k = 0; k < p.size(); ++k) {
      // Distance from the centre to the land square: at least r with rectangles; with the
      // predicate a corner can slip between two rim points, down to r / sqrt(2).
      const double gx = std::max({10 - p.x[k], p.x[k] - 20, 0.0});
      const double gy = std::max({10 - p.y[k], p.y[k] - 20, 0.0});
      EXPECT_GE(std::hypot(gx, gy), (how == 0 ? r : r / std::sqrt(2.0)) - 1e-12) << k;
      EXPECT_GE(std::hypot(p.x[k] - 5, p.y[k] - 25), 2.0 + r - 1e-12);
    }
  }
}

TEST(RandomPacking, NoOverlapsBeyondToleranceAndDense) {
  for (int mode = 0; mode < 4; ++mode) {
    Domain d{0, 60, -10, 40, (mode & 1) != 0, (mode & 2) != 0};
    RandomPackingParams rp;
    rp.radius_min = 0.5;
    rp.radius_max = 1.0;
    rp.seed = 2024 + mode;
    rp.area_fraction = 0.75;
    rp.overlap_tolerance = 1e-3;
    PackingStats st;
    const Packing p = random_packing(d, rp, {}, &st);
    ASSERT_GT(p.size(), 1000u);
    EXPECT_EQ(st.removed, 0u);
    EXPECT_LE(brute_max_overlap(d, p), 1e-3 * 0.5) << "mode " << mode;
    EXPECT_LE(st.max_overlap, 1e-3);
    EXPECT_GT(st.area_fraction, 0.72);  // target 0.75 less the discs refused at closed walls
    for (std::size_t k = 0; k < p.size(); ++k) {
      EXPECT_GE(p.r[k], 0.5);
      EXPECT_LE(p.r[k], 1.0);
      if (!d.periodic_x) {
        EXPECT_GE(p.x[k] - p.r[k], 0.0);
        EXPECT_LE(p.x[k] + p.r[k], 60.0);
      }
      if (!d.periodic_y) {
        EXPECT_GE(p.y[k] - p.r[k], -10.0);
        EXPECT_LE(p.y[k] + p.r[k], 40.0);
      }
      EXPECT_TRUE(p.x[k] >= d.xmin && p.x[k] <= d.xmax && p.y[k] >= d.ymin && p.y[k] <= d.ymax);
    }
  }
}

TEST(RandomPacking, ReproducibleBitForBitForASeed) {
  Domain d{0, 50, 0, 50, true, false};
  RandomPackingParams rp;
  rp.radius_min = 0.4;
  rp.radius_max = 1.2;
  rp.seed = 123456789;
  const Packing a = random_packing(d, rp);
  const Packing b = random_packing(d, rp);
  EXPECT_TRUE(same_bits(a.x, b.x));
  EXPECT_TRUE(same_bits(a.y, b.y));
  EXPECT_TRUE(same_bits(a.r, b.r));
  rp.seed = 123456790;
  const Packing c = random_packing(d, rp);
  EXPECT_FALSE(same_bits(a.x, c.x));
}

TEST(RandomPacking, GoldenValuesForSeed7) {
  // Recorded at -O0 and -O3 (x86-64, GCC 12); a change here changes every random scene.
  Rng g(42);
  EXPECT_EQ(g.next(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(g.next(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(g.next(), 0xae17533239e499a1ULL);
  Domain d{0, 20, 0, 20, true, true};
  RandomPackingParams rp;
  rp.radius_min = 0.5;
  rp.radius_max = 1.0;
  rp.seed = 7;
  const Packing p = random_packing(d, rp);
  ASSERT_EQ(p.size(), 153u);
  EXPECT_EQ(p.x[0], 1.2742037990897443);
  EXPECT_EQ(p.y[5], 0.083115356961240047);
  EXPECT_EQ(p.r[152], 0.65213163937218144);
}

TEST(RandomPacking, AvoidsLandAndExistingElements) {
  Domain d{0, 40, 0, 40, true, true};
  const std::vector<Rect> land = {{0, 10, 0, 40}, {10, 40, 0, 5}};
  Packing coast;
  for (int k = 0; k < 8; ++k) coast.push(11.0, 6.0 + 4.0 * k, 1.0);
  Placement place;
  place.land = land;
  place.existing = &coast;
  const auto ocean = ocean_predicate(d, land);
  RandomPackingParams rp;
  rp.radius_min = 0.5;
  rp.radius_max = 0.9;
  rp.seed = 3;
  PackingStats st;
  const Packing p = random_packing(d, rp, place, &st);
  ASSERT_GT(p.size(), 300u);
  EXPECT_EQ(st.removed, 0u);  // discs pressed against land slide along it
  EXPECT_LT(st.iterations, 500);
  const double tol = rp.overlap_tolerance * rp.radius_min;
  EXPECT_LE(brute_max_overlap(d, p), tol);
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_TRUE(ocean(p.x[k], p.y[k]));
    EXPECT_GE(std::min(p.x[k] - 10, p.y[k] - 5), p.r[k]);  // whole disc off the land
    for (std::size_t c = 0; c < coast.size(); ++c) {
      EXPECT_GE(std::hypot(d.wrap_dx(p.x[k] - coast.x[c]), d.wrap_dy(p.y[k] - coast.y[c])),
                p.r[k] + coast.r[c] - tol);
    }
  }
}

TEST(RandomPacking, BadRadiiAreInputErrors) {
  Domain d{0, 10, 0, 10, false, false};
  RandomPackingParams rp;
  rp.radius_min = 1.0;
  rp.radius_max = 0.5;
  EXPECT_THROW(random_packing(d, rp), InputError);
  EXPECT_THROW(hexagonal_packing(d, {-1.0}), InputError);
}

TEST(Elements, FromHexagonalPackingCarryCellAreas) {
  const double r = 100.0;
  Domain d{0, 40 * r, 0, 8 * std::sqrt(3.0) * r, true, true};
  const Packing p = hexagonal_packing(d, {r});
  const PowerDiagram pd = power_diagram(d, p.x, p.y, p.r);
  ElementStore store;
  const InitialElements res = add_elements(store, p, pd, {1.5, 0.2});
  ASSERT_EQ(store.size(), p.size());
  EXPECT_EQ(res.added, p.size());
  EXPECT_EQ(res.dropped, 0u);
  EXPECT_EQ(res.edges.size(), 3 * p.size());
  double area = 0;
  for (std::size_t k = 0; k < store.size(); ++k) {
    area += store.ice_area[k];
    EXPECT_NEAR(store.ice_volume[k], 1.5 * store.ice_area[k], 1e-12 * store.ice_volume[k]);
    EXPECT_NEAR(store.snow_volume[k], 0.2 * store.ice_area[k], 1e-12 * store.snow_volume[k]);
    EXPECT_NEAR(store.eta[k], M_PI / (2 * std::sqrt(3.0)), 1e-12);  // pi r^2 / (2 sqrt3 r^2)
    EXPECT_EQ(store.kind[k], static_cast<std::uint8_t>(ElementKind::Mobile));
  }
  EXPECT_NEAR(area, d.area(), 1e-10 * d.area());
  for (const BondEdge& e : res.edges) EXPECT_NEAR(e.length, 2 * r / std::sqrt(3.0), 1e-10 * r);
}

TEST(Elements, BuiltFromConfigFillOceanExactly) {
  Schema schema;
  declare_packing_config(schema);
  const Config cfg = Config::from_yaml(schema,
                                       "packing:\n  kind: random\n  radius_min: 0.6 km\n"
                                       "  radius_max: 1 km\n  seed: 11\nice:\n  thickness: 2\n",
                                       "<test>");
  Domain d{0, 60e3, 0, 40e3, false, true};
  const std::vector<Rect> land = {{0, 5e3, 0, 40e3}, {5e3, 20e3, 30e3, 40e3}};
  ElementStore store;
  // One fixed coast element already in the store: an obstacle for placement.
  ElementInit coast;
  coast.x = 5.5e3;
  coast.y = 20e3;
  coast.radius = 1e3;
  coast.ice_area = M_PI * 1e6;
  coast.ice_volume = coast.ice_area;
  coast.kind = ElementKind::Fixed;
  store.add(coast);
  const InitialElements res = build_initial_elements(cfg, d, land, store);
  EXPECT_EQ(res.first, 1u);
  EXPECT_GT(res.added, 500u);
  EXPECT_EQ(store.size(), 1 + res.added);
  EXPECT_LE(res.packing.max_overlap, 1e-3);
  double a = 0, v = 0;
  for (std::size_t k = 1; k < store.size(); ++k) {
    a += store.ice_area[k];
    v += store.ice_volume[k];
    EXPECT_GE(std::hypot(store.x[k] - coast.x, store.y[k] - coast.y),
              store.radius[k] + coast.radius - 1e-3 * 600);
  }
  // The new elements tile the ocean (domain minus land); the fixed element only kept
  // discs off its footprint.
  const double ocean = d.area() - 5e3 * 40e3 - 15e3 * 10e3;
  EXPECT_NEAR(a, ocean, 1e-10 * ocean);
  EXPECT_NEAR(v, 2 * a, 1e-12 * v);
  for (const BondEdge& e : res.edges) {
    EXPECT_GE(e.i, 1u);
    EXPECT_LT(e.i, e.j);
    EXPECT_GT(e.length, 0.0);
  }
}

TEST(Elements, GapPairsOfAHexagonalLatticeAreItsSixNeighbours) {
  const double r = 2.0;
  Domain d{0, 20 * 2 * r, 0, 6 * std::sqrt(3.0) * r, true, true};
  const Packing p = hexagonal_packing(d, {r});
  const PowerDiagram pd = power_diagram(d, p.x, p.y, p.r);
  ElementStore store;
  const InitialElements res = add_elements(store, p, pd, {});
  const std::vector<BondEdge> pairs = gap_pairs(d, store, 0, 1e-6 * r);
  ASSERT_EQ(pairs.size(), res.edges.size());  // touching pairs = power-diagram neighbours
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    EXPECT_EQ(pairs[k].i, res.edges[k].i);
    EXPECT_EQ(pairs[k].j, res.edges[k].j);
    EXPECT_EQ(pairs[k].length, 2 * r);
  }
  EXPECT_EQ(gap_pairs(d, store, 0, 0.5 * r).size(), 3 * p.size());  // next shell at 2 sqrt3 r
  EXPECT_EQ(gap_pairs(d, store, 0, 1.5 * r).size(), 6 * p.size());
}

TEST(RandomPacking, FillsARoundBasinWithAnIslandWithoutRemovals) {
  // The default scene's land: a basin of radius 470 km with an island, on 20 km cells.
  std::vector<double> xe(51), ye(51);
  for (int i = 0; i <= 50; ++i) xe[i] = ye[i] = i * 20e3;
  std::vector<std::uint8_t> mask(2500);
  for (int j = 0; j < 50; ++j) {
    for (int i = 0; i < 50; ++i) {
      const double x = (i + 0.5) * 20e3 - 500e3, y = (j + 0.5) * 20e3 - 500e3;
      mask[j * 50 + i] = std::hypot(x, y) < 470e3 && std::hypot(x - 140e3, y - 60e3) > 70e3;
    }
  }
  const std::vector<Rect> land = land_rects_from_mask(xe, ye, mask);
  Domain d{0, 1000e3, 0, 1000e3, false, false};
  Placement place;
  place.land = land;
  RandomPackingParams rp;
  rp.radius_min = 5e3;
  rp.radius_max = 10e3;
  PackingStats st;
  const Packing p = random_packing(d, rp, place, &st);
  EXPECT_EQ(st.removed, 0u);
  EXPECT_LT(st.iterations, 500);
  EXPECT_LE(brute_max_overlap(d, p), rp.overlap_tolerance * rp.radius_min);
  const double ocean = d.area() - land_area(d, land);
  double disc_area = 0;
  for (double r : p.r) disc_area += M_PI * r * r;
  EXPECT_GT(disc_area / ocean, 0.6);  // target 0.7 of the ocean less the discs refused at
                                      // the coast
  const PowerDiagram pd = power_diagram(d, p.x, p.y, p.r, land);
  double a = 0;
  for (double v : pd.ocean_area) a += v;
  EXPECT_NEAR(a, ocean, 1e-10 * ocean);
}
