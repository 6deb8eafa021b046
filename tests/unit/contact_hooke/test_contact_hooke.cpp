// hooke kernel: the forces of gran/hooke/history written out by hand for single pairs, the
// Coulomb cap, torque signs, fixed partners, and momentum balance over a packing.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

#include "contact/force_split.hpp"
#include "contact/hooke.hpp"
#include "contact/window_pack.hpp"
#include "core/aligned_vector.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "model/integrator.hpp"
#include "neighbors/neighbor_list.hpp"

namespace floes {
namespace {

HookePairState pair_at(double dx, double dy, double r_i = 1.0, double r_j = 1.0) {
  HookePairState s{};
  s.dx = dx;
  s.dy = dy;
  s.r_i = r_i;
  s.r_j = r_j;
  s.m_eff = 2.0;
  return s;
}

TEST(HookeKernel, ElasticNormalForce) {
  HookeParams p;
  p.kn = 1000.0;
  // i at the origin, j at (1.9, 0): overlap 0.1, n = (-1, 0), force on i = kn delta n.
  const HookePairResult r = hooke_pair(p, pair_at(-1.9, 0.0), 1e-3);
  EXPECT_NEAR(r.fx, -100.0, 1e-12 * 100.0);
  EXPECT_DOUBLE_EQ(r.fy, 0.0);
  EXPECT_EQ(r.torque_i, 0.0);
}

TEST(HookeKernel, NormalDamping) {
  HookeParams p;
  p.kn = 1000.0;
  p.gamma_n = 30.0;
  HookePairState s = pair_at(0.0, 1.5);  // n = (0, 1), overlap 0.5
  s.dvy = -0.7;                          // approaching, v_n = -0.7
  const HookePairResult r = hooke_pair(p, s, 1e-3);
  EXPECT_NEAR(r.fy, 1000.0 * 0.5 + 2.0 * 30.0 * 0.7, 1e-12);
  EXPECT_NEAR(r.fx, 0.0, 1e-15);
}

TEST(HookeKernel, OutOfContactIsZeroAndResetsSpring) {
  HookeParams p = HookeParams::lammps(1000.0, 10.0, 0.5);
  HookePairState s = pair_at(2.0001, 0.0);
  s.xi_x = 0.3;
  s.xi_y = 0.2;
  s.dvy = 1.0;
  const HookePairResult r = hooke_pair(p, s, 1e-3);
  EXPECT_EQ(r.fx, 0.0);
  EXPECT_EQ(r.fy, 0.0);
  EXPECT_EQ(r.xi_x, 0.0);
  EXPECT_EQ(r.xi_y, 0.0);
  EXPECT_EQ(r.torque_i, 0.0);
  EXPECT_EQ(r.torque_j, 0.0);
}

TEST(HookeKernel, TangentialSpringStickAndTorque) {
  // n = (1, 0) (j to the left of i). i slides up relative to j: v_t = (0, v).
  HookeParams p;
  p.kn = 1e4;
  p.kt = 2e3;
  p.gamma_t = 5.0;
  p.mu = 10.0;  // no slip
  HookePairState s = pair_at(1.98, 0.0, 1.2, 0.8);
  s.dvy = 0.4;
  s.xi_y = 1e-3;
  const double dt = 1e-3;
  const HookePairResult r = hooke_pair(p, s, dt);
  const double xi = 1e-3 + 0.4 * dt;
  EXPECT_NEAR(r.xi_y, xi, 1e-15);
  EXPECT_NEAR(r.xi_x, 0.0, 1e-15);
  const double ft = -(2e3 * xi + 2.0 * 5.0 * 0.4);
  EXPECT_NEAR(r.fy, ft, 1e-12);
  EXPECT_NEAR(r.fx, 1e4 * 0.02, 1e-9);
  // F_t acts on i at its contact point -r_i n = (-1.2, 0): torque = (-1.2) * ft (z of r x F).
  EXPECT_NEAR(r.torque_i, -1.2 * ft, 1e-12);
  EXPECT_NEAR(r.torque_j, -0.8 * ft, 1e-12);
}

TEST(HookeKernel, RotationEntersContactVelocity) {
  // Both discs spinning anticlockwise at w: the contact surfaces move oppositely, v_c is
  // (r_i w_i + r_j w_j) (n_y, -n_x) = (0, -(r_i w_i + r_j w_j)) for n = (1, 0).
  HookeParams p;
  p.kn = 1e4;
  p.kt = 1e3;
  p.mu = 100.0;
  HookePairState s = pair_at(1.9, 0.0);
  s.omega_i = 2.0;
  s.omega_j = 3.0;
  const double dt = 1e-2;
  const HookePairResult r = hooke_pair(p, s, dt);
  EXPECT_NEAR(r.xi_y, -(2.0 + 3.0) * dt, 1e-15);
  EXPECT_NEAR(r.fy, 1e3 * 5.0 * dt, 1e-12);
  // The friction opposes the spin of both: torque_i < 0, torque_j < 0.
  EXPECT_LT(r.torque_i, 0.0);
  EXPECT_LT(r.torque_j, 0.0);
}

TEST(HookeKernel, CoulombCapAndSpringRescale) {
  HookeParams p;
  p.kn = 1e4;
  p.kt = 5e3;
  p.gamma_t = 20.0;
  p.mu = 0.3;
  HookePairState s = pair_at(0.0, -1.99);  // n = (0, -1), overlap 0.01 -> |F_n| = 100
  s.dvx = 2.0;
  s.xi_x = 0.05;
  const double dt = 1e-3;
  const HookePairResult r = hooke_pair(p, s, dt);
  const double fn = 1e4 * 0.01;
  EXPECT_NEAR(std::fabs(r.fx), 0.3 * fn, 1e-10);  // capped at mu |F_n|
  EXPECT_LT(r.fx, 0.0);                            // opposes the slip
  // The rescaled spring reproduces the capped force: -(kt xi + m gt v_t) = F_t.
  EXPECT_NEAR(-(5e3 * r.xi_x + 2.0 * 20.0 * 2.0), r.fx, 1e-10);
}

TEST(HookeParams, FromDampingRatioAndLammpsDefaults) {
  const HookeParams p = HookeParams::from_damping_ratio(1e5, 0.2, 0.5, 0.3);
  EXPECT_NEAR(p.gamma_n, 2 * 0.2 * std::sqrt(1e5 / 0.5), 1e-9);
  EXPECT_NEAR(p.kt, 2.0 / 7.0 * 1e5, 1e-9);
  EXPECT_NEAR(p.gamma_t, 0.5 * p.gamma_n, 1e-12);
  const HookeParams q = HookeParams::lammps(1e5, 50.0, 0.3, false);
  EXPECT_EQ(q.gamma_t, 0.0);
  EXPECT_THROW(HookeParams::from_damping_ratio(1e5, 1.2, 0.5, 0.3), ConfigError);
  HookeParams bad;
  bad.kn = -1;
  EXPECT_THROW(HookeContact{bad}, ConfigError);
}

ElementStore packing(std::size_t n, const Domain& d, unsigned seed, double fixed_fraction) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(d.xmin, d.xmax), uy(d.ymin, d.ymax), ur(0.4, 0.6),
      uv(-1, 1), u01(0, 1);
  ElementStore e;
  for (std::size_t k = 0; k < n; ++k) {
    ElementInit in;
    in.x = ux(rng);
    in.y = uy(rng);
    in.radius = ur(rng);
    in.ice_area = constants::kPi * in.radius * in.radius;
    in.ice_volume = 0.5 * in.ice_area;
    in.kind = u01(rng) < fixed_fraction ? ElementKind::Fixed : ElementKind::Mobile;
    in.vx = in.kind == ElementKind::Fixed ? 0.0 : uv(rng);
    in.vy = in.kind == ElementKind::Fixed ? 0.0 : uv(rng);
    in.omega = in.kind == ElementKind::Fixed ? 0.0 : uv(rng);
    e.add(in);
  }
  return e;
}

TEST(HookeContact, PairForcesBalanceOverAPacking) {
  // Newton's third law pair by pair: the total force is zero to round-off.
  Domain d{0, 25, 0, 25, true, true};
  ElementStore e = packing(1500, d, 3, 0.0);
  NeighborList nl({0.1, true});
  nl.build(e, d);
  HookeContact c(HookeParams::lammps(1e4, 5.0, 0.3));
  c.on_rebuild(e, nl.pairs());
  e.clear_forces();
  for (int s = 0; s < 3; ++s) c.add_forces(e, nl.pairs(), d, 1e-3);
  double sx = 0, sy = 0, scale = 0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    sx += e.fx[k];
    sy += e.fy[k];
    scale += std::fabs(e.fx[k]) + std::fabs(e.fy[k]);
  }
  EXPECT_GT(HookeContact::count_contacts(e, nl.pairs()), 500u);
  EXPECT_LT(std::fabs(sx), 1e-12 * scale);
  EXPECT_LT(std::fabs(sy), 1e-12 * scale);
}

