// G1 (VERIFICATION.md): exact disc/cell overlaps against dense sampling (1e-3), area, volume
// and momentum conserved to 1e-12, concentration in [0, 1], elements straddling land and the
// grid edges; plus the transpose (flux) weights, land-aware sampling and coast elements.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <span>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "remap/coast_elements.hpp"
#include "remap/remap.hpp"
#include "remap/simip_fields.hpp"

using namespace floes;
using constants::kPi;

namespace {

// Midpoint-rule area of disc ∩ rectangle with n x n samples over the rectangle ∩ bounding box.
double sampled_overlap(double cx, double cy, double r, double x0, double x1, double y0, double y1,
                       int n) {
  const double a0 = std::max(x0, cx - r), a1 = std::min(x1, cx + r);
  const double b0 = std::max(y0, cy - r), b1 = std::min(y1, cy + r);
  if (a0 >= a1 || b0 >= b1) return 0.0;
  const double hx = (a1 - a0) / n, hy = (b1 - b0) / n;
  long inside = 0;
  for (int j = 0; j < n; ++j) {
    const double y = b0 + (j + 0.5) * hy - cy;
    for (int i = 0; i < n; ++i) {
      const double x = a0 + (i + 0.5) * hx - cx;
      inside += (x * x + y * y <= r * r);
    }
  }
  return inside * hx * hy;
}

// 40 x 30 cells of 10 km; a basin with an island; elements of 3..14 km radius.
Grid test_grid() {
  Grid g = Grid::uniform(40, 30, 0.0, 0.0, 10e3, 10e3);
  BasinIslandParams b;
  b.centre_x = 200e3;
  b.centre_y = 150e3;
  b.basin_radius = 1e9;  // the basin is the whole grid: its edges are the domain edges
  b.island_x = 200e3;
  b.island_y = 150e3;
  b.island_radius = 60e3;
  g.set_mask(make_basin_island_mask(g, b));
  // A land peninsula along the left edge, rows 10..14.
  auto m = g.mask();
  for (int j = 10; j < 15; ++j)
    for (int i = 0; i < 8; ++i) m[g.index(i, j)] = 0;
  g.set_mask(m);
  return g;
}

ElementStore random_elements(const Grid& g, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(-5e3, 405e3), uy(-5e3, 305e3), ur(3e3, 14e3),
      uh(0.2, 3.0), uv(-0.5, 0.5);
  ElementStore st;
  while (static_cast<int>(st.size()) < n) {
    ElementInit e;
    e.x = ux(rng);
    e.y = uy(rng);
    e.radius = ur(rng);
    // Keep centres over ocean (elements over land are handled by the coast, not the remap).
    const int i = g.find_i(e.x), j = g.find_j(e.y);
    if (i < 0 || j < 0 || i >= g.nx() || j >= g.ny() || !g.is_ocean(i, j)) continue;
    e.ice_area = 0.9 * kPi * e.radius * e.radius;
    e.ice_volume = e.ice_area * uh(rng);
    e.snow_volume = 0.1 * e.ice_volume;
    e.vx = uv(rng);
    e.vy = uv(rng);
    st.add(e);
  }
  return st;
}

double sum(std::span<const double> v) {
  double s = 0;
  for (double x : v) s += x;
  return s;
}

}  // namespace

TEST(Overlap, ExactSpecialCases) {
  const double r = 3.0;
  EXPECT_NEAR(disc_rect_overlap(1, 2, r, -10, 10, -10, 10), kPi * r * r, 1e-12);
  EXPECT_NEAR(disc_rect_overlap(1, 2, r, 1, 10, 2, 10), kPi * r * r / 4, 1e-12);  // quadrant
  EXPECT_NEAR(disc_rect_overlap(1, 2, r, -10, 1, -10, 10), kPi * r * r / 2, 1e-12);
  EXPECT_NEAR(disc_rect_overlap(1, 2, r, 0.5, 1.5, 1.5, 2.5), 1.0, 1e-12);  // inside
  EXPECT_EQ(disc_rect_overlap(1, 2, r, 5, 6, 2, 3), 0.0);                   // outside
  // Circular segment beyond x = d: r^2 acos(d/r) - d sqrt(r^2 - d^2).
  const double d = 1.2;
  EXPECT_NEAR(disc_rect_overlap(0, 0, r, d, 10, -10, 10),
              r * r * std::acos(d / r) - d * std::sqrt(r * r - d * d), 1e-12);
  // Corner region beyond x = 1, y = 1.5 (four such pieces and the strips tile the disc).
  const double parts =
      disc_rect_overlap(0, 0, r, -5, 1, -5, 1.5) + disc_rect_overlap(0, 0, r, 1, 5, -5, 1.5) +
      disc_rect_overlap(0, 0, r, -5, 1, 1.5, 5) + disc_rect_overlap(0, 0, r, 1, 5, 1.5, 5);
  EXPECT_NEAR(parts, kPi * r * r, 1e-12);
}

