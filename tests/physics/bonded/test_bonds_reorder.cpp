// Bonds survive neighbor rebuilds with element reordering (ARCHITECTURE "Data"): a vibrating
// periodic bonded lattice run with the NeighborList (Morton reordering and position wrapping
// at every build) follows the same trajectory, element by element (matched by global id), as
// the same lattice run in a fixed order, to round-off. (Fracture is chaotic: round-off from
// the different summation order would change which bond breaks first, so the lattice stays
// elastic here.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>

#include "bonds/hopkins_contact.hpp"
#include "bonds/lattice.hpp"
#include "neighbors/neighbor_list.hpp"
#include "test_scene.hpp"

using namespace floes;

namespace {
struct LatticeRun {
  ElementStore e;
  HexLattice lat;
  std::unique_ptr<HopkinsContact> c;
  LatticeRun() {
    HexLatticeSpec s;
    s.nx = 16;
    s.ny = 16;
    s.spacing = 100.0;
    s.periodic_x = s.periodic_y = true;
    lat = make_hex_lattice(e, s);
    HopkinsParams p;
    p.E = 1e9;
    p.nu = 0.3;
    c = std::make_unique<HopkinsContact>(p);
    c->bonds().create_from_edges(e, lat.domain, lat.edges);
    std::mt19937_64 rng(11);
    std::normal_distribution<double> g(0.0, 1.0);
    for (std::size_t k = 0; k < e.size(); ++k) {
      e.vx[k] = 0.05 * g(rng);
      e.vy[k] = 0.05 * g(rng);
      e.omega[k] = 1e-4 * g(rng);
    }
  }
};
}  // namespace

TEST(BondsReorder, TrajectoryIndependentOfElementOrder) {
  LatticeRun a, b;
  double mmin = 1e300;
  for (double m : a.e.mass) mmin = std::min(mmin, m);
  const double dt = 0.1 * std::sqrt(mmin / a.c->max_stiffness(a.e));
  const long n_steps = 3000;
  // A: fixed order, pair list rebuilt by brute force every 50 steps
  scene::Stepper sa{a.e, *a.c, a.lat.domain, dt, 20.0, 50, {}, {}, {}, 0};
  sa.init();
  for (long k = 0; k < n_steps; ++k) sa.step();
  // B: NeighborList with Morton reordering, rebuilt every 50 steps
  NeighborList nl(NeighborParams{20.0, true});
  scene::Stepper sb{b.e, *b.c, b.lat.domain, dt, 20.0, 0, {}, {}, {}, 0};
  auto rebuild = [&]() {
    nl.build(b.e, b.lat.domain);
    sb.pairs = nl.pairs();
    b.c->on_rebuild(b.e, sb.pairs);
  };
  rebuild();
  sb.forces();
  for (long k = 1; k <= n_steps; ++k) {
    sb.kick(0.5 * dt);
    for (std::size_t q = 0; q < b.e.size(); ++q) {
      b.e.x[q] += dt * b.e.vx[q];
      b.e.y[q] += dt * b.e.vy[q];
      b.e.theta[q] += dt * b.e.omega[q];
    }
    if (k % 50 == 0) rebuild();
    sb.forces();
    sb.kick(0.5 * dt);
    b.c->after_substep(b.e, sb.pairs, b.lat.domain, dt);
  }
  EXPECT_GT(nl.builds(), 10u);
  EXPECT_EQ(b.c->bonds().count_intact(), b.c->bonds().size());
  std::unordered_map<std::int64_t, std::size_t> where;
  for (std::size_t q = 0; q < b.e.size(); ++q) where[b.e.id[q]] = q;
  bool reordered = false;
  double worst = 0;
  for (std::size_t q = 0; q < a.e.size(); ++q) {
    const std::size_t r = where.at(a.e.id[q]);
    reordered |= r != q;
    const double dx = a.lat.domain.wrap_dx(a.e.x[q] - b.e.x[r]);
    const double dy = a.lat.domain.wrap_dy(a.e.y[q] - b.e.y[r]);
    worst = std::max({worst, std::abs(dx), std::abs(dy), std::abs(a.e.vx[q] - b.e.vx[r])});
  }
  std::printf("max position/velocity difference %.3e (spacing 100 m), %zu builds\n", worst,
              nl.builds());
  EXPECT_TRUE(reordered);
  EXPECT_LT(worst, 1e-8);
}
