// The integrator pieces of the Model's sub-step (model/integrator.hpp):
//  * drift_range: x += dt v, θ += dt ω for mobile elements, returning dt · max |v| (its
//    maximum is taken over bit patterns; NaN and infinite speeds must survive it);
//  * kick_kick_drift: the second half kick of a sub-step, the first of the next and the next
//    drift in one blocked sweep, bit for bit half_kick twice and then drift_range, with the
//    forces of the range then zero (and the others' untouched).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <span>
#include <vector>

#include "forcing/external_forces.hpp"
#include "model/integrator.hpp"

using namespace floes;

namespace {

// n elements with random state; every 7th fixed, a few signed zeros in the velocities.
ElementStore random_store(std::size_t n, unsigned seed) {
  ElementStore e;
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t k = 0; k < n; ++k) {
    ElementInit in;
    in.x = 1e3 * u(g);
    in.y = 1e3 * u(g);
    in.vx = k % 11 == 3 ? -0.0 : 0.3 * u(g);
    in.vy = k % 13 == 5 ? -0.0 : 0.3 * u(g);
    in.omega = 1e-3 * u(g);
    in.theta = u(g);
    in.radius = 50.0 + 20.0 * u(g);
    in.ice_area = 3.14159 * in.radius * in.radius;
    in.ice_volume = in.ice_area * (1.5 + u(g));
    in.kind = k % 7 == 0 ? ElementKind::Fixed : ElementKind::Mobile;
    e.add(in);
    e.fx[k] = 1e4 * u(g);
    e.fy[k] = k % 17 == 2 ? -0.0 : 1e4 * u(g);
    e.torque[k] = 1e5 * u(g);
  }
  return e;
}

struct Forcing {
  std::vector<double> fxe, fye, uw, vw, cor;
  std::vector<std::uint8_t> mobile;
};

Forcing forcing_of(const ElementStore& e, unsigned seed) {
  Forcing f;
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t k = 0; k < e.size(); ++k) {
    f.fxe.push_back(1e3 * u(g));
    f.fye.push_back(k % 5 == 1 ? 0.0 : 1e3 * u(g));
    f.uw.push_back(0.0);
    f.vw.push_back(0.0);
    f.cor.push_back(1.4e-4);
    f.mobile.push_back(e.is_fixed(k) ? 0 : 1);
  }
  return f;
}

KickArrays arrays(ElementStore& e, Forcing& f) {
  return kick_arrays_of(e, f.fxe, f.fye, f.uw, f.vw, f.cor, f.mobile);
}

bool same_bits(std::span<const double> a, std::span<const double> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST(Drift, MovesMobileElementsAndReturnsTheLargestStep) {
  ElementStore e = random_store(1000, 1);
  const ElementStore before = e;
  const double dt = 2.5;
  const double moved = drift_range(e, 0, e.size(), dt);
  double vmax = 0.0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    if (e.is_fixed(k)) {
      EXPECT_EQ(e.x[k], before.x[k]);
      EXPECT_EQ(e.theta[k], before.theta[k]);
      continue;
    }
    EXPECT_EQ(e.x[k], before.x[k] + dt * before.vx[k]);
    EXPECT_EQ(e.y[k], before.y[k] + dt * before.vy[k]);
    EXPECT_EQ(e.theta[k], before.theta[k] + dt * before.omega[k]);
    vmax = std::max(vmax, std::hypot(before.vx[k], before.vy[k]));
  }
  // dt · sqrt(max(u² + v²)): the same speed as the largest hypot to an ulp or two
  EXPECT_NEAR(moved, dt * vmax, 1e-15 * dt * vmax);
  // Elements [begin, end) only: the others stay put, and the step is the range's.
  ElementStore r = before;
  const double part = drift_range(r, 100, 200, dt);
  double vpart = 0.0;
  for (std::size_t k = 100; k < 200; ++k)
    if (!r.is_fixed(k)) vpart = std::max(vpart, std::hypot(before.vx[k], before.vy[k]));
  EXPECT_NEAR(part, dt * vpart, 1e-15 * dt * vpart);
  EXPECT_EQ(r.x[99], before.x[99]);
  EXPECT_EQ(r.x[200], before.x[200]);
  EXPECT_EQ(drift_range(r, 5, 5, dt), 0.0);
}

