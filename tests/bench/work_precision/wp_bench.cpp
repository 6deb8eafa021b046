// Work–precision sweeps (VERIFICATION.md "work–precision"): run a verification case with an
// exact answer at several sub-steps or coupling intervals, print one CSV row per setting
// with the error against the exact answer and the wall time (median of --repeat runs).
//
//   wp_bench free_drift  [--repeat 3]   D1 through the Model: 1024 non-interacting elements
//                                       (2 m ice, 10 m/s wind, f-plane 80 N), 1 day; sweep
//                                       dynamics.max_substep; errors: position after 1 day
//                                       vs a converged RK4 trajectory of the same ODE, and
//                                       the drift speed vs the analytic steady state.
//   wp_bench two_discs   [--repeat 3]   D2 through the Model: 256 independent head-on pairs
//                                       (hooke, zeta = 0.3); sweep dynamics.cfl; errors:
//                                       restitution and contact time vs the exact ones.
//   wp_bench stefan      [--repeat 3]   T1: zero-layer column with a prescribed surface
//                                       temperature (dT = 20 K), 100 days; sweep the
//                                       thermodynamic step (= run.coupling_interval); error:
//                                       h(100 d) vs the Stefan law. Plus the stefan scene
//                                       through the Model (energy-balance surface), error vs
//                                       its finest-step run.
//   wp_bench bonded_pair [--repeat 3]   D4 through the Model: configs/bonded_pair.yaml's pair;
//                                       sweep dynamics.cfl; errors: failure time and exit
//                                       speed of the tension break, and the stretch (force)
//                                       of an elastic oscillation vs the closed form.
//   wp_bench arctic_basin [--days 4] [--config FILE] [--only radius|cfl|E]
//                                       configs/arctic_basin.yaml from 1 January through the
//                                       Model: element radius 50 -> 25 km, cfl 0.5, 0.3,
//                                       modulus E 3e7, 3e8 Pa; errors: relative L2 of siconc
//                                       and sithick on the scene's ocean cells vs the finest run
//                                       (r = 17.7 km, cfl 0.15); wall and CPU time.
//                                       Single runs (~15 CPU-min at --days 4).
//   wp_bench box_cyclone [--only radius|cfl|kn|spread] [--dump DIR]
//                                       D10 (configs/box_cyclone.yaml) through the Model, 2
//                                       days: element radius 8 -> 2.83 km at cfl 0.15, and
//                                       cfl 0.5 -> 0.01 at r = 8 km; errors: relative L2 of
//                                       siconc, sivol and the ice speed on the 8 km grid vs the
//                                       finest run of each sweep, and of the deformation
//                                       statistics (src/io/deformation.hpp) of the 4 six-hour
//                                       means of the ice velocity of day 2 (as the history's
//                                       siu, siv): mean total deformation, LKF area fraction
//                                       (> 0.1 day-1), PDF tail exponent (>= 0.02 day-1), and
//                                       the relative L2 of the total-deformation field. --dump
//                                       writes each run's D, S, eps fields (day-1) to
//                                       DIR/d10_<sweep>_r<r>_cfl<cfl>_m<member>.csv. And the
//                                       spread of runs differing only by a 1e-6 perturbation
//                                       of the initial thickness (r = 8, 4, 2.83 km at cfl 0.15
//                                       and r = 8 km at cfl 0.01, 2 members each vs the
//                                       unperturbed run). Single runs (~9 minutes).
//
// CSV goes to stdout; progress to stderr.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "bonds/hopkins_contact.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "driver/run_loop.hpp"
#include "io/deformation.hpp"
#include "model/model.hpp"
#include "thermo/column.hpp"

using namespace floes;

