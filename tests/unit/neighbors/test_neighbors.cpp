// Neighbor search: the Verlet list equals the brute-force pair set on random polydisperse
// packings (periodic and not, with moving elements across rebuilds and reordering), the
// rebuild test is exact, and pair history follows the id pair through rebuild + reorder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <numeric>
#include <set>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "neighbors/neighbor_list.hpp"
#include "neighbors/pair_history.hpp"

namespace floes {
namespace {

using IdPairs = std::vector<std::pair<std::int64_t, std::int64_t>>;

ElementStore random_packing(std::size_t n, const Domain& d, double rmin, double rmax,
                            unsigned seed, double fixed_fraction = 0.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(d.xmin, d.xmax), uy(d.ymin, d.ymax),
      ur(rmin, rmax), u01(0, 1);
  ElementStore e;
  for (std::size_t k = 0; k < n; ++k) {
    ElementInit in;
    in.x = ux(rng);
    in.y = uy(rng);
    in.radius = ur(rng);
    in.ice_area = constants::kPi * in.radius * in.radius;
    in.ice_volume = in.ice_area;
    in.kind = u01(rng) < fixed_fraction ? ElementKind::Fixed : ElementKind::Mobile;
    e.add(in);
  }
  return e;
}

// The list's pairs as sorted id pairs, checking layout invariants on the way.
IdPairs listed_pairs(const ElementStore& e, const PairList& p, const Domain& d, double skin) {
  IdPairs out;
  EXPECT_EQ(p.has_shifts(), d.periodic_x || d.periodic_y);
  EXPECT_LE(p.shifted_begin, p.size());
  if (!p.has_shifts()) {
    EXPECT_EQ(p.shifted_begin, p.size());
  }
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::uint32_t i = p.i[k], j = p.j[k];
    EXPECT_LT(i, j);                                    // i < j (local index)
    if (k > 0 && k != p.shifted_begin) {
      // each part sorted by (i, j)
      EXPECT_TRUE(p.i[k - 1] < i || (p.i[k - 1] == i && p.j[k - 1] < j)) << "pair " << k;
    }
    EXPECT_FALSE(e.is_fixed(i) && e.is_fixed(j));
    const double sx = p.has_shifts() ? p.shift_x[k] : 0.0;
    const double sy = p.has_shifts() ? p.shift_y[k] : 0.0;
    EXPECT_EQ(k >= p.shifted_begin, sx != 0.0 || sy != 0.0);  // the two parts of the list
    const double dx = e.x[j] + sx - e.x[i], dy = e.y[j] + sy - e.y[i];
    const double cut = e.radius[i] + e.radius[j] + skin;
    EXPECT_LT(dx * dx + dy * dy, cut * cut);            // the shift gives the listed image
    out.emplace_back(std::min(e.id[i], e.id[j]), std::max(e.id[i], e.id[j]));
  }
  std::sort(out.begin(), out.end());
  EXPECT_TRUE(std::adjacent_find(out.begin(), out.end()) == out.end()) << "duplicate pair";
  return out;
}

struct Case {
  bool px, py;
  double fixed_fraction;
};

class NeighborCases : public ::testing::TestWithParam<Case> {};

TEST_P(NeighborCases, EqualsBruteForceAtBuild) {
  const Case c = GetParam();
  Domain d{0, 48, -10, 30, c.px, c.py};
  ElementStore e = random_packing(1500, d, 0.3, 1.2, 7, c.fixed_fraction);
  const double skin = 0.25;
  NeighborList nl({skin, true});
  const std::vector<std::int64_t> ids_before = e.id;
  const auto perm = nl.build(e, d);
  // The permutation was applied to the store: new k is old perm[k].
  for (std::size_t k = 0; k < e.size(); ++k) EXPECT_EQ(e.id[k], ids_before[perm[k]]);
  const IdPairs brute = brute_force_pairs(e, d, skin);
  EXPECT_GT(brute.size(), 1000u);
  EXPECT_EQ(listed_pairs(e, nl.pairs(), d, skin), brute);
  // The pair arrays start on a cache line (core/aligned_vector.hpp), as the kernels assume
  // for their speed.
  for (const void* a : {static_cast<const void*>(nl.pairs().i.data()),
                        static_cast<const void*>(nl.pairs().j.data()),
                        static_cast<const void*>(nl.pairs().shift_x.data())}) {
    if (a) {
      EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a) % kCacheLine, 0u);
    }
  }
}

