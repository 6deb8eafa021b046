// VERIFICATION D7: uniaxial tension of a bonded hexagonal plate well beyond yield. The
// stress-strain curve rises linearly (slope E), peaks, and softens as cracks run across the
// plate; the peak is within 10 % of the lattice estimate (hex_lattice_tension_peak: the stress
// at which the first affine bond traction reaches the failure envelope of PHYSICS §4).
// The curve is written to d7_tension.csv in the working directory (or $FLOES_RESULTS_DIR);
// scripts/plot_bonds_results.py plots it into docs/results/.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "bonds/hopkins_contact.hpp"
#include "bonds/lattice.hpp"
#include "contact/calibration.hpp"
#include "test_scene.hpp"

using namespace floes;

TEST(D7Tension, PeakAndSoftening) {
  const double d = 100.0, h = 1.0;
  ElementStore e;
  HexLatticeSpec s;
  s.nx = 40;
  s.ny = 20;
  s.spacing = d;
  s.thickness = h;
  HexLattice lat = make_hex_lattice(e, s);
  HopkinsParams p;
  p.E = 1.0e9;
  p.nu = 0.3;
  p.sigma_t0 = 5.0e5;
  p.sigma_c0 = 2.5e6;
  p.friction_angle = 30.0 * M_PI / 180.0;
  p.zeta_b = 0.3;
  p.ridging = false;
  HopkinsContact c(p);
  c.bonds().create_from_edges(e, lat.domain, lat.edges);
  const BondStiffness k = c.stiffness(0);
  const double L = c.bonds().width[0];
  const double peak_est =
      hex_lattice_tension_peak(k.k_n, k.k_s, L, d, h, p.sigma_t0, std::tan(p.friction_angle), 0.0);
  // grips: the first and last disc of every row follow the homogeneous uniaxial-stress field
  // of the applied strain, x = xc + (X - xc)(1 + eps), y = yc + (Y - yc)(1 - nu eps), theta = 0
  // (ideal grips: the zigzag row ends and the grip corners do not concentrate strain, so the
  // plate is loaded homogeneously, which is the state the lattice estimate assumes)
  std::vector<std::size_t> left, right;
  const double xmax = s.x0 + (s.nx - 0.5) * d;
  for (std::size_t n = 0; n < e.size(); ++n) {
    if (e.x[n] < s.x0 + 0.6 * d) left.push_back(n);
    if (e.x[n] > xmax - 0.6 * d) right.push_back(n);
  }
  std::vector<double> x_left, x_right, y_left, y_right;
  for (auto n : left) x_left.push_back(e.x[n]);
  for (auto n : right) x_right.push_back(e.x[n]);
  for (auto n : left) y_left.push_back(e.y[n]);
  for (auto n : right) y_right.push_back(e.y[n]);
  const double yc = 0.5 * (s.y0 + s.y0 + (s.ny - 1) * d * std::sqrt(3.0) / 2.0);
  const double xc = 0.5 * (s.x0 + xmax);
  const double gauge = (xmax - 0.25 * d) - (s.x0 + 0.25 * d);  // mean grip distance
  const double width = s.ny * d * std::sqrt(3.0) / 2.0;
  const double E_2d = p.E * h;
  const double eps_peak = peak_est / p.E;
  double mmin = 1e300;
  for (double m : e.mass) mmin = std::min(mmin, m);
  const double dt = 0.1 * std::sqrt(mmin / c.max_stiffness(e));
  const double transit = gauge / std::sqrt(E_2d / (p.E > 0 ? e.mass[0] / e.ice_area[0] : 1));
  const double t_peak = 30.0 * transit;   // quasi-static: 30 wave transits to the peak
  const double rate = eps_peak / t_peak;  // strain rate, s-1
  double eps = 0;
  scene::Stepper st{e, c, lat.domain, dt, 0.0, 0, {}, {}, {}, 0};
  st.after_drift = [&](ElementStore& s2) {
    for (std::size_t q = 0; q < left.size(); ++q) {
      s2.x[left[q]] = xc + (x_left[q] - xc) * (1 + eps);
      s2.vx[left[q]] = (x_left[q] - xc) * rate;
      s2.y[left[q]] = yc + (y_left[q] - yc) * (1 - p.nu * eps);
      s2.vy[left[q]] = -(y_left[q] - yc) * p.nu * rate;
      s2.theta[left[q]] = s2.omega[left[q]] = 0;
    }
    for (std::size_t q = 0; q < right.size(); ++q) {
      s2.x[right[q]] = xc + (x_right[q] - xc) * (1 + eps);
      s2.vx[right[q]] = (x_right[q] - xc) * rate;
      s2.y[right[q]] = yc + (y_right[q] - yc) * (1 - p.nu * eps);
      s2.vy[right[q]] = -(y_right[q] - yc) * p.nu * rate;
      s2.theta[right[q]] = s2.omega[right[q]] = 0;
    }
  };
  st.init();
  const std::string dir = std::getenv("FLOES_RESULTS_DIR") ? std::getenv("FLOES_RESULTS_DIR") : ".";
  std::ofstream csv(dir + "/d7_tension.csv");
  csv << "# D7 uniaxial tension of a bonded hexagonal plate (40 x 20 discs, d = 100 m, h = 1 m,\n"
      << "# E = 1e9 Pa, nu = 0.3, sigma_t0 = 5e5 Pa, phi = 30 deg); lattice peak estimate "
      << peak_est << " Pa\n"
      << "strain,stress_Pa,intact_bonds\n";
  double peak = 0, peak_strain = 0, last = 0;
  const long n_steps = static_cast<long>(2.0 * t_peak / dt);
  for (long n = 1; n <= n_steps; ++n) {
    eps += rate * dt;
    st.step();
    if (n % 25) continue;
    double f = 0;
    for (auto q : right) f -= e.fx[q];
    const double stress = f / (h * width), strain = eps;
    if (stress > peak) {
      peak = stress;
      peak_strain = strain;
    }
    last = stress;
    csv << strain << "," << stress << "," << c.bonds().count_intact() << "\n";
  }
  std::printf(
      "peak %.4e Pa at strain %.4e; lattice estimate %.4e Pa (ratio %.4f); final %.3e Pa; "
      "broken %llu of %zu bonds\n",
      peak, peak_strain, peak_est, peak / peak_est, last,
      static_cast<unsigned long long>(c.bonds().counts().full()), c.bonds().size());
  EXPECT_NEAR(peak, peak_est, 0.10 * peak_est);
  EXPECT_LT(last, 0.2 * peak);  // softened: the plate has parted
  EXPECT_GT(c.bonds().counts().full(), 0u);
}