namespace {

constexpr double kRhoIce = 917.0;
constexpr double kRhoAirCa = 1.3 * 1.2e-3;
constexpr double kRhoWCw = 1026.0 * 5.5e-3;
constexpr double kPi = 3.14159265358979323846;

// The driver's keys too (run.*, io.*): scene files are read with them.
const Schema& driver_schema() {
  static const Schema s = build_schema();
  return s;
}

Config make_config(const std::string& yaml) {
  return Config::from_yaml(Model::schema(), yaml, "wp_bench.yaml");
}

std::string write_file(const std::string& name, const std::string& text) {
  const char* tmp = std::getenv("TMPDIR");
  const std::string path = std::string(tmp ? tmp : "/tmp") + "/floes_wp_" + name;
  std::ofstream(path) << text;
  return path;
}

double seconds_of(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// ---- D1 free drift -------------------------------------------------------------------

// dv/dt = tau/(rho h) - (rho_w C_w/(rho h)) |v| v - f k x v from rest; RK4 with step h.
void rk4_drift(double tau, double rho_h, double f, double t, double h, double& x, double& y,
               double& u, double& v) {
  auto rhs = [&](double uu, double vv, double& du, double& dv) {
    const double s = std::hypot(uu, vv);
    du = tau / rho_h - kRhoWCw / rho_h * s * uu + f * vv;
    dv = -kRhoWCw / rho_h * s * vv - f * uu;
  };
  x = y = u = v = 0;
  const long n = std::lround(t / h);
  for (long k = 0; k < n; ++k) {
    double a1, b1, a2, b2, a3, b3, a4, b4;
    rhs(u, v, a1, b1);
    rhs(u + 0.5 * h * a1, v + 0.5 * h * b1, a2, b2);
    rhs(u + 0.5 * h * a2, v + 0.5 * h * b2, a3, b3);
    rhs(u + h * a3, v + h * b3, a4, b4);
    // position: x' = u, integrated with the same stages (u at the stage points)
    x += h / 6 * (u + 2 * (u + 0.5 * h * a1) + 2 * (u + 0.5 * h * a2) + (u + h * a3));
    y += h / 6 * (v + 2 * (v + 0.5 * h * b1) + 2 * (v + 0.5 * h * b2) + (v + h * b3));
    u += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    v += h / 6 * (b1 + 2 * b2 + 2 * b3 + b4);
  }
}

void free_drift(int repeat) {
  const double h = 2.0, lat = 80.0, wind = 10.0, t_end = 86400.0;
  const double f = 2 * 7.292e-5 * std::sin(lat * kPi / 180.0);
  const double tau = kRhoAirCa * wind * wind, rho_h = kRhoIce * h;
  // Exact steady state (PHYSICS §3) by bisection.
  double lo = 0, hi = 5;
  for (int it = 0; it < 200; ++it) {
    const double s = 0.5 * (lo + hi);
    (s * std::hypot(kRhoWCw * s, rho_h * f) > tau ? hi : lo) = s;
  }
  const double speed_exact = 0.5 * (lo + hi);
  double xr, yr, ur, vr;
  rk4_drift(tau, rho_h, f, t_end, 0.25, xr, yr, ur, vr);
  double xr2, yr2, ur2, vr2;
  rk4_drift(tau, rho_h, f, t_end, 0.5, xr2, yr2, ur2, vr2);
  std::fprintf(stderr, "free_drift: reference displacement (%.3f, %.3f) km, RK4 self-error %.1e\n",
               1e-3 * xr, 1e-3 * yr, std::hypot(xr - xr2, yr - yr2) / std::hypot(xr, yr));
  // 32 x 32 elements of 1 km radius, 8 km apart, in a 400 km box (no contacts: independent).
  std::string rows = "x y r thickness area\n";
  for (int j = 0; j < 32; ++j) {
    for (int i = 0; i < 32; ++i) {
      rows += std::to_string(60e3 + 8e3 * i) + " " + std::to_string(60e3 + 8e3 * j) + " 1000 " +
              std::to_string(h) + " 3141592.653589793\n";
    }
  }
  const std::string file = write_file("free_drift.txt", rows);
  std::printf(
      "case,max_substep_s,substeps,elements,position_rel_error,speed_rel_error,"
      "angle_rel_error,wall_s_median,wall_s_min,wall_s_max,element_steps_per_s\n");
  for (double dt : {10.0, 30.0, 60.0, 120.0, 300.0, 600.0, 1200.0, 1800.0, 3600.0}) {
    const std::string yaml =
        "grid: {nx: 40, ny: 40, dx: 10 km, dy: 10 km}\n"
        "packing: {kind: file, file: " +
        file +
        "}\n"
        "thermo: {model: none}\ncontact: {model: none}\n"
        "forcing: {wind: {kind: uniform, u: 10 m/s, v: 0}}\n"
        "dynamics: {coriolis: f_plane, latitude: 80, max_substep: " +
        std::to_string(dt) + "}\n";
    std::vector<double> walls;
    double pos_err = 0, speed_err = 0, angle_err = 0, esteps = 0;
    long substeps = 0;
    std::size_t n = 0;
    for (int r = 0; r < repeat; ++r) {
      Model m(make_config(yaml));
      const double x0 = m.elements().x[0], y0 = m.elements().y[0];
      walls.push_back(seconds_of([&] {
        for (int k = 0; k < 8; ++k) m.advance(3 * 3600.0);  // 3-hour coupling steps
      }));
      const ElementStore& e = m.elements();
      n = e.size();
      pos_err = std::hypot(e.x[0] - x0 - xr, e.y[0] - y0 - yr) / std::hypot(xr, yr);
      speed_err = std::fabs(std::hypot(e.vx[0], e.vy[0]) / speed_exact - 1);
      const double angle_exact = std::atan2(rho_h * f, kRhoWCw * speed_exact);
      angle_err = std::fabs(-std::atan2(e.vy[0], e.vx[0]) / angle_exact - 1);
      substeps = m.stats().substeps;
      esteps = m.stats().element_substeps;
    }
    const double med = median(walls);
    std::printf("free_drift,%g,%ld,%zu,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e\n", dt, substeps, n,
                pos_err, speed_err, angle_err, med, *std::min_element(walls.begin(), walls.end()),
                *std::max_element(walls.begin(), walls.end()), esteps / med);
    std::fflush(stdout);
    std::fprintf(stderr, "free_drift dt %g: position error %.2e, %.3f s\n", dt, pos_err, med);
  }
}

// ---- D2 two discs --------------------------------------------------------------------

void two_discs(int repeat) {
  // 256 pairs (r = 1 km, h = 1 m), 20 km apart, each approaching head-on at +-0.5 m/s;
  // pair k starts with a gap of 100 + 20 k / 256 m, so the instants of first contact fall
  // at all phases within a sub-step (the error of one pair depends on that phase; the CSV
  // gives the mean and the largest over the pairs). kn = 1e8 N/m, zeta = 0.3, mu = 0.3; no
  // drag, no Coriolis.
  const double kn = 1e8, zeta = 0.3, r = 1000.0, area = kPi * r * r;
  const double mass = kRhoIce * 1.0 * area, m_red = 0.5 * mass;
  const double e_exact = std::exp(-zeta * kPi / std::sqrt(1 - zeta * zeta));
  const double tc_exact = kPi / std::sqrt(kn / m_red * (1 - zeta * zeta));
  const int npairs = 256;
  std::string rows = "x y r thickness vx area\n";
  for (int k = 0; k < npairs; ++k) {
    const double cx = 10e3 + 20e3 * (k % 16), cy = 10e3 + 20e3 * (k / 16);
    const double half = 1000.0 + 0.5 * (100.0 + 20.0 * k / npairs);
    rows += std::to_string(cx - half) + " " + std::to_string(cy) + " 1000 1.0 0.5 " +
            std::to_string(area) + "\n";
    rows += std::to_string(cx + half) + " " + std::to_string(cy) + " 1000 1.0 -0.5 " +
            std::to_string(area) + "\n";
  }
  const std::string file = write_file("two_discs.txt", rows);
  std::printf(
      "case,cfl,dt_s,dt_over_tc,substeps,elements,restitution_exact,"
      "restitution_mean_rel_error,restitution_max_rel_error,contact_time_exact_s,"
      "contact_time_mean_rel_error,contact_time_max_rel_error,wall_s_median,wall_s_min,"
      "wall_s_max,element_steps_per_s\n");
  for (double cfl : {0.005, 0.01, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5}) {
    char yaml[1024];
    std::snprintf(yaml, sizeof yaml,
                  "grid: {nx: 32, ny: 32, dx: 10 km, dy: 10 km}\n"
                  "packing: {kind: file, file: %s}\n"
                  "thermo: {model: none}\n"
                  "contact: {model: hooke, hooke: {kn: %g, damping_ratio: %g, mu: 0.3}}\n"
                  "dynamics: {coriolis: none, ocean_drag: false, cfl: %.17g, max_substep: 1e6}\n",
                  file.c_str(), kn, zeta, cfl);
    // Timed runs: 300 s (the collisions are at 100-135 s) in 10 s coupling steps.
    std::vector<double> walls;
    double esteps = 0, dt = 0;
    long substeps = 0;
    std::size_t n = 0;
    for (int rr = 0; rr < repeat; ++rr) {
      Model m(make_config(yaml));
      walls.push_back(seconds_of([&] {
        for (int k = 0; k < 30; ++k) m.advance(10.0);
      }));
      n = m.elements().size();
      substeps = m.stats().substeps;
      esteps = m.stats().element_substeps;
      dt = 10.0 / m.stats().last_substeps;
    }
    // Measurement run: one sub-step per advance; per pair the crossings of delta = 0
    // (interpolated within the sub-step) and the relative velocity after separation.
    double e_mean = 0, e_max = 0, tc_mean = 0, tc_max = 0;
    {
      Model m(make_config(yaml));
      const double h = m.stable_substep();
      const ElementStore& e = m.elements();
      std::int64_t id0 = e.id[0];
      for (std::size_t i = 0; i < e.size(); ++i) id0 = std::min(id0, e.id[i]);
      std::vector<std::size_t> at(e.size());
      auto index = [&]() {
        for (std::size_t i = 0; i < e.size(); ++i) at[e.id[i] - id0] = i;
      };
      auto overlap = [&](int k) {
        const std::size_t a = at[2 * k], b = at[2 * k + 1];
        return e.radius[a] + e.radius[b] - std::hypot(e.x[b] - e.x[a], e.y[b] - e.y[a]);
      };
      index();
      std::vector<double> prev(npairs), t0(npairs, -1), t1(npairs, -1);
      for (int k = 0; k < npairs; ++k) prev[k] = overlap(k);
      for (double t = 0; t < 300.0;) {
        m.advance(h);
        t += h;
        index();
        for (int k = 0; k < npairs; ++k) {
          const double now = overlap(k);
          if (prev[k] <= 0 && now > 0 && t0[k] < 0) t0[k] = t - h * now / (now - prev[k]);
          if (prev[k] > 0 && now <= 0 && t0[k] >= 0 && t1[k] < 0)
            t1[k] = t - h * now / (now - prev[k]);
          prev[k] = now;
        }
      }
      for (int k = 0; k < npairs; ++k) {
        if (t1[k] < 0) throw Error("two_discs: a pair did not separate within 300 s");
        // e = -(v_b - v_a)_after / (v_b - v_a)_before, (v_b - v_a)_before = -1 m/s.
        const double en = e.vx[at[2 * k + 1]] - e.vx[at[2 * k]];
        const double ee = std::fabs(en / e_exact - 1),
                     te = std::fabs((t1[k] - t0[k]) / tc_exact - 1);
        e_mean += ee / npairs;
        tc_mean += te / npairs;
        e_max = std::max(e_max, ee);
        tc_max = std::max(tc_max, te);
      }
    }
    const double med = median(walls);
    std::printf(
        "two_discs,%g,%.6e,%.6e,%ld,%zu,%.9f,%.6e,%.6e,%.9f,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e\n", cfl,
        dt, dt / tc_exact, substeps, n, e_exact, e_mean, e_max, tc_exact, tc_mean, tc_max, med,
        *std::min_element(walls.begin(), walls.end()),
        *std::max_element(walls.begin(), walls.end()), esteps / med);
    std::fflush(stdout);
    std::fprintf(
        stderr,
        "two_discs cfl %g: e error mean %.2e max %.2e, t_c error mean %.2e max %.2e, %.3f s\n", cfl,
        e_mean, e_max, tc_mean, tc_max, med);
  }
}

// ---- T1 Stefan -----------------------------------------------------------------------

void stefan(int repeat) {
  using namespace floes::thermo;
  ZeroLayerParams p;
  p.ocean_mode = OceanHeatFluxMode::Prescribed;  // F_ocn = 0
  const double h0 = 0.2, dT = 20.0, days = 100.0, t_end = days * 86400.0;
  const double exact =
      std::sqrt(h0 * h0 + 2 * p.k_ice * dT * t_end / (p.rho_ice * p.latent_fusion));
  const int columns = 1000;  // columns per timed run, so the time is measurable
  std::printf(
      "case,dt_s,steps,columns,h_100d_m,h_exact_m,rel_error,wall_s_median,wall_s_min,"
      "wall_s_max,column_steps_per_s\n");
  for (double dt : {600.0, 1800.0, 3600.0, 3 * 3600.0, 6 * 3600.0, 43200.0, 86400.0, 2 * 86400.0,
                    5 * 86400.0}) {
    const long steps = std::lround(t_end / dt);
    std::vector<double> walls;
    double h = 0;
    for (int r = 0; r < repeat; ++r) {
      std::vector<ColumnState> cols(columns);
      ColumnForcing f;
      f.s_water = 34.0;
      f.t_water = freezing_temperature(f.s_water);
      f.prescribed_t_surface = true;
      f.t_surface = f.t_water - dT;
      walls.push_back(seconds_of([&] {
        for (auto& c : cols) c = ColumnState{1.0, h0, 0.0, f.t_surface};
        for (long k = 0; k < steps; ++k) {
          for (auto& c : cols) zero_layer_step(p, f, dt, c);
        }
      }));
      h = cols[0].ice_volume;
    }
    const double med = median(walls);
    std::printf(
        "stefan_kernel,%g,%ld,%d,%.9f,%.9f,%.6e,%.6e,%.6e,%.6e,%.6e\n", dt, steps, columns, h,
        exact, std::fabs(h / exact - 1), med, *std::min_element(walls.begin(), walls.end()),
        *std::max_element(walls.begin(), walls.end()), static_cast<double>(steps) * columns / med);
    std::fflush(stdout);
    std::fprintf(stderr, "stefan dt %g: error %.2e, %.4f s\n", dt, std::fabs(h / exact - 1), med);
  }
  // The stefan scene through the Model (surface temperature from the energy balance): the
  // coupling interval sweep against its finest run (no closed form).
  const std::string file =
      write_file("column.txt", "x y r thickness area\n10000 10000 10000 0.2 4e8\n");
  auto run_model = [&](double dt, double& wall) {
    const std::string yaml =
        "grid: {nx: 1, ny: 1, dx: 20 km, dy: 20 km}\n"
        "packing: {kind: file, file: " +
        file +
        "}\n"
        "dynamics: {enabled: false}\ncontact: {model: none}\n"
        "thermo: {model: zero_layer, atmosphere: constant, atm: {sw_down: 0, lw_down: 215, "
        "t_air: 251.15, q_air: 0, snowfall: 0}, ocean: fixed, ocean_temperature: 271.35, "
        "ocean_heat_flux_mode: prescribed, ocean_heat_flux: 0, lateral_melt: false}\n";
    Model m(make_config(yaml));
    const long steps = std::lround(t_end / dt);
    wall = seconds_of([&] {
      for (long k = 0; k < steps; ++k) m.advance(dt);
    });
    return m.elements().ice_volume[0] / m.elements().ice_area[0];
  };
  double wref;
  const double ref = run_model(300.0, wref);
  std::fprintf(stderr, "stefan scene reference (300 s): h = %.6f m\n", ref);
  for (double dt : {600.0, 1800.0, 3600.0, 3 * 3600.0, 6 * 3600.0, 43200.0, 86400.0, 2 * 86400.0,
                    5 * 86400.0}) {
    std::vector<double> walls;
    double h = 0;
    for (int r = 0; r < repeat; ++r) {
      double w;
      h = run_model(dt, w);
      walls.push_back(w);
    }
    const double med = median(walls);
    std::printf("stefan_model,%g,%ld,1,%.9f,%.9f,%.6e,%.6e,%.6e,%.6e,%.6e\n", dt,
                std::lround(t_end / dt), h, ref, std::fabs(h / ref - 1), med,
                *std::min_element(walls.begin(), walls.end()),
                *std::max_element(walls.begin(), walls.end()), std::lround(t_end / dt) / med);
    std::fflush(stdout);
  }
}

// ---- D10 box test with a moving cyclone ---------------------------------------------

// The lattice of scripts/wp_box_cyclone_elements.py: equal discs of radius r on a hexagonal
// lattice centred in the L x L box, h = 0.3 + 0.005 (sin(0.06 x) + sin(0.03 y)), x, y in km.
// Member m > 0 of the spread ensemble: h (1 + 1e-6 sin(k + m)) for element k (a perturbation
// of ~0.3 micrometres, far below any physical uncertainty).
std::string box_cyclone_file(double r, int member = 0) {
  const double L = 512e3, dy = std::sqrt(3.0) * r;
  const int nrows = static_cast<int>(std::floor((L - 2 * r) / dy)) + 1;
  const int ncol = static_cast<int>(std::floor((L - 2 * r) / (2 * r))) + 1;
  const double y0 = 0.5 * (L - (nrows - 1) * dy), x0 = 0.5 * (L - (ncol - 1) * 2 * r);
  std::string rows = "x y r thickness\n";
  char line[160];
  long count = 0;
  for (int k = 0; k < nrows; ++k) {
    const double y = y0 + k * dy;
    for (int c = 0; c < ncol; ++c) {
      const double x = x0 + c * 2 * r + (k % 2 ? r : 0.0);
      if (x > L - r + 1e-9) continue;
      double h = 0.3 + 0.005 * (std::sin(0.06 * x / 1e3) + std::sin(0.03 * y / 1e3));
      if (member > 0) h *= 1.0 + 1e-6 * std::sin(static_cast<double>(count + member));
      ++count;
      std::snprintf(line, sizeof line, "%.3f %.3f %.17g %.9f\n", x, y, r, h);
      rows += line;
    }
  }
  return write_file("box_cyclone_r" + std::to_string(static_cast<int>(r)) + "_m" +
                        std::to_string(member) + ".txt",
                    rows);
}

struct BoxFields {
  std::vector<double> conc, vol, speed;  // on the 8 km grid: 1, m (volume / cell area), m s-1
  StrainRateFields strain;  // the kBoxWindows 6-hour means of day 2 one after the other, s-1
  DeformationStats stats;   // of all kBoxWindows x 4096 cells together
};

// The deformation statistics are those of the 6-hourly history records of day 2 (the
// scene's io.history.interval): the ice velocity averaged over each 6 hours, weighted by the
// concentration as the history's siu, siv, u_mean = sum_k c_k u_k / sum_k c_k over the
// hourly coupling steps k of the window (cells with ice in none of them have no velocity);
// the strain rates of each of the 4 records, and the statistics of their cells together.
// The instantaneous velocity of the frictional pack fluctuates at the element scale (the
// ice-speed column) and its gradients more so.
constexpr int kBoxWindowHours = 6;
constexpr int kBoxWindows = 4;  // hours 24-30, 30-36, 36-42, 42-48
const DeformationGrid kBoxGrid{64, 64, 8e3, 8e3};

BoxFields box_cyclone_run(double r, double cfl, int member, double kn, double& wall,
                          long& substeps, std::size_t& n, double& esteps) {
  char yaml[2048];
  std::snprintf(yaml, sizeof yaml,
                "grid: {nx: 64, ny: 64, dx: 8 km, dy: 8 km}\n"
                "packing: {kind: file, file: %s}\n"
                "walls: {left: {enabled: true}, right: {enabled: true}, bottom: {enabled: true}, "
                "top: {enabled: true}, kn: %.17g, damping_ratio: 0.5, mu: 0.5}\n"
                "thermo: {model: none}\n"
                "forcing: {wind: {kind: cyclone, center: [256 km, 256 km], center_velocity: "
                "[51.2 km/day, 51.2 km/day], speed_scale: 30, s0: 1e-5, decay_radius: 100 km, "
                "convergence_angle: 72}, ocean: {kind: gyre, gyre_speed: 0.01}}\n"
                "dynamics: {coriolis: f_plane, latitude: 90, tilt: none, cfl: %.17g}\n"
                "contact: {model: hooke, hooke: {kn: %.17g, damping_ratio: 0.5, mu: 0.5}}\n",
                box_cyclone_file(r, member).c_str(), kn, cfl, kn);
  Model m(make_config(yaml));
  const std::size_t ncell = static_cast<std::size_t>(kBoxGrid.nx) * kBoxGrid.ny;
  std::vector<double> su(ncell, 0.0), sv(ncell, 0.0), sc(ncell, 0.0);
  BoxFields f;
  double diag_s = 0;  // time spent on the means and strain rates (not counted in the wall time)
  wall = seconds_of([&] {
    for (int k = 0; k < 48; ++k) {
      m.advance(3600.0);
      if (k < 48 - kBoxWindows * kBoxWindowHours) continue;
      diag_s += seconds_of([&] {
        const GridIceState& g = m.grid_ice();
        if (g.concentration.size() != ncell || g.u.size() != ncell || g.v.size() != ncell)
          throw Error("wp_bench box_cyclone: the gridded ice state has " +
                      std::to_string(g.u.size()) + " cells, expected " + std::to_string(ncell));
        for (std::size_t c = 0; c < ncell; ++c) {
          const double a = g.concentration[c];
          if (!(a > 0.0) || !std::isfinite(g.u[c]) || !std::isfinite(g.v[c])) continue;
          su[c] += a * g.u[c];
          sv[c] += a * g.v[c];
          sc[c] += a;
        }
        if ((k + 1) % kBoxWindowHours != 0) return;
        const double nan = std::numeric_limits<double>::quiet_NaN();
        for (std::size_t c = 0; c < ncell; ++c) {
          su[c] = sc[c] > 0 ? su[c] / sc[c] : nan;
          sv[c] = sc[c] > 0 ? sv[c] / sc[c] : nan;
        }
        const StrainRateFields w = strain_rate_invariants(kBoxGrid, su, sv);
        f.strain.divergence.insert(f.strain.divergence.end(), w.divergence.begin(),
                                   w.divergence.end());
        f.strain.shear.insert(f.strain.shear.end(), w.shear.begin(), w.shear.end());
        f.strain.total.insert(f.strain.total.end(), w.total.begin(), w.total.end());
        su.assign(ncell, 0.0);
        sv.assign(ncell, 0.0);
        sc.assign(ncell, 0.0);
      });
    }
  });
  wall -= diag_s;
  f.stats = deformation_statistics(f.strain, DeformationStatsParams{});
  substeps = m.stats().substeps;
  esteps = m.stats().element_substeps;
  n = m.elements().size();
  const GridIceState& g = m.grid_ice();
  const std::size_t nc = g.concentration.size();
  for (std::size_t c = 0; c < nc; ++c) {
    f.conc.push_back(g.concentration[c]);
    f.vol.push_back(g.ice_volume[c] / (8e3 * 8e3));
    const double u = std::isfinite(g.u[c]) ? g.u[c] : 0.0, v = std::isfinite(g.v[c]) ? g.v[c] : 0.0;
    f.speed.push_back(std::hypot(u, v));
  }
  return f;
}

double rel_l2(const std::vector<double>& a, const std::vector<double>& ref) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    num += (a[i] - ref[i]) * (a[i] - ref[i]);
    den += ref[i] * ref[i];
  }
  return std::sqrt(num / den);
}

