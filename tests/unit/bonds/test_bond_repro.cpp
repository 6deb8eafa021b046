// Reproducibility across CPUs: the bond mechanics and the element sincos are compiled for the
// x86-64 baseline, AVX2 and AVX-512 (neighbors/isa.hpp) without FMA contraction, so every
// level performs the same IEEE operations in the same order. Asserted bit for bit:
// sincos_block_at at every level over the reduction range and the library fallback; and a
// bonded plate pushed by wind against its fixed coast row, cracking (partial and full breaks)
// over 300 velocity-Verlet sub-steps: forces, torques, positions, velocities, angles, bond
// spans, intact flags and the break records identical at every level the CPU supports.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>
#include <vector>

#include "bonds/hopkins_contact.hpp"
#include "bonds/lattice.hpp"
#include "bonds/sincos_block.hpp"
#include "core/error.hpp"
#include "wind_plate.hpp"

using namespace floes;
using floes::test::make_plate;
using floes::test::Plate;

namespace {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

std::vector<Isa> other_levels() {
  std::vector<Isa> v;
  for (Isa isa : {Isa::Avx2, Isa::Avx512})
    if (isa_supported(isa)) v.push_back(isa);
  return v;
}

TEST(BondRepro, SincosIsTheSameBitsAtEveryLevel) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x;
  for (int k = 0; k < 4000; ++k) x.push_back(4.0 * u(rng));    // a few turns
  for (int k = 0; k < 2000; ++k) x.push_back(1.0e5 * u(rng));  // the whole reduction range
  for (int k = 0; k < 100; ++k) x.push_back(1e-9 * u(rng));    // near zero
  for (int k = -40; k <= 40; ++k) x.push_back(k * M_PI / 4);   // quadrant edges
  x.push_back(2.0e5);                                          // C library fallback
  x.push_back(-3.0e7);
  const std::size_t n = x.size();
  std::vector<double> s0(n), c0(n);
  sincos_block_at(Isa::Baseline, n, x.data(), s0.data(), c0.data());
  for (std::size_t k = 0; k < n; ++k)  // (the values themselves: test_sincos_block)
    ASSERT_NEAR(s0[k], std::sin(x[k]), 1e-15) << x[k];
  const std::vector<Isa> levels = other_levels();
  if (levels.empty()) GTEST_SKIP() << "this CPU has only the baseline instruction set";
  for (Isa isa : levels) {
    std::vector<double> s(n), c(n);
    sincos_block_at(isa, n, x.data(), s.data(), c.data());
    EXPECT_TRUE(same_bits(s0, s)) << isa_name(isa);
    EXPECT_TRUE(same_bits(c0, c)) << isa_name(isa);
  }
}

struct RunOut {
  std::vector<double> fx, fy, tq, x, y, vx, vy, theta, omega, chi1, chi2, ev;
  std::vector<std::uint8_t> intact;
  std::uint64_t partial = 0, full = 0;
  double ridged = 0;  // area lost to ridging by the unbonded contacts, m2
};

// tau 20 Pa, sigma_c 4 sigma_t: a cracking plate; 1000 Pa and 0.3 sigma_t: crushed against the
// fixed row, its broken bonds' contacts (the unbonded contact pass) ridging
RunOut run_plate(Isa isa, double zeta_b, int steps, double tau = 20.0, double sc_ratio = 4.0) {
  Plate s = make_plate(12, tau);
  ElementStore& e = s.e;
  HopkinsParams p;
  p.E = 1e9;
  p.nu = 0.3;
  p.sigma_t0 = 1e5;
  p.sigma_c0 = sc_ratio * p.sigma_t0;
  p.zeta_b = zeta_b;
  HopkinsContact c(p);
  c.set_isa(isa);
  EXPECT_EQ(c.isa(), isa);
  c.bonds().create_from_edges(e, s.domain, s.edges);
  PairList pairs = bonded_pairs(s.edges);
  c.on_rebuild(e, pairs);
  const double dt = 0.2;
  const std::size_t ne = e.size();
  auto kick = [&](double h) {
    for (std::size_t k = 0; k < ne; ++k) {
      if (e.is_fixed(k)) continue;
      e.vx[k] += h * (e.fx[k] + s.fwx[k]) / e.mass[k];
      e.vy[k] += h * (e.fy[k] + s.fwy[k]) / e.mass[k];
      e.omega[k] += h * e.torque[k] / e.inertia[k];
    }
  };
  e.clear_forces();
  c.add_forces(e, pairs, s.domain, dt);
  for (int it = 0; it < steps; ++it) {
    kick(0.5 * dt);
    for (std::size_t k = 0; k < ne; ++k) {
      e.x[k] += dt * e.vx[k];
      e.y[k] += dt * e.vy[k];
      e.theta[k] += dt * e.omega[k];
    }
    e.clear_forces();
    c.add_forces(e, pairs, s.domain, dt);
    c.after_substep(e, pairs, s.domain, dt);
    kick(0.5 * dt);
  }
  const auto v = [](const AlignedVector<double>& a) { return to_std_vector(a); };
  RunOut o{v(e.fx),    v(e.fy),    v(e.torque),    v(e.x),         v(e.y), v(e.vx),         v(e.vy),
           v(e.theta), v(e.omega), c.bonds().chi1, c.bonds().chi2, {},     c.bonds().intact};
  for (const BondBreakEvent& ev : c.bonds().events()) {
    o.ev.push_back(ev.time);
    o.ev.push_back(ev.x);
    o.ev.push_back(ev.y);
    o.ev.push_back(static_cast<double>(ev.mode));
    o.ev.push_back(ev.full ? 1.0 : 0.0);
  }
  o.partial = c.bonds().counts().partial;
  o.full = c.bonds().counts().full();
  o.ridged = c.ridged_area();
  return o;
}