TEST(HookeContact, MatchesKernelPairByPairWithFixedPartners) {
  // The list loop gives exactly what the kernel gives for each pair, with m_eff of a fixed
  // partner equal to the mobile element's mass.
  Domain d{0, 20, 0, 20, true, false};
  ElementStore e = packing(800, d, 5, 0.2);
  NeighborList nl({0.1, true});
  nl.build(e, d);
  const HookeParams p = HookeParams::lammps(1e4, 5.0, 0.3);
  HookeContact c(p);
  c.on_rebuild(e, nl.pairs());
  e.clear_forces();
  c.add_forces(e, nl.pairs(), d, 1e-3);
  std::vector<double> fx(e.size(), 0.0), fy(e.size(), 0.0), tq(e.size(), 0.0);
  const PairList& pl = nl.pairs();
  std::size_t with_fixed = 0;
  for (std::size_t k = 0; k < pl.size(); ++k) {
    const std::uint32_t i = pl.i[k], j = pl.j[k];
    HookePairState s{};
    s.dx = e.x[i] - e.x[j] - pl.shift_x[k];
    s.dy = e.y[i] - e.y[j] - pl.shift_y[k];
    s.dvx = e.vx[i] - e.vx[j];
    s.dvy = e.vy[i] - e.vy[j];
    s.r_i = e.radius[i];
    s.r_j = e.radius[j];
    s.omega_i = e.omega[i];
    s.omega_j = e.omega[j];
    s.m_eff = e.is_fixed(i)   ? e.mass[j]
              : e.is_fixed(j) ? e.mass[i]
                              : e.mass[i] * e.mass[j] / (e.mass[i] + e.mass[j]);
    with_fixed += e.is_fixed(i) || e.is_fixed(j);
    const HookePairResult r = hooke_pair(p, s, 1e-3);
    fx[i] += r.fx;
    fy[i] += r.fy;
    tq[i] += r.torque_i;
    fx[j] -= r.fx;
    fy[j] -= r.fy;
    tq[j] += r.torque_j;
  }
  EXPECT_GT(with_fixed, 50u);
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double tol = 1e-9 * (1.0 + std::fabs(fx[k]) + std::fabs(fy[k]));
    ASSERT_NEAR(e.fx[k], fx[k], tol);
    ASSERT_NEAR(e.fy[k], fy[k], tol);
    ASSERT_NEAR(e.torque[k], tq[k], tol);
  }
}