// Relative L2 over the cells defined in both fields.
double rel_l2_defined(const std::vector<double>& a, const std::vector<double>& ref) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(a[i]) || !std::isfinite(ref[i])) continue;
    num += (a[i] - ref[i]) * (a[i] - ref[i]);
    den += ref[i] * ref[i];
  }
  return den > 0 ? std::sqrt(num / den) : std::numeric_limits<double>::quiet_NaN();
}

double rel_diff(double a, double ref) {
  return std::fabs(a - ref) / std::fabs(ref);
}

void dump_strain(const std::string& dir, const std::string& name, double r, double cfl, int member,
                 const StrainRateFields& f) {
  char path[512];
  std::snprintf(path, sizeof path, "%s/d10_%s_r%d_cfl%g_m%d.csv", dir.c_str(), name.c_str(),
                static_cast<int>(r), cfl, member);
  std::FILE* out = std::fopen(path, "w");
  if (!out) throw Error(std::string("wp_bench: cannot write ") + path + " (--dump DIR must exist)");
  std::fprintf(out, "record_end_h,i,j,divergence_per_day,shear_per_day,total_per_day\n");
  const std::size_t ncell = static_cast<std::size_t>(kBoxGrid.nx) * kBoxGrid.ny;
  for (std::size_t c = 0; c < f.total.size(); ++c) {
    if (!std::isfinite(f.total[c])) continue;
    const std::size_t rec = c / ncell, cell = c % ncell;
    std::fprintf(out, "%d,%zu,%zu,%.9e,%.9e,%.9e\n",
                 48 - (kBoxWindows - 1 - static_cast<int>(rec)) * kBoxWindowHours,
                 cell % kBoxGrid.nx, cell / kBoxGrid.nx, 86400 * f.divergence[c],
                 86400 * f.shear[c], 86400 * f.total[c]);
  }
  std::fclose(out);
}