TEST(Overlap, MatchesDenseSampling) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0), w(0.05, 1.5);
  double worst = 0;
  for (int k = 0; k < 60; ++k) {
    const double r = 0.3 + 0.7 * std::abs(u(rng));
    const double x0 = u(rng), y0 = u(rng);
    const double x1 = x0 + w(rng), y1 = y0 + w(rng);
    const double exact = disc_rect_overlap(0.1, -0.2, r, x0, x1, y0, y1);
    const double sampled = sampled_overlap(0.1, -0.2, r, x0, x1, y0, y1, 1500);
    const double err = std::abs(exact - sampled) / (kPi * r * r);
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-3) << "case " << k;
  }
  std::printf("G1 overlap: worst |exact - sampled| / (pi r^2) over 60 cases = %.2e\n", worst);
}

TEST(RemapG1, ConservationAndBounds) {
  const Grid g = test_grid();
  ElementStore st = random_elements(g, 800, 5);
  RemapWeights w;
  w.build(g, st);
  ASSERT_TRUE(w.unmapped_ids().empty());
  // Each mapped element's weights sum to 1 and sit on ocean cells only.
  std::vector<double> colsum(st.size(), 0.0);
  for (int k = 0; k < w.matrix().outerSize(); ++k)
    for (RemapWeights::Matrix::InnerIterator it(w.matrix(), k); it; ++it) {
      EXPECT_TRUE(g.is_ocean(static_cast<std::size_t>(it.row())));
      EXPECT_GT(it.value(), 0.0);
      colsum[w.column_element(static_cast<std::size_t>(it.col()))] += it.value();
    }
  int straddling_land = 0, straddling_edge = 0;
  for (std::size_t e = 0; e < st.size(); ++e) {
    EXPECT_NEAR(colsum[e], 1.0, 1e-14);
    const double x = st.x[e], y = st.y[e], r = st.radius[e];
    if (x - r < 0 || x + r > 400e3 || y - r < 0 || y + r > 300e3) ++straddling_edge;
    const int i0 = std::max(g.find_i(x - r), 0), i1 = std::min(g.find_i(x + r), g.nx() - 1);
    const int j0 = std::max(g.find_j(y - r), 0), j1 = std::min(g.find_j(y + r), g.ny() - 1);
    bool land = false;
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        land = land ||
               (!g.is_ocean(i, j) && disc_rect_overlap(x, y, r, g.x_edges()[i], g.x_edges()[i + 1],
                                                       g.y_edges()[j], g.y_edges()[j + 1]) > 0);
    straddling_land += land;
  }
  EXPECT_GT(straddling_land, 20);
  EXPECT_GT(straddling_edge, 10);

  const GridIceState s = remap_ice_state(g, st, w);
  double mx = 0, my = 0;
  for (std::size_t e = 0; e < st.size(); ++e) {
    mx += st.mass[e] * st.vx[e];
    my += st.mass[e] * st.vy[e];
  }
  const double pscale = sum(st.mass) * 0.5;
  std::printf("G1 conservation (800 elements): area %.1e, volume %.1e, momentum x %.1e\n",
              std::abs(sum(s.ice_area) / sum(st.ice_area) - 1.0),
              std::abs(sum(s.ice_volume) / sum(st.ice_volume) - 1.0),
              std::abs(sum(s.momentum_x) - mx) / pscale);
  EXPECT_NEAR(sum(s.ice_area) / sum(st.ice_area), 1.0, 1e-12);
  EXPECT_NEAR(sum(s.ice_volume) / sum(st.ice_volume), 1.0, 1e-12);
  EXPECT_NEAR(sum(s.snow_volume) / sum(st.snow_volume), 1.0, 1e-12);
  EXPECT_NEAR(sum(s.mass) / sum(st.mass), 1.0, 1e-12);
  EXPECT_NEAR(sum(s.momentum_x), mx, 1e-12 * pscale);
  EXPECT_NEAR(sum(s.momentum_y), my, 1e-12 * pscale);
  // Random overlapping discs pile up: the cap at 100 % clips, and says how much.
  double capped = 0;
  for (std::size_t c = 0; c < g.size(); ++c) {
    EXPECT_GE(s.concentration[c], 0.0);
    EXPECT_LE(s.concentration[c], 1.0);
    if (!g.is_ocean(c)) {
      EXPECT_EQ(s.ice_area[c], 0.0);
    }
    capped += s.concentration[c] * g.cell_area(c);
  }
  EXPECT_GT(s.max_concentration, 1.0);
  EXPECT_NEAR((capped + s.clipped_area) / sum(st.ice_area), 1.0, 1e-12);
}

