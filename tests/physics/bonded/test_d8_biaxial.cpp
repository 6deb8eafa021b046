// VERIFICATION D8: biaxial compression of a hexagonal packing of frictional discs (mu = 0.22,
// unbonded Hopkins contacts, no ridging) between rigid frictionless walls. sigma1 acts
// perpendicular to the lattice rows (the contacts lie at 0 and +-60 degrees to sigma3). The
// peak stress ratio is reached when the +-60 degree contacts slide and the 0 degree contacts
// open: sigma1 / sigma3 = tan(60) tan(60 + atan mu) = 5.46 for mu = 0.22; assert within 5 %.
// The theory (Rowe 1962, regular packings) assumes sliding without rolling, so particle
// rotation is locked for the asserted run; a second run with free rotation is reported.
// Side walls are servo-controlled at sigma3; the top wall moves down at a constant rate.
// The curves (sigma1/sigma3 against axial strain) go to d8_biaxial*.csv in the working
// directory (or $FLOES_RESULTS_DIR).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "bonds/hopkins_contact.hpp"
#include "bonds/lattice.hpp"
#include "test_scene.hpp"

using namespace floes;

namespace {
// Returns the peak sigma1/sigma3; writes the curve to `csv_name`.
double biaxial_peak(bool lock_rotation, const std::string& csv_name) {
  const double d = 1.0, h = 1.0, r = 0.5 * d, mu = 0.22;
  ElementStore e;
  HexLatticeSpec s;
  s.nx = 16;
  s.ny = 16;
  s.spacing = d;
  s.thickness = h;
  make_hex_lattice(e, s);
  const std::size_t n = e.size();
  HopkinsParams p;
  p.E = 1.0e8;
  p.nu = 0.3;
  p.mu = mu;
  p.ridging = false;
  p.zeta_c = 0.3;
  HopkinsContact c(p);         // no bonds: every pair is an unbonded frictional contact
  const double k_w = p.E * h;  // wall penalty stiffness, N m-1 (as a disc-disc contact)
  const double hy = d * std::sqrt(3.0) / 2.0;
  double xL = -r, xR = (s.nx - 0.5) * d + r, yB = -r, yT = (s.ny - 1) * hy + r;
  const double sigma3 = 2e-4 * p.E * h;  // confining stress, N m-1
  double m_tot = 0;
  for (double m : e.mass) m_tot += m;
  const double M_w = 4.0 * m_tot / n;  // servo wall mass (four discs), kg
  double vR = 0, vT = 0, fR = 0, fT = 0, fL = 0, fB = 0;
  // frictionless walls: penalty force on every disc overlapping a wall; reactions summed
  auto walls = [&](ElementStore& s2) {
    fR = fT = fL = fB = 0;
    for (std::size_t k = 0; k < n; ++k) {
      double o;
      if ((o = r - (s2.x[k] - xL)) > 0) {
        s2.fx[k] += k_w * o;
        fL += k_w * o;
      }
      if ((o = r - (xR - s2.x[k])) > 0) {
        s2.fx[k] -= k_w * o;
        fR += k_w * o;
      }
      if ((o = r - (s2.y[k] - yB)) > 0) {
        s2.fy[k] += k_w * o;
        fB += k_w * o;
      }
      if ((o = r - (yT - s2.y[k])) > 0) {
        s2.fy[k] -= k_w * o;
        fT += k_w * o;
      }
    }
  };
  double mmin = 1e300;
  for (double m : e.mass) mmin = std::min(mmin, m);
  const double dt = 0.1 * std::sqrt(mmin / c.max_stiffness(e));
  // global damping of the discs (quasi-static loading), rate ~ the slowest box mode
  const double w_box = 0.2 * std::sqrt(p.E * h / mmin) / s.nx;
  scene::Stepper st{e, c, Domain{-10, 30, -10, 30}, dt, 0.1 * d, 25, {}, {}, {}, 0};
  st.extra_forces = [&](ElementStore& s2) {
    walls(s2);
    for (std::size_t k = 0; k < n; ++k) {
      s2.fx[k] -= 2 * w_box * s2.mass[k] * s2.vx[k];
      s2.fy[k] -= 2 * w_box * s2.mass[k] * s2.vy[k];
    }
  };
  // the theory assumes sliding contacts: particle rotation is locked (no rolling mechanism)
  if (lock_rotation)
    st.after_drift = [&](ElementStore& s2) {
      for (std::size_t k = 0; k < n; ++k) s2.theta[k] = s2.omega[k] = 0;
    };
  st.init();
  const double k_wall = k_w * s.ny / 2;                    // stiffness the servo wall sees, N m-1
  const double c_w = 2.0 * 0.5 * std::sqrt(M_w * k_wall);  // damping ratio 0.5
  auto servo = [&](double& x, double& v, double f_in, double target, double sign) {
    // wall of mass M_w pushed by the discs with f_in, by the load with target, damped
    const double a = (sign * (f_in - target) - c_w * v) / M_w;
    v += a * dt;
    x += v * dt;
  };
  // consolidation: both moving walls at sigma3
  const double W0 = xR - xL;
  for (long k = 0; k < 20000; ++k) {
    servo(xR, vR, fR, sigma3 * (yT - yB), +1);
    servo(yT, vT, fT, sigma3 * (xR - xL), +1);
    st.step();
  }
  const double H0 = yT - yB;
  const std::string dir = std::getenv("FLOES_RESULTS_DIR") ? std::getenv("FLOES_RESULTS_DIR") : ".";
  std::ofstream csv(dir + "/" + csv_name);
  csv << "# D8 biaxial compression, hexagonal packing 16 x 16, mu = 0.22, sigma3 = " << sigma3
      << " N m-1; theory peak tan60 tan(60 + atan mu) = "
      << std::tan(M_PI / 3) * std::tan(M_PI / 3 + std::atan(mu)) << "\n"
      << "axial_strain,sigma1_over_sigma3,sigma3_N_per_m\n";
  const double eps_end = 4e-3;
  const double rate = eps_end / (40000 * dt);  // axial strain rate, s-1: ~250 wave transits
  const long n_load = static_cast<long>(eps_end / (rate * dt));
  double peak = 0;
  for (long k = 1; k <= n_load; ++k) {
    servo(xR, vR, fR, sigma3 * (yT - yB), +1);
    yT -= rate * H0 * dt;  // top wall moves down at constant speed
    st.step();
    if (k % 100) continue;
    const double s1 = 0.5 * (fT + fB) / (xR - xL), s3 = 0.5 * (fR + fL) / (yT - yB);
    const double ratio = s1 / s3;
    peak = std::max(peak, ratio);
    csv << (H0 - (yT - yB)) / H0 << "," << ratio << "," << s3 << "\n";
  }
  const double theory = std::tan(M_PI / 3) * std::tan(M_PI / 3 + std::atan(mu));
  std::printf(
      "%s rotation: peak sigma1/sigma3 = %.4f, theory %.4f (ratio %.4f); width change "
      "%.3e\n",
      lock_rotation ? "locked" : "free", peak, theory, peak / theory, (xR - xL) / W0 - 1);
  return peak;
}
}  // namespace

TEST(D8Biaxial, PeakStressRatioOfHexagonalPacking) {
  // Rowe's (1962) regular-packing analysis assumes sliding without rolling: lock rotation
  const double theory = std::tan(M_PI / 3) * std::tan(M_PI / 3 + std::atan(0.22));
  const double peak = biaxial_peak(true, "d8_biaxial.csv");
  EXPECT_NEAR(peak, theory, 0.05 * theory);
  // with free rotation rolling relieves part of the friction; reported, asserted loosely
  const double free_peak = biaxial_peak(false, "d8_biaxial_free_rotation.csv");
  EXPECT_GT(free_peak, 3.0);  // above the frictionless value tan^2(60)
  EXPECT_LT(free_peak, 1.05 * theory);
}