TEST(HookeContact, SpringSurvivesRebuildAndReorder) {
  // Two copies of a sheared packing; one is shuffled and rebuilt (Morton reorder, orientation
  // of many pairs flipped) between steps. Forces by id agree to round-off, and the springs
  // are not zero.
  Domain d{0, 20, 0, 20, true, true};
  ElementStore a = packing(700, d, 9, 0.1);
  NeighborList na({0.2, false}), nb({0.2, true});
  na.build(a, d);
  ElementStore b = a;
  nb.build(b, d);
  const HookeParams p = HookeParams::lammps(1e4, 5.0, 0.5);
  HookeContact ca(p), cb(p);
  ca.on_rebuild(a, na.pairs());
  cb.on_rebuild(b, nb.pairs());
  for (int s = 0; s < 5; ++s) {
    a.clear_forces();
    b.clear_forces();
    ca.add_forces(a, na.pairs(), d, 1e-3);
    cb.add_forces(b, nb.pairs(), d, 1e-3);
  }
  std::vector<std::size_t> perm(b.size());
  std::iota(perm.begin(), perm.end(), std::size_t{0});
  std::shuffle(perm.begin(), perm.end(), std::mt19937_64(1));
  b.reorder(perm);
  nb.build(b, d);
  cb.on_rebuild(b, nb.pairs());
  EXPECT_EQ(cb.history().carried(), nb.pairs().size());
  a.clear_forces();
  b.clear_forces();
  ca.add_forces(a, na.pairs(), d, 1e-3);
  cb.add_forces(b, nb.pairs(), d, 1e-3);
  std::vector<std::size_t> where(a.size());
  for (std::size_t k = 0; k < b.size(); ++k) where[b.id[k]] = k;
  double tmax = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const std::size_t q = where[a.id[k]];
    const double tol = 1e-9 * (1.0 + std::fabs(a.fx[k]) + std::fabs(a.fy[k]));
    ASSERT_NEAR(a.fx[k], b.fx[q], tol);
    ASSERT_NEAR(a.fy[k], b.fy[q], tol);
    ASSERT_NEAR(a.torque[k], b.torque[q], tol);
    tmax = std::max(tmax, std::fabs(a.torque[k]));
  }
  EXPECT_GT(tmax, 0.0);  // the springs carry force
}