TEST(RemapG1, WeightsOfStraddlingElementsMatchSampling) {
  // Weights of elements over the coast and the grid edge against sampled ocean overlaps.
  const Grid g = test_grid();
  ElementStore st;
  const double pos[4][3] = {{75e3, 100e3, 12e3},    // over the peninsula's edge (y = 100 km)
                            {2e3, 50e3, 8e3},       // across the left grid edge
                            {398e3, 298e3, 9e3},    // across the top-right corner
                            {200e3, 208e3, 13e3}};  // on the island's north coast
  for (auto& p : pos) {
    ElementInit e;
    e.x = p[0];
    e.y = p[1];
    e.radius = p[2];
    e.ice_area = kPi * p[2] * p[2];
    e.ice_volume = e.ice_area;
    st.add(e);
  }
  RemapWeights w;
  w.build(g, st);
  for (std::size_t e = 0; e < st.size(); ++e) {
    const double x = st.x[e], y = st.y[e], r = st.radius[e];
    // Sampled ocean overlap of every cell, normalised.
    std::vector<double> a(g.size(), 0.0);
    double total = 0;
    for (int j = 0; j < g.ny(); ++j)
      for (int i = 0; i < g.nx(); ++i) {
        if (!g.is_ocean(i, j)) continue;
        const double v = sampled_overlap(x, y, r, g.x_edges()[i], g.x_edges()[i + 1],
                                         g.y_edges()[j], g.y_edges()[j + 1], 400);
        a[g.index(i, j)] = v;
        total += v;
      }
    EXPECT_LT(total, 0.97 * kPi * r * r) << "element " << e << " should straddle land or edge";
    for (std::size_t c = 0; c < g.size(); ++c)
      EXPECT_NEAR(w.weight(c, e), a[c] / total, 1e-3) << "element " << e << " cell " << c;
  }
}

TEST(RemapG1, UnmappedElements) {
  const Grid g = test_grid();
  ElementStore st;
  ElementInit e;
  e.x = 200e3;  // island centre
  e.y = 150e3;
  e.radius = 5e3;
  e.ice_area = 1e8;
  e.ice_volume = 1e8;
  e.id = 42;
  st.add(e);
  RemapWeights w;
  try {
    w.build(g, st);
    FAIL() << "expected an error";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("element id 42"), std::string::npos) << err.what();
  }
  RemapParams p;
  p.unmapped = UnmappedPolicy::Skip;
  w.build(g, st, p);
  ASSERT_EQ(w.unmapped_ids().size(), 1u);
  EXPECT_EQ(w.unmapped_ids()[0], 42);
  EXPECT_FALSE(w.is_mapped(0));
  // A NaN position is an instability, named, not silently dropped.
  ElementStore bad;
  e.x = std::nan("");
  bad.add(e);
  EXPECT_THROW(w.build(g, bad), InstabilityError);
  GridSampler sampler;
  EXPECT_THROW(sampler.build(g, bad), InstabilityError);
  e.x = 200e3;
  // Fixed elements are not ice on the grid.
  ElementStore fixed;
  e.kind = ElementKind::Fixed;
  e.id = -1;
  fixed.add(e);
  w.build(g, fixed);
  EXPECT_EQ(w.matrix().nonZeros(), 0);
}