void box_cyclone(const std::string& only, const std::string& dump) {
  // Element-size sweep at cfl 0.15 (reference: the finest, r = 2.83 km), then a cfl sweep
  // at r = 8 km (reference: cfl 0.01), then the spread of runs that differ only by a 1e-6
  // relative perturbation of the initial thickness (members 1, 2 against member 0) at
  // r = 8, 4 and 2.83 km (cfl 0.15) and at the cfl reference: the sensitivity floor below
  // which a difference means nothing.
  // Single runs (each is seconds to a minute).
  std::printf(
      "case,radius_m,cfl,member,elements,substeps,siconc_rel_l2,sivol_rel_l2,sispeed_rel_l2,"
      "wall_s,element_steps_per_s,"
      "def_cells,def_mean_per_day,def_mean_div_per_day,def_mean_shear_per_day,lkf_fraction,"
      "tail_cells,tail_exponent,def_mean_rel_err,lkf_fraction_rel_err,tail_exponent_rel_err,"
      "def_total_rel_l2,kn_n_per_m\n");
  struct Case {
    double r, cfl;
    int member;
    double kn = 1e7;  // contact and wall stiffness, N m-1 (the scene's)
  };
  struct Row {
    Case k;
    double wall, esteps;
    long sub;
    std::size_t n;
    BoxFields f;
  };
  auto sweep = [&](const char* name, const std::vector<Case>& cases) {
    std::vector<Row> rows;
    for (const Case& k : cases) {
      Row row{k, 0, 0, 0, 0, {}};
      row.f = box_cyclone_run(k.r, k.cfl, k.member, k.kn, row.wall, row.sub, row.n, row.esteps);
      std::fprintf(stderr,
                   "%s r %g cfl %g member %d: %zu elements, %.1f s, <eps> %.4f day-1, "
                   "LKF %.3f, alpha %.3f\n",
                   name, k.r, k.cfl, k.member, row.n, row.wall, 86400 * row.f.stats.mean_total,
                   row.f.stats.lkf_fraction, row.f.stats.tail_exponent);
      if (!dump.empty()) dump_strain(dump, name, k.r, k.cfl, k.member, row.f.strain);
      rows.push_back(std::move(row));
    }
    const BoxFields& ref = rows.back().f;  // the last case is the reference
    for (const Row& row : rows) {
      const DeformationStats& d = row.f.stats;
      std::printf(
          "%s,%g,%g,%d,%zu,%ld,%.6e,%.6e,%.6e,%.6e,%.6e,%zu,%.6e,%.6e,%.6e,%.6e,%zu,%.6e,"
          "%.6e,%.6e,%.6e,%.6e,%g\n",
          name, row.k.r, row.k.cfl, row.k.member, row.n, row.sub, rel_l2(row.f.conc, ref.conc),
          rel_l2(row.f.vol, ref.vol), rel_l2(row.f.speed, ref.speed), row.wall,
          row.esteps / row.wall, d.cells, 86400 * d.mean_total, 86400 * d.mean_divergence,
          86400 * d.mean_shear, d.lkf_fraction, d.tail_cells, d.tail_exponent,
          rel_diff(d.mean_total, ref.stats.mean_total),
          rel_diff(d.lkf_fraction, ref.stats.lkf_fraction),
          rel_diff(d.tail_exponent, ref.stats.tail_exponent),
          rel_l2_defined(row.f.strain.total, ref.strain.total), row.k.kn);
    }
    std::fflush(stdout);
  };
  if (only.empty() || only == "radius")
    sweep("box_cyclone_radius",
          {{8000, 0.15, 0}, {5657, 0.15, 0}, {4000, 0.15, 0}, {2828, 0.15, 0}});
  if (only.empty() || only == "cfl")
    sweep("box_cyclone_cfl", {{8000, 0.5, 0},
                              {8000, 0.3, 0},
                              {8000, 0.15, 0},
                              {8000, 0.05, 0},
                              {8000, 0.02, 0},
                              {8000, 0.01, 0}});
  if (only.empty() || only == "kn")  // stiffness (contacts and walls), r = 8 km, cfl 0.15
    sweep("box_cyclone_kn", {{8000, 0.15, 0, 1e6},
                             {8000, 0.15, 0, 3e6},
                             {8000, 0.15, 0, 1e7},
                             {8000, 0.15, 0, 3e7},
                             {8000, 0.15, 0, 1e8}});
  if (only.empty() || only == "spread") {
    for (const auto& [r, cfl] : std::vector<std::pair<double, double>>{
             {8000, 0.15}, {4000, 0.15}, {2828, 0.15}, {8000, 0.01}}) {
      char name[96];
      std::snprintf(name, sizeof name, "box_cyclone_spread_r%d_cfl%g", static_cast<int>(r), cfl);
      sweep(name, {{r, cfl, 1}, {r, cfl, 2}, {r, cfl, 0}});
    }
  }
}