TEST(HookeContact, EveryInstructionSetGivesTheSameBits) {
  // The pair loop compiled for the x86-64 baseline, AVX2 and AVX-512 (neighbors/isa.hpp)
  // performs the same IEEE operations in the same order: forces, torques and springs after
  // several sub-steps (sticking and slipping contacts, fixed partners, periodic image shifts)
  // are identical bit for bit. Levels the CPU lacks are skipped.
  Domain d{0, 20, 0, 20, true, true};
  const ElementStore start = packing(900, d, 11, 0.1);
  const HookeParams p = HookeParams::lammps(1e4, 5.0, 0.3);
  struct Out {
    std::vector<double> fx, fy, tq, xi_x, xi_y;
  };
  auto run = [&](Isa isa) {
    ElementStore e = start;
    NeighborList nl({0.1, true});
    nl.build(e, d);
    HookeContact c(p);
    c.set_isa(isa);
    EXPECT_EQ(c.isa(), isa);
    c.on_rebuild(e, nl.pairs());
    for (int s = 0; s < 4; ++s) {
      e.clear_forces();
      c.add_forces(e, nl.pairs(), d, 1e-3);
      for (std::size_t k = 0; k < e.size(); ++k) {  // move a little between force passes
        e.vx[k] += 1e-3 * e.fx[k] / e.mass[k];
        e.vy[k] += 1e-3 * e.fy[k] / e.mass[k];
        e.x[k] += 1e-3 * e.vx[k];
        e.y[k] += 1e-3 * e.vy[k];
      }
    }
    EXPECT_LT(nl.pairs().shifted_begin, nl.pairs().size());
    return Out{to_std_vector(e.fx), to_std_vector(e.fy), to_std_vector(e.torque),
               to_std_vector(c.spring_x()), to_std_vector(c.spring_y())};
  };
  auto same_bits = [](const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
  };
  const Out ref = run(Isa::Baseline);
  std::size_t sliding = 0;
  for (double v : ref.xi_x) sliding += v != 0.0;
  EXPECT_GT(sliding, 100u);
  int compared = 0;
  for (Isa isa : {Isa::Avx2, Isa::Avx512}) {
    if (!isa_supported(isa)) continue;
    const Out o = run(isa);
    EXPECT_TRUE(same_bits(ref.fx, o.fx)) << isa_name(isa);
    EXPECT_TRUE(same_bits(ref.fy, o.fy)) << isa_name(isa);
    EXPECT_TRUE(same_bits(ref.tq, o.tq)) << isa_name(isa);
    EXPECT_TRUE(same_bits(ref.xi_x, o.xi_x)) << isa_name(isa);
    EXPECT_TRUE(same_bits(ref.xi_y, o.xi_y)) << isa_name(isa);
    ++compared;
  }
  if (compared == 0) GTEST_SKIP() << "this CPU has only the baseline instruction set";
}