TEST(RemapG1, TransposeWeightsConserveFluxes) {
  const Grid g = test_grid();
  ElementStore st = random_elements(g, 300, 9);
  RemapWeights w;
  w.build(g, st);
  const std::vector<double> a = w.to_grid(st.ice_area);
  std::vector<double> f(g.size()), Q(g.size());
  for (std::size_t c = 0; c < g.size(); ++c) {
    f[c] = 100.0 + 50.0 * std::sin(0.1 * static_cast<double>(c));  // W m-2 per ice area
    Q[c] = 1e9 * (1.0 + std::cos(0.3 * static_cast<double>(c)));   // J per cell
  }
  const std::vector<double> fe = w.to_elements_per_ice_area(f);
  double grid_total = 0, elem_total = 0;
  for (std::size_t c = 0; c < g.size(); ++c) grid_total += a[c] * f[c];
  for (std::size_t e = 0; e < st.size(); ++e) elem_total += st.ice_area[e] * fe[e];
  EXPECT_NEAR(elem_total / grid_total, 1.0, 1e-12);
  double left = 0;
  const std::vector<double> qe = w.distribute_extensive(Q, st.ice_area, &left);
  double with_ice = 0;
  for (std::size_t c = 0; c < g.size(); ++c) with_ice += a[c] > 0 ? Q[c] : 0.0;
  EXPECT_NEAR(sum(qe) / with_ice, 1.0, 1e-12);
  EXPECT_NEAR((with_ice + left) / sum(Q), 1.0, 1e-12);
}

TEST(RemapG1, OwnBlockValuesGiveTheFullFieldsBits) {
  // to_grid_own reads the own block only: the products a caller derives there give the bits
  // of to_grid on whole fields, and remap_ice_state's momenta those of m v on every element.
  const Grid g = test_grid();
  ElementStore st = random_elements(g, 300, 4);
  for (std::size_t e = 0; e < st.size(); ++e) {
    st.vx[e] = 0.1 * std::sin(0.7 * static_cast<double>(e));
    st.vy[e] = -0.2 * std::cos(0.3 * static_cast<double>(e));
  }
  RemapWeights w;
  w.build(g, st);
  std::vector<double> px(st.size()), py(st.size());
  for (std::size_t e = 0; e < st.size(); ++e) {
    px[e] = st.mass[e] * st.vx[e];
    py[e] = st.mass[e] * st.vy[e];
  }
  const auto full = w.to_grid({st.ice_area, px, py});
  const auto own = w.to_grid_own({st.ice_area.data() + w.own_begin(), px.data(), py.data()});
  ASSERT_EQ(own.size(), 3u);
  for (std::size_t f = 0; f < 3; ++f)
    for (std::size_t c = 0; c < g.size(); ++c)
      EXPECT_EQ(std::memcmp(&own[f][c], &full[f][c], sizeof(double)), 0) << f << " " << c;
  const GridIceState s = remap_ice_state(g, st, w);
  for (std::size_t c = 0; c < g.size(); ++c) {
    EXPECT_EQ(std::memcmp(&s.momentum_x[c], &full[1][c], sizeof(double)), 0) << c;
    EXPECT_EQ(std::memcmp(&s.momentum_y[c], &full[2][c], sizeof(double)), 0) << c;
  }
  // A store of another size than the weights' is refused, naming both counts.
  ElementStore more = random_elements(g, 301, 4);
  EXPECT_THROW(remap_ice_state(g, more, w), Error);
}

TEST(Sampler, BilinearAndLandAware) {
  Grid g = Grid::uniform(10, 8, 0, 0, 1e3, 1e3);
  std::vector<double> f(g.size());
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 10; ++i) f[g.index(i, j)] = 2.0 * g.xc(i) - 3.0 * g.yc(j) + 7.0;
  GridSampler s;
  const std::vector<double> x = {1234.0, 5000.0, 8499.0}, y = {2345.0, 4000.0, 6500.0};
  s.build(g, x, y);
  auto v = s.sample(f);
  for (std::size_t p = 0; p < x.size(); ++p) EXPECT_NEAR(v[p], 2 * x[p] - 3 * y[p] + 7, 1e-9);
  // Land cells drop out: give them NaN and the samples stay finite and inside the range of
  // the remaining ocean neighbours.
  auto m = g.mask();
  m[g.index(1, 1)] = 0;  // one of the four around (1234, 2345)
  g.set_mask(m);
  f[g.index(1, 1)] = std::nan("");
  s.build(g, x, y);
  v = s.sample(f);
  EXPECT_TRUE(std::isfinite(v[0]));
  const double lo = std::min({f[g.index(0, 1)], f[g.index(0, 2)], f[g.index(1, 2)]});
  const double hi = std::max({f[g.index(0, 1)], f[g.index(0, 2)], f[g.index(1, 2)]});
  EXPECT_GE(v[0], lo);
  EXPECT_LE(v[0], hi);
  // Outside the outer centres: clamped to the edge value.
  s.build(g, std::vector<double>{-200.0}, std::vector<double>{7900.0});
  EXPECT_NEAR(s.sample(f)[0], f[g.index(0, 7)], 1e-12);
}