TEST_P(NeighborCases, StaysCompleteAcrossRebuildsWithMotion) {
  const Case c = GetParam();
  Domain d{-5, 35, 0, 25, c.px, c.py};
  ElementStore e = random_packing(900, d, 0.2, 0.9, 11, c.fixed_fraction);
  const double skin = 0.3;
  NeighborList nl({skin, true});
  nl.build(e, d);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  // Per-element constant velocities (m/step) plus jitter; fixed elements stay put.
  std::map<std::int64_t, std::pair<double, double>> vel;
  for (std::size_t k = 0; k < e.size(); ++k) vel[e.id[k]] = {0.01 * g(rng), 0.01 * g(rng)};
  std::map<std::int64_t, std::pair<double, double>> at_build;
  auto remember = [&] {
    at_build.clear();
    for (std::size_t k = 0; k < e.size(); ++k) at_build[e.id[k]] = {e.x[k], e.y[k]};
  };
  remember();
  std::size_t rebuilds = 0;
  for (int step = 0; step < 300; ++step) {
    for (std::size_t k = 0; k < e.size(); ++k) {
      if (e.is_fixed(k)) continue;
      e.x[k] += vel[e.id[k]].first + 0.002 * g(rng);
      e.y[k] += vel[e.id[k]].second + 0.002 * g(rng);
      // No wrapping between builds (as in the model loop): NeighborList::build wraps.
    }
    // needs_rebuild is exactly "some element moved more than skin/2 since the build".
    double worst = 0;
    for (std::size_t k = 0; k < e.size(); ++k) {
      const auto [x0, y0] = at_build[e.id[k]];
      const double dx = d.wrap_dx(e.x[k] - x0), dy = d.wrap_dy(e.y[k] - y0);
      worst = std::max(worst, std::hypot(dx, dy));
    }
    ASSERT_EQ(nl.needs_rebuild(e, d), worst > 0.5 * skin) << "step " << step;
    if (nl.needs_rebuild(e, d)) {
      nl.build(e, d);
      ++rebuilds;
      remember();
      ASSERT_EQ(listed_pairs(e, nl.pairs(), d, skin), brute_force_pairs(e, d, skin));
    } else {
      // Between builds, every pair within contact range (skin 0) is listed, and each listed
      // pair's stored image shift still gives the nearest image.
      const IdPairs listed = listed_pairs(e, nl.pairs(), d, 1e9);
      const PairList& p = nl.pairs();
      for (std::size_t k = 0; k < p.size(); ++k) {
        const double raw_x = e.x[p.j[k]] - e.x[p.i[k]], raw_y = e.y[p.j[k]] - e.y[p.i[k]];
        const double sx = p.has_shifts() ? p.shift_x[k] : 0.0;
        const double sy = p.has_shifts() ? p.shift_y[k] : 0.0;
        ASSERT_NEAR(raw_x + sx, d.wrap_dx(raw_x), 1e-9) << "stale x shift at step " << step;
        ASSERT_NEAR(raw_y + sy, d.wrap_dy(raw_y), 1e-9) << "stale y shift at step " << step;
      }
      for (const auto& pr : brute_force_pairs(e, d, 0.0)) {
        ASSERT_TRUE(std::binary_search(listed.begin(), listed.end(), pr))
            << "missing pair " << pr.first << "," << pr.second << " at step " << step;
      }
    }
  }
  EXPECT_GT(rebuilds, 5u);
}

INSTANTIATE_TEST_SUITE_P(Boundaries, NeighborCases,
                         ::testing::Values(Case{false, false, 0.0}, Case{true, true, 0.0},
                                           Case{true, false, 0.0}, Case{false, true, 0.1},
                                           Case{true, true, 0.2}));

TEST(NeighborList, BoundedCheckAgreesWithExactCheck) {
  Domain d{0, 30, 0, 30, true, true};
  ElementStore e = random_packing(500, d, 0.3, 0.6, 5);
  const double skin = 0.2;
  NeighborList nl({skin, true});
  nl.build(e, d);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int step = 0; step < 200; ++step) {
    double vmax = 0;
    for (std::size_t k = 0; k < e.size(); ++k) {
      const double vx = 0.002 + 0.003 * u(rng), vy = 0.003 * u(rng);
      vmax = std::max(vmax, std::hypot(vx, vy));
      e.x[k] += vx;
      e.y[k] += vy;
      d.wrap_position(e.x[k], e.y[k]);
    }
    const bool exact = nl.needs_rebuild(e, d);
    ASSERT_EQ(nl.needs_rebuild(e, d, vmax), exact) << "step " << step;
    if (exact) nl.build(e, d);
  }
  EXPECT_GT(nl.builds(), 2u);
}

TEST(NeighborList, FewCellsPeriodic) {
  // Periodic lengths of 2-3 cells: each pair once, at its nearest image.
  Domain d{0, 6.5, 0, 9.0, true, true};
  ElementStore e = random_packing(60, d, 0.5, 0.7, 21);
  NeighborList nl({0.1, true});
  nl.build(e, d);
  EXPECT_EQ(listed_pairs(e, nl.pairs(), d, 0.1), brute_force_pairs(e, d, 0.1));
}