TEST(HookeContact, TwoPassForcesGiveTheOnePassBits) {
  // The window's two passes around the halo (contact/force_split.hpp): the pairs between
  // "owned" elements first, then those with a "ghost", on the reordered list, give every
  // element the forces and every pair the spring of one pass over the list in its order, bit
  // for bit, over several sub-steps with periodic image shifts and fixed partners.
  Domain d{0, 20, 0, 20, true, true};
  ElementStore e1 = packing(900, d, 11, 0.1);
  NeighborList nl({0.1, true});
  nl.build(e1, d);
  std::vector<std::uint8_t> owned(e1.size());
  for (std::size_t k = 0; k < e1.size(); ++k) owned[k] = e1.x[k] < 7.0 || e1.y[k] > 15.0;
  // The pairs with an owned element, in list order (as a window takes them).
  PairList one;
  std::vector<std::uint32_t> full;
  const PairList& fp = nl.pairs();
  for (std::size_t k = 0; k < fp.size(); ++k) {
    if (k == fp.shifted_begin) one.shifted_begin = one.size();
    if (!owned[fp.i[k]] && !owned[fp.j[k]]) continue;
    one.i.push_back(fp.i[k]);
    one.j.push_back(fp.j[k]);
    one.shift_x.push_back(fp.shift_x[k]);
    one.shift_y.push_back(fp.shift_y[k]);
    full.push_back(static_cast<std::uint32_t>(one.size() - 1));
  }
  PairList two = one;
  const ForceSplit split = split_pairs(two, full, owned);
  EXPECT_GT(split.owned_end, 0u);
  EXPECT_GT(split.shifted_owned_end, two.shifted_begin);  // owned pairs across the period
  EXPECT_GT(split.ghost_pairs, 0u);
  EXPECT_GT(split.kept, 0u);
  ElementStore e2 = e1;
  const HookeParams p = HookeParams::lammps(1e4, 5.0, 0.3);
  HookeContact c1(p), c2(p);
  c1.on_rebuild(e1, one);
  c2.on_rebuild(e2, two);
  auto step = [](ElementStore& e) {
    for (std::size_t k = 0; k < e.size(); ++k) {
      e.vx[k] += 1e-3 * e.fx[k] / e.mass[k];
      e.vy[k] += 1e-3 * e.fy[k] / e.mass[k];
      e.x[k] += 1e-3 * e.vx[k];
      e.y[k] += 1e-3 * e.vy[k];
    }
  };
  for (int s = 0; s < 4; ++s) {
    e1.clear_forces();
    c1.add_forces(e1, one, d, 1e-3);
    e2.clear_forces();
    c2.add_forces_owned(e2, two, split, d, 1e-3);
    c2.add_forces_ghost(e2, two, split, d, 1e-3);
    step(e1);
    step(e2);
  }
  for (std::size_t k = 0; k < e1.size(); ++k) {
    ASSERT_EQ(std::memcmp(&e1.fx[k], &e2.fx[k], sizeof(double)), 0) << k;
    ASSERT_EQ(std::memcmp(&e1.fy[k], &e2.fy[k], sizeof(double)), 0) << k;
    ASSERT_EQ(std::memcmp(&e1.torque[k], &e2.torque[k], sizeof(double)), 0) << k;
    ASSERT_EQ(std::memcmp(&e1.x[k], &e2.x[k], sizeof(double)), 0) << k;
  }
  std::size_t sliding = 0;
  for (std::size_t q = 0; q < two.size(); ++q) {
    ASSERT_EQ(std::memcmp(&c1.spring_x()[full[q]], &c2.spring_x()[q], sizeof(double)), 0) << q;
    ASSERT_EQ(std::memcmp(&c1.spring_y()[full[q]], &c2.spring_y()[q], sizeof(double)), 0) << q;
    sliding += c2.spring_x()[q] != 0.0;
  }
  EXPECT_GT(sliding, 100u);
}

TEST(HookeContact, UnsupportedInstructionSetIsAConfigError) {
  HookeContact c(HookeParams::lammps(1e4, 5.0, 0.3));
  EXPECT_EQ(c.isa(), cpu_isa());
  Isa parsed = Isa::Baseline;
  EXPECT_TRUE(parse_isa("avx2", parsed));
  EXPECT_EQ(parsed, Isa::Avx2);
  EXPECT_FALSE(parse_isa("sse9", parsed));
  if (cpu_isa() == Isa::Avx512) GTEST_SKIP() << "every level is supported here";
  EXPECT_THROW(c.set_isa(Isa::Avx512), ConfigError);
}