TEST(CoastElements, AlongTheCoastOnly) {
  Grid g = Grid::uniform(30, 30, 0, 0, 10e3, 10e3);
  BasinIslandParams b;
  b.centre_x = b.centre_y = 150e3;
  b.basin_radius = 130e3;
  b.island_x = b.island_y = 150e3;
  b.island_radius = 40e3;
  g.set_mask(make_basin_island_mask(g, b));
  const double r = 2.5e3;
  const auto coast = make_coast_elements(g, r, 2);
  ASSERT_GT(coast.size(), 100u);
  for (const auto& e : coast) {
    EXPECT_EQ(e.kind, ElementKind::Fixed);
    EXPECT_DOUBLE_EQ(e.radius, r);
    const int i = g.find_i(e.x), j = g.find_j(e.y);
    ASSERT_TRUE(i >= 0 && i < g.nx() && j >= 0 && j < g.ny());
    EXPECT_FALSE(g.is_ocean(i, j));
  }
  // Every land cell with an ocean neighbour (4-connected) holds coast elements; land three
  // cells (30 km > 2 layers x 5 km) from any ocean holds none.
  std::vector<int> per_cell(g.size(), 0);
  for (const auto& e : coast) ++per_cell[g.index(g.find_i(e.x), g.find_j(e.y))];
  for (int j = 1; j < g.ny() - 1; ++j)
    for (int i = 1; i < g.nx() - 1; ++i) {
      if (g.is_ocean(i, j)) continue;
      const bool coastal = g.is_ocean(i - 1, j) || g.is_ocean(i + 1, j) || g.is_ocean(i, j - 1) ||
                           g.is_ocean(i, j + 1);
      if (coastal) {
        EXPECT_GT(per_cell[g.index(i, j)], 0) << i << "," << j;
      }
    }
  EXPECT_EQ(per_cell[g.index(0, 0)], 0);
}

TEST(SimipFields, SingleElementAndDivergence) {
  Grid g = Grid::uniform(5, 5, 0, 0, 10e3, 10e3);
  ElementStore st;
  ElementInit e;
  e.x = 25e3;  // centre of cell (2, 2), disc inside it
  e.y = 25e3;
  e.radius = 4e3;
  e.ice_area = 40e6;  // m2: 40 % of the cell
  e.ice_volume = 80e6;
  e.snow_volume = 8e6;
  e.vx = 0.3;
  e.vy = -0.1;
  st.add(e);
  RemapWeights w;
  w.build(g, st);
  SimipElementInputs in;
  in.tau_air_x = {0.2};
  in.mass_rates["sidmassgrowthbot"] = {2.0};  // kg s-1
  GriddedFields f = compute_simip_fields(g, st, w, 3600.0, 3600.0, &in);
  const std::size_t c = g.index(2, 2);
  EXPECT_NEAR(f.fields["siconc"][c], 40.0, 1e-12);
  EXPECT_NEAR(f.fields["sithick"][c], 2.0, 1e-12);
  EXPECT_NEAR(f.fields["sivol"][c], 0.8, 1e-12);
  EXPECT_NEAR(f.fields["simass"][c], 917.0 * 0.8, 1e-9);
  EXPECT_NEAR(f.fields["sisnthick"][c], 0.2, 1e-12);
  EXPECT_NEAR(f.fields["siu"][c], 0.3, 1e-12);
  EXPECT_NEAR(f.fields["sispeed"][c], std::hypot(0.3, 0.1), 1e-12);
  EXPECT_NEAR(f.fields["sistrxdtop"][c], 0.2, 1e-12);
  EXPECT_NEAR(f.fields["sitemptop"][c], 271.35, 1e-9);
  EXPECT_NEAR(f.fields["sidmassgrowthbot"][c], 2.0 / 100e6, 1e-20);
  EXPECT_TRUE(std::isnan(f.fields["sithick"][0]));
  EXPECT_EQ(f.fields["siconc"][0], 0.0);
  EXPECT_EQ(f.fields.count("sistryubot"), 0u);
  EXPECT_DOUBLE_EQ(f.scalars["floes_element_area"], 40e6);
  // Divergence of u = a x, v = b y is a + b at interior cells.
  std::vector<double> u(g.size()), v(g.size());
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) {
      u[g.index(i, j)] = 1e-6 * g.xc(i);
      v[g.index(i, j)] = 2e-6 * g.yc(j);
    }
  auto div = velocity_divergence(g, u, v);
  EXPECT_NEAR(div[g.index(2, 2)], 3e-6, 1e-15);
  EXPECT_NEAR(div[g.index(0, 4)], 3e-6, 1e-15);  // one-sided at the grid corner
}

