// Energy conservation of an undamped bonded hexagonal lattice vibrating elastically
// (issue 4 test list): kinetic + rotational + bond energy over 1e5 velocity-Verlet sub-steps
// at dt = C_dt sqrt(m_min / k_max) with k_max from max_stiffness() (PHYSICS §2).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include "bonds/hopkins_contact.hpp"
#include "bonds/lattice.hpp"
#include "test_scene.hpp"

using namespace floes;

TEST(BondedLatticeEnergy, UndampedVibrationConservesEnergy) {
  ElementStore e;
  HexLatticeSpec s;
  s.nx = 10;
  s.ny = 10;
  s.spacing = 200.0;
  s.thickness = 1.0;
  s.periodic_x = s.periodic_y = true;
  HexLattice lat = make_hex_lattice(e, s);
  HopkinsParams p;
  p.E = 1e9;
  p.nu = 0.25;
  p.zeta_b = 0;
  p.failure = false;
  p.ridging = false;
  HopkinsContact c(p);
  c.bonds().create_from_edges(e, lat.domain, lat.edges);
  // small random velocities and spins: amplitudes ~1e-5 of the spacing
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  double kmax = c.max_stiffness(e), mmin = 1e300;
  for (std::size_t k = 0; k < e.size(); ++k) mmin = std::min(mmin, e.mass[k]);
  const double w0 = std::sqrt(kmax / mmin);
  for (std::size_t k = 0; k < e.size(); ++k) {
    e.vx[k] = 2e-5 * s.spacing * w0 * g(rng);
    e.vy[k] = 2e-5 * s.spacing * w0 * g(rng);
    e.omega[k] = 2e-5 * w0 * g(rng);
  }
  // Velocity Verlet does not drift: its energy error is a bounded oscillation of order
  // (omega_max dt)^2. At C_dt = 0.1 (the pair estimate) it is a few 1e-3 for a 6-neighbour
  // lattice; the secular drift (mean of the last 1000 samples against the first 1000) must
  // stay below 1e-4 there, and at C_dt = 0.0125 the whole error stays below 1e-4.
  struct Run {
    double worst = 0, drift = 0;
  };
  auto run = [&](double cdt) {
    ElementStore e1 = e;
    HopkinsContact c1(p);
    c1.bonds() = c.bonds();
    const double dt = cdt * std::sqrt(mmin / kmax);
    scene::Stepper st{e1, c1, lat.domain, dt, 0.0, 0, {}, {}, {}, 0};
    st.init();
    auto energy = [&]() { return st.kinetic_energy() + c1.elastic_energy(e1, lat.domain); };
    const double e0 = energy();
    Run r;
    double first = 0, last = 0;
    const long n_steps = 100000, every = 20, window = 1000 / every;
    long k = 0;
    for (long n = 1; n <= n_steps; ++n) {
      st.step();
      if (n % every) continue;
      const double en = energy();
      r.worst = std::max(r.worst, std::abs(en - e0) / e0);
      if (k < window) first += en;
      if (k >= n_steps / every - window) last += en;
      ++k;
    }
    r.drift = std::abs(last - first) / (window * e0);
    return r;
  };
  const Run coarse = run(0.1), fine = run(0.0125);
  std::printf("C_dt = 0.1: max |E - E0|/E0 = %.3e, drift = %.3e\n", coarse.worst, coarse.drift);
  std::printf("C_dt = 0.0125: max |E - E0|/E0 = %.3e, drift = %.3e\n", fine.worst, fine.drift);
  RecordProperty("coarse_max_error", std::to_string(coarse.worst));
  RecordProperty("fine_max_error", std::to_string(fine.worst));
  EXPECT_LT(coarse.drift, 1e-4);
  EXPECT_LT(coarse.worst, 1e-2);
  EXPECT_LT(fine.worst, 1e-4);
}