TEST(Drift, AnInfiniteOrNaNSpeedIsNeverLost) {
  // The guard of the sub-step reads !(moved <= limit): a NaN or infinite speed anywhere
  // (the first element, the last, one in the middle of a vector) must come back as such.
  for (std::size_t at : {std::size_t{1}, std::size_t{500}, std::size_t{999}}) {
    for (double bad :
         {std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::quiet_NaN(),
          std::numeric_limits<double>::infinity()}) {
      ElementStore e = random_store(1000, 2);
      e.kind[at] = static_cast<std::uint8_t>(ElementKind::Mobile);
      e.vy[at] = bad;
      const double moved = drift_range(e, 0, e.size(), 1.0);
      if (std::isnan(bad))
        EXPECT_TRUE(std::isnan(moved)) << at;
      else
        EXPECT_EQ(moved, std::numeric_limits<double>::infinity()) << at;
    }
  }
}

TEST(KickKickDrift, IsTwoHalfKicksAndADriftBitForBit) {
  OceanDragParams ocean;
  for (KickKind kind : {KickKind::Explicit, KickKind::Coriolis}) {
    // A size that is not a multiple of the sweep's block, and a range inside the store.
    for (std::size_t n : {std::size_t{1}, std::size_t{255}, std::size_t{1000}}) {
      const std::size_t lo = n > 10 ? 7 : 0, hi = n > 10 ? n - 3 : n;
      ElementStore a = random_store(n, 3), b = a;
      Forcing fa = forcing_of(a, 4), fb = fa;
      const double tau = 0.37, dt = 0.74;
      const KickArrays ka = arrays(a, fa).slice(lo, hi - lo);
      half_kick(kind, ocean, ka, tau);
      half_kick(kind, ocean, ka, tau);
      const double ma = drift_range(a, lo, hi, dt);
      a.clear_forces(lo, hi);  // kick_kick_drift leaves them zero for the next force pass
      const double mb =
          kick_kick_drift(kind, ocean, arrays(b, fb).slice(lo, hi - lo), b, lo, tau, dt);
      EXPECT_EQ(std::memcmp(&ma, &mb, sizeof ma), 0) << n;
      for (Field f : {Field::X, Field::Y, Field::Theta, Field::Vx, Field::Vy, Field::Omega,
                      Field::Fx, Field::Fy, Field::Torque})
        EXPECT_TRUE(same_bits(a.field(f), b.field(f))) << field_name(f) << " n " << n;
      if (lo > 0) {
        EXPECT_NE(b.fx[lo - 1], 0.0);
      }
      EXPECT_EQ(b.fx[lo], 0.0);
    }
  }
}

// A range that starts inside a cache line is swept as its head (up to the line) and the rest
// (doubles_to_line): every element gets the bits it gets in a sweep of the whole store,
// wherever the range starts, for every kick kind.
TEST(HalfKick, ARangeFromInsideALineGivesTheWholeSweepsBits) {
  OceanDragParams ocean;
  for (KickKind kind :
       {KickKind::Explicit, KickKind::Coriolis, KickKind::Drag, KickKind::DragCoriolis}) {
    for (std::size_t lo : {std::size_t{1}, std::size_t{3}, std::size_t{7}, std::size_t{8}}) {
      const std::size_t n = 1000;
      ElementStore a = random_store(n, 11), b = a;
      Forcing fa = forcing_of(a, 12), fb = fa;
      ASSERT_EQ(doubles_to_line(a.vx.data() + lo, n - lo), (8 - lo % 8) % 8);
      half_kick(kind, ocean, arrays(a, fa), 0.37);
      half_kick(kind, ocean, arrays(b, fb).slice(lo, n - lo), 0.37);
      const double ma = drift_range(a, 0, n, 0.74), mb = drift_range(b, lo, n, 0.74);
      EXPECT_GE(ma, mb);
      for (Field f : {Field::X, Field::Y, Field::Theta, Field::Vx, Field::Vy, Field::Omega}) {
        const auto& va = a.field(f);
        const auto& vb = b.field(f);
        for (std::size_t k = lo; k < n; ++k)
          ASSERT_EQ(std::memcmp(&va[k], &vb[k], sizeof(double)), 0)
              << field_name(f) << " kind " << static_cast<int>(kind) << " lo " << lo << " k " << k;
      }
    }
  }
}

TEST(KickKickDrift, RefusesTheDragKicks) {
  ElementStore e = random_store(10, 5);
  Forcing f = forcing_of(e, 6);
  OceanDragParams ocean;
  EXPECT_THROW(kick_kick_drift(KickKind::Drag, ocean, arrays(e, f), e, 0, 0.5, 1.0),
               std::logic_error);
  KickArrays k = arrays(e, f);
  std::vector<double> sx(e.size()), sy(e.size());
  k.stress_x = sx.data();
  k.stress_y = sy.data();
  EXPECT_THROW(kick_kick_drift(KickKind::Explicit, ocean, k, e, 0, 0.5, 1.0), std::logic_error);
}