TEST(HookeContact, WholeStepIsTheSameAtEveryInstructionSet) {
  // The P1 sub-step (kick_drift, rebuild when needed, hooke forces) for 300 sub-steps with
  // the pair loop at each instruction-set level: positions, velocities and springs identical
  // bit for bit to the baseline run. With and without fixed elements (the kick's mask
  // variant).
  for (double fixed_fraction : {0.0, 0.1}) {
    Domain d{0, 20, 0, 20, true, true};
    const ElementStore start = packing(900, d, 13, fixed_fraction);
    auto run = [&](Isa isa) {
      ElementStore e = start;
      NeighborList nl({0.05, true});
      HookeContact c(HookeParams::lammps(1e4, 5.0, 0.3));
      c.set_isa(isa);
      InverseMass inv;
      auto rebuild = [&] {
        nl.build(e, d);
        inv.update(e);
        c.on_rebuild(e, nl.pairs());
      };
      rebuild();
      e.clear_forces();
      c.add_forces(e, nl.pairs(), d, 1e-3);
      for (int s = 0; s < 300; ++s) {
        const double moved = kick_drift(e, inv, d, s == 0 ? 0.5e-3 : 1e-3, 1e-3);
        if (nl.needs_rebuild(e, d, moved)) rebuild();
        c.add_forces(e, nl.pairs(), d, 1e-3);
      }
      EXPECT_GT(nl.builds(), 1u);
      const double ke = kinetic_energy(e);
      EXPECT_TRUE(std::isfinite(ke) && ke > 0.0) << ke;
      return std::make_pair(e, c.spring_x());
    };
    const auto ref = run(Isa::Baseline);
    for (Isa isa : {Isa::Avx2, Isa::Avx512}) {
      if (!isa_supported(isa)) continue;
      const auto o = run(isa);
      for (Field f : {Field::X, Field::Y, Field::Vx, Field::Vy, Field::Omega, Field::Theta}) {
        const auto& a = ref.first.field(f);
        const auto& b = o.first.field(f);
        ASSERT_EQ(a.size(), b.size());
        EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0)
            << isa_name(isa) << " " << field_name(f) << " fixed " << fixed_fraction;
      }
      ASSERT_EQ(ref.second.size(), o.second.size());
      EXPECT_EQ(std::memcmp(ref.second.data(), o.second.data(), o.second.size() * sizeof(double)),
                0)
          << isa_name(isa);
    }
  }
}

// The in-place pack of a window's pair state is byte for byte the put_vector of the selected
// entries, and reads back with the Reader (a -0.0 keeps its sign).
TEST(WindowPack, PutSelectedIsPutVectorOfTheSelection) {
  const std::size_t n = 1001;
  std::vector<std::uint32_t> id(n);
  std::vector<double> a(n), b(n);
  for (std::size_t k = 0; k < n; ++k) {
    id[k] = static_cast<std::uint32_t>(7 * k + 3);
    a[k] = k % 5 == 0 ? -0.0 : 0.5 * static_cast<double>(k) - 100.0;
    b[k] = 1.0 / (1.0 + static_cast<double>(k));
  }
  auto keep = [](std::size_t k) { return k % 3 != 1; };
  std::vector<std::uint32_t> id_s;
  std::vector<double> a_s, b_s;
  for (std::size_t k = 0; k < n; ++k)
    if (keep(k)) id_s.push_back(id[k]), a_s.push_back(a[k]), b_s.push_back(b[k]);
  std::vector<char> expect{'x'}, got{'x'};  // appended after what is there
  window_pack::put_vector(expect, id_s);
  window_pack::put_vector(expect, a_s);
  window_pack::put_vector(expect, b_s);
  window_pack::put_selected(
      got, n, keep, [&](std::size_t k) { return id[k]; }, [&](std::size_t k) { return a[k]; },
      [&](std::size_t k) { return b[k]; });
  ASSERT_EQ(got, expect);
  window_pack::Reader r(std::span<const char>(got).subspan(1));
  EXPECT_EQ(r.get_vector<std::uint32_t>(), id_s);
  const auto a_r = r.get_vector<double>();
  ASSERT_EQ(a_r.size(), a_s.size());
  for (std::size_t q = 0; q < a_r.size(); ++q)
    EXPECT_EQ(std::signbit(a_r[q]), std::signbit(a_s[q]));
  EXPECT_EQ(r.get_vector<double>(), b_s);
  EXPECT_TRUE(r.done());
}