// ---- D4 bonded pair through the Model ---------------------------------------------------

// configs/bonded_pair.yaml's pair (r = 500 m, 1 m ice, direct calibration, E = 1e9 Pa, no
// damping): the left disc fixed, the right one leaving at v0. Closed form (PHYSICS §4): the
// bond force F = k_n L s with k_n L = E h_b L / l0 = 1e9 N/m, omega = sqrt(k_n L / m).
//  - tension to failure (v0 = 1 m/s): failure at the stretch s_f = sigma_t0 h_b / k_n = 0.5 m,
//    t_f = asin(s_f omega / v0) / omega, exit speed sqrt(v0^2 - (omega s_f)^2); the measured
//    break time is the end of the last sub-step that changes the disc's velocity, and
//    break_step_offset = (t_break - t_f) / dt lies in [0, 1) when the bond breaks on the
//    sub-step during which the exact stretch passes s_f;
//  - elastic (v0 = 0.3 m/s, sigma_t0 raised so nothing breaks): the stretch s(t) =
//    (v0 / omega) sin(omega t); error: largest |s - s_exact| over 5 periods / amplitude (the
//    force error, F being linear in s) and the amplitude error.
void bonded_pair(int repeat) {
  const double r = 500.0, h = 1.0, area = kPi * r * r, m = kRhoIce * h * area;
  const double knL = 1e9 * h * (2 * r) / (2 * r);  // E h_b L / l0, N m-1
  const double omega = std::sqrt(knL / m);
  std::printf(
      "case,cfl,dt_s,omega_dt,substeps,t_fail_exact_s,t_fail_rel_error,break_step_offset,"
      "exit_speed_exact,"
      "exit_speed_rel_error,stretch_max_rel_error,amplitude_rel_error,wall_s_median,"
      "wall_s_min,wall_s_max\n");
  auto yaml_for = [&](double v0, double sigma_t0, double cfl) {
    const std::string file = write_file(
        "bonded_pair_" + std::to_string(static_cast<int>(v0 * 1000)) + ".txt",
        "x y r thickness vx kind area\n2000 2000 500 1.0 0 fixed 785398.1633974483\n"
        "3000 2000 500 1.0 " + std::to_string(v0) + " mobile 785398.1633974483\n");
    char yaml[1400];
    std::snprintf(yaml, sizeof yaml,
                  "grid: {nx: 8, ny: 4, dx: 1 km, dy: 1 km}\n"
                  "packing: {kind: file, file: %s}\n"
                  "thermo: {model: none}\n"
                  "contact: {model: hopkins, hopkins: {initial_bonds: gap, bond_gap: 0.01, "
                  "calibration: direct, E: 1e9, nu: 0.3, sigma_t0: %.17g, sigma_c0: 2.5e9, "
                  "zeta_b: 0, zeta_c: 0.2, failure: true}}\n"
                  "dynamics: {coriolis: none, ocean_drag: false, cfl: %.17g, max_substep: 1e6}\n",
                  file.c_str(), sigma_t0, cfl);
    return std::string(yaml);
  };
  const double v0 = 1.0, s_f = 5e5 * h / 1e6;  // k_n = E h_b / l0 = 1e6 N m-2
  const double t_f = std::asin(s_f * omega / v0) / omega;
  const double exit = std::sqrt(v0 * v0 - omega * omega * s_f * s_f);
  const double v_el = 0.3, amp = v_el / omega, periods = 5;
  for (double cfl : {0.005, 0.01, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.5}) {
    // Failure run: one sub-step per advance, until the bond is gone, then 2 s more.
    double t_fail = -1, speed = 0, dt = 0;
    std::vector<double> walls;
    long sub = 0;
    for (int rep = 0; rep < repeat; ++rep) {
      Model mf(make_config(yaml_for(v0, 5e5, cfl)));
      dt = mf.stable_substep();
      std::size_t j = mf.elements().is_fixed(0) ? 1 : 0;
      // The break step: the last sub-step that changes the free disc's velocity (nothing
      // acts on it once the bond is gone: no drag, no wind, no contact).
      walls.push_back(seconds_of([&] {
        double t = 0, v_prev = mf.elements().vx[j];
        while (t < t_f + 2.0) {
          mf.advance(dt);
          t += dt;
          if (std::fabs(mf.elements().vx[j] - v_prev) > 1e-12) t_fail = t;
          v_prev = mf.elements().vx[j];
        }
      }));
      if (mf.hopkins()->bonds().count_intact() != 0)
        throw Error("bonded_pair: the bond did not break within t_f + 2 s");
      j = mf.elements().is_fixed(0) ? 1 : 0;
      speed = std::hypot(mf.elements().vx[j], mf.elements().vy[j]);
      sub = mf.stats().substeps;
    }
    // Elastic run: the stretch against the closed form at every sub-step.
    double err = 0, smax = 0;
    {
      Model me(make_config(yaml_for(v_el, 5e9, cfl)));
      const double dte = me.stable_substep();
      double t = 0;
      while (t < periods * 2 * kPi / omega) {
        me.advance(dte);
        t += dte;
        const ElementStore& e = me.elements();
        const double s = std::hypot(e.x[1] - e.x[0], e.y[1] - e.y[0]) - 2 * r;
        err = std::max(err, std::fabs(s - amp * std::sin(omega * t)));
        smax = std::max(smax, s);
      }
    }
    const double med = median(walls);
    std::printf("bonded_pair,%g,%.6e,%.6e,%ld,%.9f,%.6e,%.6f,%.9f,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e\n",
                cfl, dt, omega * dt, sub, t_f, std::fabs(t_fail - t_f) / t_f, (t_fail - t_f) / dt,
                exit,
                std::fabs(speed / exit - 1), err / amp, std::fabs(smax / amp - 1), med,
                *std::min_element(walls.begin(), walls.end()),
                *std::max_element(walls.begin(), walls.end()));
    std::fflush(stdout);
    std::fprintf(stderr,
                 "bonded_pair cfl %g: omega dt %.3f, t_fail error %.2e, exit speed error %.2e, "
                 "stretch error %.2e\n",
                 cfl, omega * dt, std::fabs(t_fail - t_f) / t_f, std::fabs(speed / exit - 1),
                 err / amp);
  }
}