TEST(NeighborList, RejectsPeriodShorterThanTwoCutoffs) {
  Domain d{0, 2.0, 0, 50.0, true, false};
  ElementStore e = random_packing(10, d, 0.4, 0.5, 1);
  NeighborList nl({0.1, true});
  EXPECT_THROW(nl.build(e, d), ConfigError);
  EXPECT_THROW(NeighborList({0.0, true}), ConfigError);
}

TEST(NeighborList, NoReorderKeepsOrder) {
  Domain d{0, 20, 0, 20, false, false};
  ElementStore e = random_packing(200, d, 0.3, 0.8, 2);
  const auto ids = e.id;
  NeighborList nl({0.2, false});
  nl.build(e, d);
  EXPECT_EQ(e.id, ids);
  EXPECT_EQ(listed_pairs(e, nl.pairs(), d, 0.2), brute_force_pairs(e, d, 0.2));
}

class PairHistoryIds : public ::testing::TestWithParam<std::int64_t> {};

TEST_P(PairHistoryIds, SurvivesRebuildAndReorder) {
  // Ids k * spacing: spacing 1 takes the linear (counting) sort of the keys, a large spacing
  // the comparison sort; both must match the pairs the same way.
  Domain d{0, 40, 0, 40, true, true};
  ElementStore e = random_packing(1200, d, 0.3, 0.9, 17);
  for (std::int64_t& id : e.id) id *= GetParam();
  const double skin = 0.3;
  NeighborList nl({skin, true});
  nl.build(e, d);
  PairHistory h;
  h.reset(e, nl.pairs());
  // A value that is a function of the id pair only.
  auto value = [](std::int64_t lo, std::int64_t hi) { return 1.0 + lo * 7919.0 + hi * 0.5; };
  auto fill = [&](AlignedVector<double>& a, AlignedVector<double>& b) {
    const PairList& p = nl.pairs();
    a.resize(p.size());
    b.resize(p.size());
    for (std::size_t k = 0; k < p.size(); ++k) {
      const std::int64_t id_i = e.id[p.i[k]], id_j = e.id[p.j[k]];
      a[k] = value(std::min(id_i, id_j), std::max(id_i, id_j));
      b[k] = id_i < id_j ? a[k] : -a[k];  // odd under i <-> j, like a spring vector
    }
  };
  AlignedVector<double> a, b;
  fill(a, b);
  std::set<std::pair<std::int64_t, std::int64_t>> before;
  for (std::size_t k = 0; k < nl.pairs().size(); ++k) {
    const std::int64_t id_i = e.id[nl.pairs().i[k]], id_j = e.id[nl.pairs().j[k]];
    before.emplace(std::min(id_i, id_j), std::max(id_i, id_j));
  }
  // Shuffle the store, move everything, rebuild (which reorders again) and remap.
  std::vector<std::size_t> perm(e.size());
  std::iota(perm.begin(), perm.end(), std::size_t{0});
  std::shuffle(perm.begin(), perm.end(), std::mt19937_64(4));
  e.reorder(perm);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  for (std::size_t k = 0; k < e.size(); ++k) {
    e.x[k] += u(rng);
    e.y[k] += u(rng);
    d.wrap_position(e.x[k], e.y[k]);
  }
  nl.build(e, d);
  h.remap(e, nl.pairs(), {&a}, {&b});
  const PairList& p = nl.pairs();
  ASSERT_EQ(a.size(), p.size());
  std::size_t carried = 0, fresh = 0, flips = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::int64_t id_i = e.id[p.i[k]], id_j = e.id[p.j[k]];
    const std::int64_t lo = std::min(id_i, id_j), hi = std::max(id_i, id_j);
    if (before.count({lo, hi})) {
      ASSERT_EQ(a[k], value(lo, hi));
      ASSERT_EQ(b[k], id_i < id_j ? value(lo, hi) : -value(lo, hi));
      ++carried;
      flips += id_i > id_j;
    } else {
      ASSERT_EQ(a[k], 0.0);
      ASSERT_EQ(b[k], 0.0);
      ++fresh;
    }
  }
  EXPECT_EQ(carried, h.carried());
  EXPECT_GT(carried, 100u);
  EXPECT_GT(fresh, 100u);
  EXPECT_GT(flips, 50u);  // reordering flipped the orientation of many carried pairs
}

INSTANTIATE_TEST_SUITE_P(Spacing, PairHistoryIds, ::testing::Values(1, 1000003));

}  // namespace
}  // namespace floes