TEST(RemapG1, PeriodicImages) {
  // A disc across the left edge of a grid periodic in x covers cells on both sides; with all
  // cells ocean its weights are the exact overlaps over pi r^2.
  const Grid g = Grid::uniform(10, 6, 0, 0, 10e3, 10e3);
  ElementStore st;
  ElementInit e;
  e.x = 3e3;
  e.y = 25e3;
  e.radius = 8e3;
  e.ice_area = kPi * 64e6;
  e.ice_volume = e.ice_area;
  st.add(e);
  RemapParams p;
  p.periodic_x = true;
  RemapWeights w;
  w.build(g, st, p);
  const double disc = kPi * 64e6;
  // Image at x = 103 km overlaps the last column [90, 100] km.
  const double right = disc_rect_overlap(103e3, 25e3, 8e3, 90e3, 100e3, 20e3, 30e3);
  EXPECT_GT(right, 0.0);
  EXPECT_NEAR(w.weight(g.index(9, 2), 0), right / disc, 1e-14);
  EXPECT_NEAR(w.weight(g.index(0, 2), 0),
              disc_rect_overlap(3e3, 25e3, 8e3, 0, 10e3, 20e3, 30e3) / disc, 1e-14);
  double colsum = 0;
  for (RemapWeights::Matrix::InnerIterator it(w.matrix(), 0); it; ++it) colsum += it.value();
  EXPECT_NEAR(colsum, 1.0, 1e-14);
  // Without periodicity the part beyond the edge is renormalised onto the inside cells.
  w.build(g, st);
  EXPECT_EQ(w.weight(g.index(9, 2), 0), 0.0);
  // Periodic sampling wraps between the last and the first centre.
  std::vector<double> f(g.size());
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 10; ++i) f[g.index(i, j)] = (i == 0) ? 1.0 : (i == 9 ? 3.0 : 0.0);
  GridSampler s;
  s.build(g, std::vector<double>{0.0, 99e3}, std::vector<double>{25e3, 25e3}, true, false);
  const auto v = s.sample(f);
  EXPECT_NEAR(v[0], 2.0, 1e-12);                // halfway between x = -5 km (3) and 5 km (1)
  EXPECT_NEAR(v[1], 0.6 * 3 + 0.4 * 1, 1e-12);  // 4 km right of the last centre at 95 km
}

TEST(RemapG1, GridSumsDoNotDependOnStoreOrder) {
  const Grid g = test_grid();
  ElementStore st = random_elements(g, 500, 21);
  RemapWeights w;
  w.build(g, st);
  const GridIceState a = remap_ice_state(g, st, w);
  std::vector<std::size_t> perm(st.size());
  for (std::size_t k = 0; k < perm.size(); ++k) perm[k] = perm.size() - 1 - k;
  std::mt19937 rng(4);
  std::shuffle(perm.begin(), perm.end(), rng);
  st.reorder(perm);
  w.build(g, st);
  const GridIceState b = remap_ice_state(g, st, w);
  for (std::size_t c = 0; c < g.size(); ++c) {  // bit-for-bit
    EXPECT_EQ(a.ice_area[c], b.ice_area[c]);
    EXPECT_EQ(a.momentum_x[c], b.momentum_x[c]);
  }
  EXPECT_EQ(a.element_ice_area, b.element_ice_area);
}