// ---- arctic_basin: element size, sub-step and stiffness against the finest run ----------

struct ArcticFields {
  std::vector<double> conc, thick;  // siconc (1) and sithick (m, 0 where siconc = 0)
};

// configs/arctic_basin.yaml through the Model from 1 January for `days` days, on its 50 km
// grid, with the element radius r (packing, new elements), dynamics.cfl and the bond and
// contact modulus E; no output.
ArcticFields arctic_run(const std::string& config, double days, double r, double cfl, double E,
                        double& wall, double& cpu, long& substeps, std::size_t& n,
                        double& esteps) {
  Config c = Config::from_file(driver_schema(), config);
  char buf[128];
  std::snprintf(buf, sizeof buf, "packing.radius=%.17g", r);
  c.set_override(buf);
  // Coast elements of half the element radius (as the scene: ridged, shrunk elements must
  // not pass the coast lattice's holes).
  std::snprintf(buf, sizeof buf, "coast.radius=%.17g", 0.5 * r);
  c.set_override(buf);
  // New elements from frazil: the element radius, but small enough to fit a cell (0.36 dx).
  std::snprintf(buf, sizeof buf, "thermo.new_element_radius=%.17g",
                std::min(r, 0.36 * c.get_double("grid.dx")));
  c.set_override(buf);
  std::snprintf(buf, sizeof buf, "dynamics.cfl=%.17g", cfl);
  c.set_override(buf);
  std::snprintf(buf, sizeof buf, "contact.hopkins.E=%.17g", E);
  c.set_override(buf);
  const double dt = c.get_double("run.coupling_interval");
  Model m(c);
  const long steps = std::lround(days * 86400.0 / dt);
  const std::clock_t c0 = std::clock();
  wall = seconds_of([&] {
    for (long k = 0; k < steps; ++k) m.advance(dt);
  });
  cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;  // this process's CPU time
  substeps = m.stats().substeps;
  esteps = m.stats().element_substeps;
  n = m.elements().size();
  const GridIceState& g = m.grid_ice();
  ArcticFields f;
  for (std::size_t k = 0; k < g.concentration.size(); ++k) {
    if (!m.grid().is_ocean(k)) continue;
    f.conc.push_back(g.concentration[k]);
    f.thick.push_back(g.ice_area[k] > 0 ? g.ice_volume[k] / g.ice_area[k] : 0.0);
  }
  return f;
}

