// R3 stability stress (VERIFICATION.md) through the whole configuration path (Model):
//  - hooke: sub-step sweep up to the dynamics.cfl maximum (0.5); a pack pressed against a
//    wall by the wind settles to the static force balance (wall reaction = total wind
//    force) at every cfl; a cfl above the maximum is a ConfigError naming the key;
//  - 0.05 m ice under 40 m/s wind with sub-steps up to 1 hour: bounded, and the drift is the
//    analytic free drift of PHYSICS §3 (single element and a touching pack);
//  - elements created overlapping: either the pack pushes itself apart with bounded energy
//    (kinetic energy never above the initial spring energy), or the instability guard stops
//    the run naming an element id, its position and the time;
//  - element removal mid-run (thermo.a_min and melting away) with the mass budget closed
//    every coupling step and over the run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "core/config.hpp"
#include "core/error.hpp"
#include "driver/run_loop.hpp"
#include "model/model.hpp"

using namespace floes;

namespace {

constexpr double kRhoIce = 917.0;            // kg m-3 (the model's ice density)
constexpr double kRhoAirCa = 1.3 * 1.2e-3;   // rho_a C_a, kg m-3 (model defaults)
constexpr double kRhoWCw = 1026.0 * 5.5e-3;  // rho_w C_w, kg m-3 (model defaults)

std::string temp_file(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

Config make_config(const std::string& yaml) {
  return Config::from_yaml(Model::schema(), yaml, "stability.yaml");
}

// Free-drift steady state (PHYSICS §3) for air stress tau (N m-2) and rho h f (kg m-2 s-1):
// |tau| = s sqrt((rho_w C_w s)^2 + (rho h f)^2), angle atan(rho h f / (rho_w C_w s)).
void free_drift(double tau, double rho_h_f, double& speed, double& angle) {
  double lo = 0, hi = 10;
  for (int it = 0; it < 200; ++it) {
    const double s = 0.5 * (lo + hi);
    (s * std::hypot(kRhoWCw * s, rho_h_f) > tau ? hi : lo) = s;
  }
  speed = 0.5 * (lo + hi);
  angle = std::atan2(rho_h_f, kRhoWCw * speed);
}

double coriolis(double lat_deg) {
  return 2 * 7.292e-5 * std::sin(lat_deg * M_PI / 180.0);
}

double max_speed(const ElementStore& e) {
  double v = 0;
  for (std::size_t i = 0; i < e.size(); ++i) v = std::max(v, std::hypot(e.vx[i], e.vy[i]));
  return v;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// hooke: sub-step sweep up to the cfl maximum.

class HookeCflSweep : public ::testing::TestWithParam<double> {};

TEST_P(HookeCflSweep, PackSettlesToTheStaticForceBalance) {
  // A 10 km x 10 km box with four walls holds a hexagonal pack of 1 m ice discs (r = 500 m,
  // kn = 1e8 N/m, damping ratio 0.5); a uniform 20 m/s wind presses it against the right
  // wall. No ocean drag, no Coriolis, so at rest the right wall carries the whole wind
  // force: F_wall = sum_e tau_a A_e, with tau_a = rho_a C_a |u| u.
  const double cfl = GetParam();
  std::ostringstream y;
  y << "grid: {nx: 10, ny: 10, dx: 1 km, dy: 1 km}\n"
       "packing: {kind: hexagonal, radius: 500 m}\n"
       "ice: {thickness: 1 m}\n"
       "thermo: {model: none}\n"
       "walls: {left: {enabled: true}, right: {enabled: true}, bottom: {enabled: true}, "
       "top: {enabled: true}, kn: 1e8, damping_ratio: 0.5, mu: 0}\n"
       "contact: {model: hooke, hooke: {kn: 1e8, damping_ratio: 0.5, mu: 0.3}}\n"
       "forcing: {wind: {kind: uniform, u: 20 m/s, v: 0}}\n"
       "dynamics: {ocean_drag: false, coriolis: none, tilt: none, cfl: "
    << cfl << "}\n";
  Model m(make_config(y.str()));
  const ElementStore& e = m.elements();
  double mmin = 1e300, wind_force = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    mmin = std::min(mmin, e.mass[i]);
    wind_force += kRhoAirCa * 400.0 * e.ice_area[i];
  }
  // PHYSICS §2 estimate: min over pair (m_red >= m_min / 2) and wall (m) limits.
  const double dt_stable = cfl * std::min(std::sqrt(0.5 * mmin / 1e8), std::sqrt(mmin / 1e8));
  EXPECT_NEAR(m.stable_substep() / dt_stable, 1.0, 1e-12);
  double ke_max = 0;
  for (int k = 0; k < 24; ++k) {  // 4 hours: the pack reaches the wall and rings down
    m.advance(600.0);
    ke_max = std::max(ke_max, m.kinetic_energy());
  }
  EXPECT_EQ(m.stats().last_substeps, static_cast<int>(std::ceil(600.0 / dt_stable * (1 - 1e-12))));
  // Bounded: no element faster than the free fall of the whole gap (a = tau/(rho h),
  // gap <= one radius): v <= sqrt(2 a r).
  const double v_bound = std::sqrt(2 * kRhoAirCa * 400.0 / kRhoIce * 500.0);
  EXPECT_LT(std::sqrt(2 * ke_max / (mmin * e.size())), v_bound);
  // Time mean of the wall reactions over one more hour, sampled every minute: the residual
  // ringing of the pack averages out (mean F_wall = F_wind - dp/dt, dp/dt -> 0).
  double right = 0, left = 0;
  const int samples = 60;
  for (int k = 0; k < samples; ++k) {
    m.advance(60.0);
    for (const Wall& w : m.walls()) {
      if (w.side == "right") right += w.force_x / samples;
      if (w.side == "left") left += w.force_x / samples;
    }
  }
  EXPECT_NEAR(right / wind_force, 1.0, 1e-2) << "cfl " << cfl;  // static balance
  EXPECT_NEAR(left / wind_force, 0.0, 1e-2) << "cfl " << cfl;
  EXPECT_LT(max_speed(e), 0.1 * v_bound);
  std::printf("cfl %.2f: dt = %.3f s, F_right / F_wind = %.6f, v_max = %.2e m/s\n", cfl,
              60.0 / m.stats().last_substeps, right / wind_force, max_speed(e));
}

INSTANTIATE_TEST_SUITE_P(UpToTheMaximum, HookeCflSweep,
                         ::testing::Values(0.05, 0.1, 0.2, 0.3, 0.4, 0.5));

TEST(HookeCfl, AboveTheMaximumIsAConfigError) {
  try {
    make_config("dynamics: {cfl: 0.6}\n");
    FAIL() << "cfl 0.6 accepted";
  } catch (const ConfigError& err) {
    const std::string msg = err.what();
    EXPECT_NE(msg.find("dynamics.cfl"), std::string::npos) << msg;
    EXPECT_NE(msg.find("0.5"), std::string::npos) << msg;  // names the allowed range
  }
}

// ---------------------------------------------------------------------------------------
// 0.05 m ice under 40 m/s wind, long sub-steps.

// Reference trajectory of one element in free drift from rest (PHYSICS §3 with u_w = 0):
// dv/dt = tau_a / (rho h) - (rho_w C_w / (rho h)) |v| v - f k x v, classical RK4 at 1 s
// (converged to < 1e-9 relative); returns the displacement after time t.
void reference_drift(double tau, double rho_h, double f, double t, double& dx, double& dy) {
  auto rhs = [&](double u, double v, double& du, double& dv) {
    const double s = std::hypot(u, v);
    du = tau / rho_h - kRhoWCw / rho_h * s * u + f * v;
    dv = -kRhoWCw / rho_h * s * v - f * u;
  };
  double u = 0, v = 0;
  dx = dy = 0;
  const double h = 1.0;
  for (double time = 0; time < t - 0.5 * h; time += h) {
    double k1u, k1v, k2u, k2v, k3u, k3v, k4u, k4v;
    rhs(u, v, k1u, k1v);
    rhs(u + 0.5 * h * k1u, v + 0.5 * h * k1v, k2u, k2v);
    rhs(u + 0.5 * h * k2u, v + 0.5 * h * k2v, k3u, k3v);
    rhs(u + h * k3u, v + h * k3v, k4u, k4v);
    dx += h / 6 * (u + 2 * (u + 0.5 * h * k1u) + 2 * (u + 0.5 * h * k2u) + (u + h * k3u));
    dy += h / 6 * (v + 2 * (v + 0.5 * h * k1v) + 2 * (v + 0.5 * h * k2v) + (v + h * k3v));
    u += h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
}

struct ThinIceCase {
  double max_substep;   // s
  double position_tol;  // relative to the distance drifted in 2 days
};

class ThinIceStrongWind : public ::testing::TestWithParam<ThinIceCase> {};

TEST_P(ThinIceStrongWind, SingleElementDriftsAtTheAnalyticSpeed) {
  // 0.05 m ice (at the mass floor ice.h_min_mass), 40 m/s wind, f-plane at 85 N, 2 days
  // in 3-hour coupling steps, the sub-step capped by dynamics.max_substep. Asserts the
  // analytic steady drift (speed and angle within 0.5 %), no overshoot of it at the end of
  // any coupling step, and the position against the converged spin-up trajectory.
  const double max_substep = GetParam().max_substep;
  const std::string f = temp_file("thin1.txt", "x y r thickness area\n100e3 100e3 5e3 0.05 1e8\n");
  std::ostringstream y;
  y << "grid: {nx: 50, ny: 10, dx: 20 km, dy: 20 km}\n"
       "packing: {kind: file, file: "
    << f
    << "}\nthermo: {model: none}\ncontact: {model: none}\n"
       "forcing: {wind: {kind: uniform, u: 40 m/s, v: 0}}\n"
       "dynamics: {coriolis: f_plane, latitude: 85, max_substep: "
    << max_substep << "}\n";
  Model m(make_config(y.str()));
  const double tau = kRhoAirCa * 1600.0, rho_h = kRhoIce * 0.05, f_cor = coriolis(85.0);
  double speed, angle;
  free_drift(tau, rho_h * f_cor, speed, angle);
  double vmax = 0;
  for (int k = 0; k < 16; ++k) {  // 2 days in 3-hour coupling steps
    m.advance(3 * 3600.0);
    const double v = std::hypot(m.elements().vx[0], m.elements().vy[0]);
    ASSERT_TRUE(std::isfinite(v));
    vmax = std::max(vmax, v);
  }
  const double vx = m.elements().vx[0], vy = m.elements().vy[0];
  EXPECT_NEAR(std::hypot(vx, vy) / speed, 1.0, 0.005) << "max_substep " << max_substep;
  EXPECT_NEAR(-std::atan2(vy, vx) / angle, 1.0, 0.005) << "max_substep " << max_substep;
  EXPECT_LT(vmax, 1.01 * speed);     // bounded: no overshoot of the steady drift
  EXPECT_NEAR(speed, 0.6651, 5e-4);  // 0.05 m ice at 40 m/s: 1.7 % of the wind
  double dx, dy;
  reference_drift(tau, rho_h, f_cor, 2 * 86400.0, dx, dy);
  const double err = std::hypot(m.elements().x[0] - 100e3 - dx, m.elements().y[0] - 100e3 - dy) /
                     std::hypot(dx, dy);
  EXPECT_LT(err, GetParam().position_tol) << "max_substep " << max_substep;
  std::printf("max_substep %6.0f s: speed/exact = %.6f, position error %.3e of %.1f km\n",
              max_substep, std::hypot(vx, vy) / speed, err, 1e-3 * std::hypot(dx, dy));
}

// Sub-steps from 10 s to the whole one-hour coupling step. The half kick solves the implicit
// drag by Newton iterations, so the first kick from rest is damped like any other and the
// drift stays on the analytic path (measured position error ~2e-5 of 115 km at every
// sub-step; a single linearisation about v = u_w, which sees no drag from rest, gave 0.10 at
// 600 s and 0.97 at 1800 s).
INSTANTIATE_TEST_SUITE_P(Substeps, ThinIceStrongWind,
                         ::testing::Values(ThinIceCase{10.0, 1e-4}, ThinIceCase{60.0, 1e-4},
                                           ThinIceCase{300.0, 1e-4}, ThinIceCase{600.0, 1e-4},
                                           ThinIceCase{1800.0, 1e-4}, ThinIceCase{3600.0, 1e-4}));

TEST(ThinIceStrongWind, TouchingPackDriftsAsOne) {
  // A periodic hexagonal pack of touching 0.05 m discs with hooke contacts: every element
  // feels the same forcing, so the pack drifts rigidly at the single-element answer and the
  // contacts stay idle (the sub-step is the contact-limited one).
  Model m(
      make_config("grid: {nx: 8, ny: 8, dx: 1 km, dy: 1.0392304845413263 km}\n"
                  "domain: {periodic_x: true, periodic_y: true}\n"
                  "packing: {kind: hexagonal, radius: 300 m}\n"
                  "ice: {thickness: 0.05 m}\n"
                  "thermo: {model: none}\n"
                  "contact: {model: hooke, hooke: {kn: 1e7, mu: 0.5}}\n"
                  "forcing: {wind: {kind: uniform, u: 40 m/s, v: 0}}\n"
                  "dynamics: {coriolis: f_plane, latitude: 85, cfl: 0.5}\n"));
  double speed, angle;
  free_drift(kRhoAirCa * 1600.0, kRhoIce * 0.05 * coriolis(85.0), speed, angle);
  for (int k = 0; k < 12; ++k) m.advance(3600.0);
  const ElementStore& e = m.elements();
  ASSERT_GT(e.size(), 50u);
  double worst_speed = 0, worst_angle = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    ASSERT_TRUE(std::isfinite(e.x[i] + e.y[i] + e.vx[i] + e.vy[i]));
    worst_speed = std::max(worst_speed, std::fabs(std::hypot(e.vx[i], e.vy[i]) / speed - 1));
    worst_angle = std::max(worst_angle, std::fabs(-std::atan2(e.vy[i], e.vx[i]) / angle - 1));
  }
  EXPECT_LT(worst_speed, 0.005);
  EXPECT_LT(worst_angle, 0.005);
  EXPECT_GT(m.stats().last_substeps, 100);  // contact-limited sub-steps, and still exact
}

// ---------------------------------------------------------------------------------------
// Elements created overlapping.

TEST(OverlappingStart, PackPushesItselfApartWithBoundedEnergy) {
  // A row of 6 discs (r = 1 km, 1 m ice), each overlapping the next by 200 m (10 % of the
  // diameter), kn = 1e7 N/m, damping 0.5, with ocean drag: the initial spring energy
  // E0 = 5 kn d^2 / 2 bounds the kinetic energy at every step, the discs end apart.
  std::string rows = "x y r thickness area\n";
  for (int k = 0; k < 6; ++k) {
    rows += std::to_string(40e3 + 1800.0 * k) + " 50e3 1000 1.0 3141592.653589793\n";
  }
  const std::string f = temp_file("overlap.txt", rows);
  Model m(
      make_config("grid: {nx: 10, ny: 10, dx: 10 km, dy: 10 km}\n"
                  "packing: {kind: file, file: " +
                  f +
                  "}\n"
                  "thermo: {model: none}\n"
                  "contact: {model: hooke, hooke: {kn: 1e7, damping_ratio: 0.5, mu: 0.3}}\n"
                  "dynamics: {coriolis: f_plane, latitude: 80}\n"));
  const double e0 = 5 * 0.5 * 1e7 * 200.0 * 200.0;
  double ke_max = 0;
  for (int k = 0; k < 48; ++k) {
    m.advance(1800.0);
    ke_max = std::max(ke_max, m.kinetic_energy());
  }
  EXPECT_GT(ke_max, 0.0);
  EXPECT_LT(ke_max, e0);
  const ElementStore& e = m.elements();
  double min_gap = 1e300;
  for (std::size_t i = 0; i < e.size(); ++i) {
    for (std::size_t j = i + 1; j < e.size(); ++j) {
      min_gap = std::min(min_gap, std::hypot(e.x[j] - e.x[i], e.y[j] - e.y[i]) - 2000.0);
    }
  }
  EXPECT_GT(min_gap, -1.0);  // apart (within 1 m: the damped contacts let go slowly)
  EXPECT_LT(max_speed(e), 0.05);
  std::printf("overlapping row: E0 = %.3e J, max KE = %.3e J, min gap = %.2f m\n", e0, ke_max,
              min_gap);
}

TEST(OverlappingStart, GuardStopsWithElementPositionAndTime) {
  // Two discs overlapping by 80 % of a radius with kn = 1e12 N/m: the released spring energy
  // (kn d^2 / 2 = 3.2e18 J) launches them far beyond dynamics.max_speed = 5 m/s. The run must
  // stop at the end of the first coupling step with an InstabilityError naming the element
  // id, its position inside the domain and the time.
  const std::string f = temp_file("blowup.txt",
                                  "x y r thickness area\n48e3 50e3 2000 1.0 1.2566e7\n"
                                  "50.4e3 50e3 2000 1.0 1.2566e7\n");
  Model m(
      make_config("grid: {nx: 10, ny: 10, dx: 10 km, dy: 10 km}\n"
                  "packing: {kind: file, file: " +
                  f +
                  "}\n"
                  "thermo: {model: none}\n"
                  "contact: {model: hooke, hooke: {kn: 1e12, damping_ratio: 0}}\n"
                  "dynamics: {ocean_drag: false, coriolis: none, max_speed: 5 m/s}\n"));
  const std::int64_t id0 = m.elements().id[0], id1 = m.elements().id[1];
  try {
    m.advance(3600.0);
    FAIL() << "no instability reported";
  } catch (const InstabilityError& err) {
    const std::string msg = err.what();
    std::smatch mt;
    ASSERT_TRUE(std::regex_search(
        msg, mt,
        std::regex(
            R"(t = ([-0-9.e+]+) s: element id ([0-9]+) at \(x, y\) = \(([-0-9.e+]+), ([-0-9.e+]+)\))")))
        << msg;
    // The guard runs every sub-step: it stops within the first coupling step.
    EXPECT_GT(std::stod(mt[1]), 0.0);
    EXPECT_LE(std::stod(mt[1]), 3600.0);
    const std::int64_t id = std::stoll(mt[2]);
    EXPECT_TRUE(id == id0 || id == id1) << msg;
    EXPECT_TRUE(std::isfinite(std::stod(mt[3])) && std::isfinite(std::stod(mt[4]))) << msg;
    EXPECT_NE(msg.find("dynamics.max_speed"), std::string::npos) << msg;
  }
}

// ---------------------------------------------------------------------------------------
// Element removal mid-run.

TEST(ElementRemoval, MidRunWithTheBudgetClosed) {
  // 16 elements in a periodic box drifting under wind with hooke contacts, over water
  // 3 K above freezing with a prescribed 300 W m-2 ocean heat flux: basal melt of about
  // 8.5 cm/day thins them away (thicknesses 0.05-0.8 m) and lateral melt shrinks their
  // areas below thermo.a_min = 9.6e7 m2 (areas start at 1e8 m2). Elements leave the store
  // at many different coupling steps; the mass budget closes to 1e-12 at every step and
  // the cumulative budget reproduces the final mass.
  std::string rows = "x y r thickness vx area\n";
  for (int k = 0; k < 16; ++k) {
    rows += std::to_string(25e3 + 50e3 * (k % 4)) + " " + std::to_string(25e3 + 50e3 * (k / 4)) +
            " 5000 " + std::to_string(0.05 * (k + 1)) + " 0.05 1e8\n";
  }
  const std::string f = temp_file("removal.txt", rows);
  Model m(
      make_config("grid: {nx: 10, ny: 10, dx: 20 km, dy: 20 km}\n"
                  "domain: {periodic_x: true, periodic_y: true}\n"
                  "packing: {kind: file, file: " +
                  f +
                  "}\n"
                  "thermo: {model: zero_layer, ocean: fixed, ocean_temperature: 274.5 K, "
                  "ocean_heat_flux_mode: prescribed, ocean_heat_flux: 300, "
                  "a_min: 9.6e7, atm: {t_air: 270, lw_down: 300}}\n"
                  "contact: {model: hooke, hooke: {kn: 1e7}}\n"
                  "forcing: {wind: {kind: uniform, u: 8, v: 3}}\n"
                  "dynamics: {coriolis: f_plane, latitude: 80}\n"));
  auto store_mass = [&m]() {
    double s = 0;
    for (std::size_t i = 0; i < m.elements().size(); ++i) s += m.elements().mass[i];
    return s;
  };
  (void)store_mass;
  std::set<int> removal_steps;
  std::size_t removed = 0, n_prev = m.elements().size();
  double worst = 0, net = 0, first_mass = -1, last_mass = 0;
  for (int step = 0; step < 10 * 24 && !m.elements().empty(); ++step) {
    m.advance(3600.0);
    const StepBudget& b = m.thermo().budget();
    if (first_mass < 0) first_mass = b.mass_before;
    last_mass = b.mass_after;
    worst = std::max(worst, b.relative_error());
    net += b.terms.net_ice() + b.terms.net_snow();
    EXPECT_EQ(b.created, 0u);
    removed += b.removed_count;
    if (b.removed_count > 0) removal_steps.insert(step);
    EXPECT_EQ(m.elements().size() + b.removed_count, n_prev) << "step " << step;
    n_prev = m.elements().size();
    for (std::size_t i = 0; i < m.elements().size(); ++i) {
      ASSERT_TRUE(std::isfinite(m.elements().x[i] + m.elements().vx[i] + m.elements().mass[i]));
    }
  }
  EXPECT_LE(worst, 1e-12);
  EXPECT_EQ(removed, 16u);               // all gone by the end
  EXPECT_GE(removal_steps.size(), 6u);   // at many different steps ...
  EXPECT_GT(*removal_steps.begin(), 0);  // ... none at the first one
  EXPECT_NEAR((last_mass - first_mass - net) / first_mass, 0.0, 1e-11);
  std::printf("removal: %zu elements at %zu steps (first %d, last %d); worst step residual %.2e\n",
              removed, removal_steps.size(), *removal_steps.begin(), *removal_steps.rbegin(),
              worst);
}

// ---------------------------------------------------------------------------------------
// hopkins: sub-step sweep of an oscillating bonded pair up to the cfl maximum.

class HopkinsCflSweep : public ::testing::TestWithParam<double> {};

TEST_P(HopkinsCflSweep, BondedPairOscillatesWithBoundedEnergy) {
  // A disc bonded to a fixed one (direct calibration: F = k_n L s, k_n = E h / l0, L = 2 r,
  // l0 = 2 r), no damping, no failure, starting at 0.1 m/s away from it: an undamped
  // oscillator of angular frequency omega = sqrt(k_n L / m) and amplitude v0 / omega. At
  // every cfl up to 0.5 the energy stays bounded (kinetic energy <= 1.02 of the initial
  // one) and the largest stretch is the amplitude within 2 %.
  const double cfl = GetParam();
  const std::string f = temp_file("bpair.txt",
                                  "x y r thickness vx kind area\n"
                                  "2000 2000 500 1.0 0.0 fixed 785398.163397448\n"
                                  "3000 2000 500 1.0 0.1 mobile 785398.163397448\n");
  std::ostringstream y;
  y << "grid: {nx: 8, ny: 4, dx: 1 km, dy: 1 km}\n"
       "packing: {kind: file, file: "
    << f
    << "}\nthermo: {model: none}\n"
       "contact: {model: hopkins, hopkins: {initial_bonds: gap, calibration: direct, E: 1e9, "
       "zeta_b: 0, failure: false}}\n"
       "dynamics: {coriolis: none, ocean_drag: false, cfl: "
    << cfl << "}\n";
  Model m(make_config(y.str()));
  const ElementStore& e = m.elements();
  const std::size_t k = e.is_fixed(0) ? 1 : 0;
  const double mass = e.mass[k], x0 = e.x[k], ke0 = m.kinetic_energy();
  const double omega = std::sqrt(1e9 * 1.0 / 1000.0 * 1000.0 / mass);
  double ke_max = 0, s_max = 0;
  for (int step = 0; step < 400; ++step) {  // 400 s, ~75 periods
    m.advance(1.0);
    const std::size_t j = e.is_fixed(0) ? 1 : 0;
    ke_max = std::max(ke_max, m.kinetic_energy());
    s_max = std::max(s_max, std::fabs(e.x[j] - x0));
  }
  EXPECT_LT(ke_max, 1.02 * ke0) << "cfl " << cfl;
  EXPECT_NEAR(s_max / (0.1 / omega), 1.0, 0.02) << "cfl " << cfl;
  std::printf(
      "hopkins cfl %.2f: sub-step %.4f s (omega dt = %.3f), KE_max/KE0 = %.5f, "
      "s_max/amplitude = %.4f\n",
      cfl, m.stats().last_dt_stable, omega * m.stats().last_dt_stable, ke_max / ke0,
      s_max / (0.1 / omega));
}

INSTANTIATE_TEST_SUITE_P(UpToTheMaximum, HopkinsCflSweep, ::testing::Values(0.05, 0.15, 0.3, 0.5));

// ---------------------------------------------------------------------------------------
// 100 years of configs/seasonal_column.yaml (R3 long run).

TEST(LongRun, SeasonalColumnHundredYearsBudgetClosedAndPeriodic) {
  // The T2 scene as shipped (Semtner/Fletcher climatology, 0.4 m/yr snow, 2 W m-2), run for
  // 100 noleap years through Model::advance in its 1-hour coupling steps: no failure, the
  // mass budget closed to 1e-12 at every step, and the last years periodic (annual mean,
  // maximum and minimum thickness change < 1 cm from year 99 to 100).
  Schema schema = build_schema();
  const Config c = Config::from_file(schema, FLOES_SOURCE_DIR "/configs/seasonal_column.yaml");
  Model m(c);
  const double dt = c.get_double("run.coupling_interval");
  const int per_year = static_cast<int>(std::lround(365 * 86400.0 / dt));
  double worst = 0, mean[2] = {0, 0}, hmax[2] = {0, 0}, hmin[2] = {1e9, 1e9};
  for (int year = 0; year < 100; ++year) {
    const int slot = year % 2;
    mean[slot] = 0;
    hmax[slot] = 0;
    hmin[slot] = 1e9;
    for (int k = 0; k < per_year; ++k) {
      m.advance(dt);
      worst = std::max(worst, m.thermo().budget().relative_error());
      const double h = m.elements().ice_volume[0] / m.elements().ice_area[0];
      ASSERT_TRUE(std::isfinite(h));
      mean[slot] += h / per_year;
      hmax[slot] = std::max(hmax[slot], h);
      hmin[slot] = std::min(hmin[slot], h);
    }
  }
  EXPECT_LE(worst, 1e-12);
  EXPECT_LT(std::fabs(mean[1] - mean[0]), 0.01);
  EXPECT_LT(std::fabs(hmax[1] - hmax[0]), 0.01);
  EXPECT_LT(std::fabs(hmin[1] - hmin[0]), 0.01);
  // The kernel's T2 equilibrium (docs/results/t2_years.csv): mean 1.81, max 2.16, min 1.43 m.
  EXPECT_NEAR(mean[1], 1.8097, 0.01);
  EXPECT_NEAR(hmax[1], 2.1637, 0.01);
  EXPECT_NEAR(hmin[1], 1.4324, 0.01);
  std::printf("seasonal_column, year 100: mean %.4f, max %.4f, min %.4f m; worst budget %.2e\n",
              mean[1], hmax[1], hmin[1], worst);
}