void expect_same(const RunOut& a, const RunOut& b, Isa isa) {
  EXPECT_TRUE(same_bits(a.fx, b.fx)) << isa_name(isa) << " fx";
  EXPECT_TRUE(same_bits(a.fy, b.fy)) << isa_name(isa) << " fy";
  EXPECT_TRUE(same_bits(a.tq, b.tq)) << isa_name(isa) << " torque";
  EXPECT_TRUE(same_bits(a.x, b.x)) << isa_name(isa) << " x";
  EXPECT_TRUE(same_bits(a.y, b.y)) << isa_name(isa) << " y";
  EXPECT_TRUE(same_bits(a.vx, b.vx)) << isa_name(isa) << " vx";
  EXPECT_TRUE(same_bits(a.vy, b.vy)) << isa_name(isa) << " vy";
  EXPECT_TRUE(same_bits(a.theta, b.theta)) << isa_name(isa) << " theta";
  EXPECT_TRUE(same_bits(a.omega, b.omega)) << isa_name(isa) << " omega";
  EXPECT_TRUE(same_bits(a.chi1, b.chi1)) << isa_name(isa) << " chi1";
  EXPECT_TRUE(same_bits(a.chi2, b.chi2)) << isa_name(isa) << " chi2";
  EXPECT_TRUE(same_bits(a.intact, b.intact)) << isa_name(isa) << " intact";
  EXPECT_TRUE(same_bits(a.ev, b.ev)) << isa_name(isa) << " break events";
  EXPECT_EQ(a.partial, b.partial) << isa_name(isa);
  EXPECT_EQ(a.full, b.full) << isa_name(isa);
  EXPECT_EQ(a.ridged, b.ridged) << isa_name(isa);
}

// FNV-1a digest of the final state (printed: two machines' runs can be compared by eye)
std::uint64_t digest(const RunOut& o) {
  std::uint64_t h = 1469598103934665603ull;
  auto add = [&](const auto& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(v.data());
    for (std::size_t k = 0; k < v.size() * sizeof(v[0]); ++k) h = (h ^ p[k]) * 1099511628211ull;
  };
  for (const auto* v :
       {&o.fx, &o.fy, &o.tq, &o.x, &o.y, &o.vx, &o.vy, &o.theta, &o.omega, &o.chi1, &o.chi2, &o.ev})
    add(*v);
  add(o.intact);
  return h;
}

void check_plate(double zeta_b) {
  SCOPED_TRACE(::testing::Message() << "zeta_b " << zeta_b);
  const int steps = 300;
  const RunOut ref = run_plate(Isa::Baseline, zeta_b, steps);
  // the scene cracks: partial breaks (spans shortened, the general block path) and full ones
  std::printf("baseline: %zu bonds, %llu partial breaks, %llu full, state digest %016llx\n",
              ref.intact.size(), static_cast<unsigned long long>(ref.partial),
              static_cast<unsigned long long>(ref.full),
              static_cast<unsigned long long>(digest(ref)));
  EXPECT_GT(ref.partial, 20u);
  EXPECT_GT(ref.full, 5u);
  std::size_t intact = 0;
  for (auto f : ref.intact) intact += f;
  EXPECT_GT(intact, ref.intact.size() / 2);  // and most of the plate holds together
  const std::vector<Isa> levels = other_levels();
  if (levels.empty()) GTEST_SKIP() << "this CPU has only the baseline instruction set";
  for (Isa isa : levels) expect_same(ref, run_plate(isa, zeta_b, steps), isa);
}

TEST(BondRepro, CrackingPlateIsTheSameBitsAtEveryLevel) {
  check_plate(0.2);  // damped: k_s, sigma_c, c_s through their global ratios
}

TEST(BondRepro, CrackingPlateWithoutDampingIsTheSameBitsAtEveryLevel) {
  check_plate(0.0);  // c_n = 0: the per-bond constant arrays
}

TEST(BondRepro, CrushedPlateIsTheSameBitsAtEveryLevel) {
  const int steps = 300;
  const RunOut ref = run_plate(Isa::Baseline, 0.2, steps, 1000.0, 0.3);
  std::printf("crushed: %llu full breaks, ridged area %.6g m2, state digest %016llx\n",
              static_cast<unsigned long long>(ref.full), ref.ridged,
              static_cast<unsigned long long>(digest(ref)));
  EXPECT_GT(ref.full, 50u);
  EXPECT_GT(ref.ridged, 0.0);  // the unbonded contacts touched beyond their yield overlap
  const std::vector<Isa> levels = other_levels();
  if (levels.empty()) GTEST_SKIP() << "this CPU has only the baseline instruction set";
  for (Isa isa : levels) expect_same(ref, run_plate(isa, 0.2, steps, 1000.0, 0.3), isa);
}

TEST(BondRepro, UnsupportedLevelIsAConfigError) {
  HopkinsContact c(HopkinsParams{});
  c.set_isa(Isa::Baseline);
  EXPECT_EQ(c.isa(), Isa::Baseline);
  if (cpu_isa() == Isa::Avx512) GTEST_SKIP() << "every level is supported here";
  EXPECT_THROW(c.set_isa(Isa::Avx512), ConfigError);
}

}  // namespace