void arctic_basin(const std::string& config, double days, const std::string& only) {
  // Reference: the finest run, r = 17.7 km at cfl 0.15, E = 1e8 Pa (the scene's settings
  // but the element size; r = 12.5 km costs ~8x the 25 km run and is left out to keep the
  // sweep within half an hour on a shared 2-core machine). Sweeps: element radius at cfl
  // 0.15; cfl at r = 25 km; modulus E at r = 25 km, cfl 0.15. Errors against the reference
  // in every row; the *_own columns of the cfl and E rows are against the r = 25 km,
  // cfl 0.15, E = 1e8 run (the same elements: what the sub-step or the modulus alone changes).
  std::printf(
      "case,radius_m,cfl,E_Pa,days,elements,substeps,siconc_rel_l2,sithick_rel_l2,"
      "siconc_rel_l2_own,sithick_rel_l2_own,wall_s,cpu_s,sypd,sypd_cpu,element_steps_per_s\n");
  struct Case {
    const char* sweep;
    double r, cfl, E;
  };
  const Case ref{"reference", 17678, 0.15, 1e8};
  const std::vector<Case> cases = {
      {"radius", 50000, 0.15, 1e8}, {"radius", 35355, 0.15, 1e8}, {"radius", 25000, 0.15, 1e8},
      {"cfl", 25000, 0.5, 1e8},     {"cfl", 25000, 0.3, 1e8},     {"E", 25000, 0.15, 3e7},
      {"E", 25000, 0.15, 3e8}};
  auto row = [&](const Case& k, const ArcticFields& f, const ArcticFields& rf,
                 const ArcticFields& own, double wall, double cpu, long sub, std::size_t n,
                 double es) {
    const double sypd = days / 365.0 / (wall / 86400.0), sypd_cpu = days / 365.0 / (cpu / 86400.0);
    std::printf("arctic_%s,%g,%g,%g,%g,%zu,%ld,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e\n",
                k.sweep, k.r, k.cfl, k.E, days, n, sub, rel_l2(f.conc, rf.conc),
                rel_l2(f.thick, rf.thick), rel_l2(f.conc, own.conc), rel_l2(f.thick, own.thick),
                wall, cpu, sypd, sypd_cpu, es / wall);
    std::fflush(stdout);
    std::fprintf(stderr,
                 "arctic %s r %g cfl %g E %g: siconc %.2e sithick %.2e, %.1f s (cpu %.1f s), "
                 "%.1f SYPD (cpu %.1f)\n",
                 k.sweep, k.r, k.cfl, k.E, rel_l2(f.conc, rf.conc), rel_l2(f.thick, rf.thick),
                 wall, cpu, sypd, sypd_cpu);
  };
  double wall, cpu, es;
  long sub;
  std::size_t n;
  const ArcticFields rf = arctic_run(config, days, ref.r, ref.cfl, ref.E, wall, cpu, sub, n, es);
  row(ref, rf, rf, rf, wall, cpu, sub, n, es);
  ArcticFields base;  // r = 25 km, cfl 0.15, E = 1e8
  for (const Case& k : cases) {
    if (!only.empty() && only != k.sweep) continue;
    const ArcticFields f = arctic_run(config, days, k.r, k.cfl, k.E, wall, cpu, sub, n, es);
    if (k.r == 25000 && k.cfl == 0.15 && k.E == 1e8) base = f;
    const bool own = std::string(k.sweep) != "radius" && !base.conc.empty();
    row(k, f, rf, own ? base : rf, wall, cpu, sub, n, es);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: wp_bench free_drift|two_discs|stefan|bonded_pair [--repeat N]\n"
                 "       wp_bench box_cyclone [--only radius|cfl|kn|spread] [--dump DIR]\n"
                 "       wp_bench arctic_basin [--config configs/arctic_basin.yaml] "
                 "[--days 4] [--only radius|cfl|E]\n");
    return 2;
  }
  const std::string which = argv[1];
  int repeat = 3;
  std::string config = "configs/arctic_basin.yaml", only, dump;
  double days = 4;
  for (int i = 2; i + 1 < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat") repeat = std::max(1, std::atoi(argv[i + 1]));
    if (a == "--config") config = argv[i + 1];
    if (a == "--days") days = std::atof(argv[i + 1]);
    if (a == "--only") only = argv[i + 1];
    if (a == "--dump") dump = argv[i + 1];
  }
  try {
    if (which == "free_drift")
      free_drift(repeat);
    else if (which == "two_discs")
      two_discs(repeat);
    else if (which == "stefan")
      stefan(repeat);
    else if (which == "box_cyclone")
      box_cyclone(only, dump);
    else if (which == "bonded_pair")
      bonded_pair(repeat);
    else if (which == "arctic_basin")
      arctic_basin(config, days, only);
    else {
      std::fprintf(stderr,
                   "wp_bench: unknown case '%s' (free_drift, two_discs, stefan, bonded_pair, box_cyclone, "
                   "arctic_basin)\n",
                   which.c_str());
      return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wp_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