// A window's arrays grow with a quarter to spare: a rebalance that hands a rank up to a
// quarter more elements refills them in place (no reallocation into fresh pages), and a block
// that shrinks keeps its storage.
TEST(WindowPack, GrowingLeavesRoomForARebalance) {
  AlignedVector<double> v;
  window_pack::resize_growing(v, 1000);
  EXPECT_EQ(v.size(), 1000u);
  EXPECT_GE(v.capacity(), 1250u);
  const double* at = v.data();
  window_pack::resize_growing(v, 1250);
  EXPECT_EQ(v.data(), at);
  window_pack::resize_growing(v, 600);
  EXPECT_EQ(v.data(), at);
  std::vector<std::uint32_t> idx(1250);
  std::iota(idx.begin(), idx.end(), 0u);
  std::vector<double> src(1250);
  std::iota(src.begin(), src.end(), 0.5);
  window_pack::gather(src, idx, v);
  EXPECT_EQ(v.data(), at);
  EXPECT_EQ(v[1249], 1249.5);
  window_pack::resize_growing(v, 1251);  // past the room: grows again, with room again
  EXPECT_GE(v.capacity(), 1251u + 1251u / 4);
  EXPECT_EQ(v[1249], 1249.5);
  std::vector<std::uint32_t> u;
  window_pack::reserve_growing(u, 400);
  EXPECT_TRUE(u.empty());
  EXPECT_GE(u.capacity(), 500u);
}

#if defined(__linux__)
// The room is resident as soon as it is made (mincore over its whole pages): a rebalance that
// grows a window's block into it faults in no page. 8 MB of a std::vector (its own mapping)
// and 16 MB of an AlignedVector (huge pages), neither filled.
TEST(WindowPack, TheRoomIsFaultedInWhenItIsMade) {
  const auto resident_fraction = [](const void* p, std::size_t bytes) {
    const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    const auto a = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t lo = (a + page - 1) / page * page, hi = (a + bytes) / page * page;
    std::vector<unsigned char> in((hi - lo) / page);
    if (in.empty() || mincore(reinterpret_cast<void*>(lo), hi - lo, in.data()) != 0) return -1.0;
    std::size_t n = 0;
    for (const unsigned char c : in) n += c & 1u;
    return static_cast<double>(n) / static_cast<double>(in.size());
  };
  std::vector<std::uint32_t> u;
  window_pack::reserve_growing(u, std::size_t{2} << 20);
  EXPECT_TRUE(u.empty());
  EXPECT_EQ(resident_fraction(u.data(), u.capacity() * sizeof(std::uint32_t)), 1.0);
  AlignedVector<double> v;
  window_pack::resize_growing(v, 100);
  window_pack::reserve_growing(v, std::size_t{2} << 20);
  EXPECT_EQ(v.size(), 100u);
  EXPECT_EQ(resident_fraction(v.data(), v.capacity() * sizeof(double)), 1.0);
}
#endif

// Unpacking reads the arrays in place: the same bits as get_vector, also where an array
// starts at an odd byte offset (here 1 + 8 + 4 * 668 bytes in); a short buffer throws.
TEST(WindowPack, GetArrayReadsWhatPutVectorWroteInPlace) {
  std::vector<std::uint32_t> id;
  std::vector<double> a;
  for (std::uint32_t k = 0; k < 668; ++k) {
    id.push_back(3 * k + 1);
    a.push_back(k % 7 == 0 ? -0.0 : std::ldexp(1.0 + k, -static_cast<int>(k % 50)));
  }
  std::vector<char> buf{'x'};
  window_pack::put_vector(buf, id);
  window_pack::put_vector(buf, a);
  window_pack::Reader r(std::span<const char>(buf).subspan(1));
  const auto ids = r.get_array<std::uint32_t>();
  const auto as = r.get_array<double>();
  EXPECT_TRUE(r.done());
  ASSERT_EQ(ids.size(), id.size());
  ASSERT_EQ(as.size(), a.size());
  for (std::size_t k = 0; k < id.size(); ++k) {
    EXPECT_EQ(ids[k], id[k]);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(as[k]), std::bit_cast<std::uint64_t>(a[k]));
  }
  window_pack::Reader shortened(std::span<const char>(buf).subspan(1, buf.size() - 2));
  (void)shortened.get_array<std::uint32_t>();
  EXPECT_THROW((void)shortened.get_array<double>(), std::logic_error);
}

// A window takes over the last one's arrays: no contents, the storage kept.
TEST(WindowPack, RecycleKeepsTheStorageNotTheContents) {
  std::vector<double> spare(1000, 2.5), fresh;
  const double* storage = spare.data();
  window_pack::recycle(fresh, spare);
  EXPECT_TRUE(fresh.empty());
  EXPECT_GE(fresh.capacity(), 1000u);
  fresh.push_back(1.0);
  EXPECT_EQ(fresh.data(), storage);
  EXPECT_EQ(fresh[0], 1.0);
}

}  // namespace
}  // namespace floes
