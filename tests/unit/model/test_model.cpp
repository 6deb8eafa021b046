// Model: the documented order of a coupling step, sub-stepping from the stable step, free
// drift through the whole configuration path (D1 at scene level), momentum conservation of
// contacts, the instability guard.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "core/config.hpp"
#include "core/error.hpp"
#include "model/model.hpp"

using namespace floes;

namespace {

std::string temp_file(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

Config make_config(const std::string& yaml) {
  return Config::from_yaml(Model::schema(), yaml, "test.yaml");
}

// A 200 km box without land holding the elements of an element file; no thermodynamics
// unless `extra` asks for it.
std::string scene(const std::string& element_file, const std::string& extra) {
  const bool thermo = extra.find("thermo:") != std::string::npos;
  return std::string(thermo ? "" : "thermo: {model: none}\n") +
         "grid: {nx: 10, ny: 10, dx: 20 km, dy: 20 km}\n"
         "packing: {kind: file, file: " + element_file + "}\n" + extra;
}

}  // namespace

TEST(Model, CouplingStepOrderIsTheDocumentedOne) {
  const std::string f = temp_file("one.txt", "x y r thickness\n100e3 100e3 5e3 1.0\n");
  Model m(make_config(scene(f, "contact: {model: none}\n")));
  m.advance(3600.0);
  const std::vector<Stage> expected = {Stage::Import,   Stage::SampleForcing, Stage::Thermodynamics,
                                       Stage::Dynamics, Stage::Remap,         Stage::Export};
  EXPECT_EQ(m.last_stages(), expected);
  EXPECT_DOUBLE_EQ(m.time(), 3600.0);
}

TEST(Model, FreeDriftThroughTheConfiguration) {
  // D1: one 2 m thick element, 10 m/s wind, no current, f-plane at 80 N.
  const std::string f = temp_file("drift.txt", "x y r thickness\n100e3 100e3 5e3 2.0\n");
  Model m(make_config(scene(f,
                            "contact: {model: none}\n"
                            "forcing: {wind: {kind: uniform, u: 10 m/s, v: 0}}\n"
                            "dynamics: {coriolis: f_plane, latitude: 80, max_substep: 600 s}\n"
                            "domain: {periodic_x: true, periodic_y: true}\n")));
  for (int h = 0; h < 5 * 24; ++h) m.advance(3600.0);
  const double vx = m.elements().vx[0], vy = m.elements().vy[0];
  const double rho_h = 917.0 * 2.0, f_cor = 2 * 7.292e-5 * std::sin(80.0 * M_PI / 180.0);
  const double tau = 1.3 * 1.2e-3 * 100.0, rc = 1026.0 * 5.5e-3;
  double lo = 0, hi = 5;
  for (int it = 0; it < 200; ++it) {
    const double s = 0.5 * (lo + hi);
    (s * std::hypot(rc * s, rho_h * f_cor) > tau ? hi : lo) = s;
  }
  const double speed = 0.5 * (lo + hi), angle = std::atan2(rho_h * f_cor, rc * speed);
  EXPECT_NEAR(std::hypot(vx, vy) / speed, 1.0, 0.005);
  EXPECT_NEAR(-std::atan2(vy, vx) / angle, 1.0, 0.005);
  EXPECT_EQ(m.stats().last_substeps, 6);  // 3600 s in sub-steps of at most 600 s
}

TEST(Model, SubstepsFollowTheStableStep) {
  const std::string f = temp_file("pair.txt",
                                  "x y r thickness vx\n90e3 100e3 5e3 1.0 0.5\n"
                                  "110e3 100e3 5e3 1.0 -0.5\n");
  Model m(make_config(scene(f,
                            "contact: {model: hooke, hooke: {kn: 1e8, mu: 0.3}}\n"
                            "dynamics: {ocean_drag: false, coriolis: none, cfl: 0.1}\n")));
  const double mass = m.elements().mass[0];
  const double dt_stable = 0.1 * std::sqrt(0.5 * mass / 1e8);
  EXPECT_NEAR(m.stable_substep() / dt_stable, 1.0, 1e-12);
  m.advance(3600.0);
  EXPECT_EQ(m.stats().last_substeps, static_cast<int>(std::ceil(3600.0 / dt_stable)));
}

TEST(Model, ContactsConserveMomentum) {
  // Two elements collide head-on and obliquely without drag: total momentum is conserved to
  // round-off (pair forces are equal and opposite).
  const std::string f = temp_file("coll.txt",
                                  "x y r thickness vx vy\n95e3 100e3 5e3 1.0 0.3 0.05\n"
                                  "106e3 103e3 4e3 2.0 -0.2 0.0\n");
  Model m(make_config(scene(f,
                            "contact: {model: hooke, hooke: {kn: 1e8, mu: 0.3}}\n"
                            "dynamics: {ocean_drag: false, coriolis: none}\n")));
  auto momentum = [&m](double& px, double& py) {
    px = py = 0;
    for (std::size_t i = 0; i < m.elements().size(); ++i) {
      px += m.elements().mass[i] * m.elements().vx[i];
      py += m.elements().mass[i] * m.elements().vy[i];
    }
  };
  double px0, py0, px1, py1;
  momentum(px0, py0);
  for (int h = 0; h < 12; ++h) m.advance(3600.0);
  momentum(px1, py1);
  const double scale = std::hypot(px0, py0);
  EXPECT_NEAR((px1 - px0) / scale, 0.0, 1e-12);
  EXPECT_NEAR((py1 - py0) / scale, 0.0, 1e-12);
  // They did touch: the velocities changed.
  EXPECT_GT(std::fabs(m.elements().vx[0] - 0.3), 1e-3);
}

TEST(Model, InstabilityIsCaughtWithElementAndPlace) {
  // A sub-step far past the stable limit blows up; the guard stops with id and position.
  const std::string f = temp_file("blow.txt",
                                  "x y r thickness\n95e3 100e3 5e3 1.0\n104e3 100e3 5e3 1.0\n");
  Model m(make_config(scene(f,
                            "contact: {model: hooke, hooke: {kn: 1e12, damping_ratio: 0}}\n"
                            "dynamics: {ocean_drag: false, coriolis: none, cfl: 0.5, "
                            "max_speed: 5 m/s}\n")));
  // Bypass the stable estimate by asking for a huge cfl is not possible (cfl <= 0.5), so the
  // overlap of 1 km with this stiffness simply launches the pair: the guard must fire.
  try {
    m.advance(3600.0);
    FAIL() << "no instability reported";
  } catch (const InstabilityError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("element id"), std::string::npos) << msg;
    EXPECT_NE(msg.find("(x, y)"), std::string::npos) << msg;
  }
}

TEST(Model, UndampedWallReflectsAnElement) {
  // An element hits the fixed left wall head-on; with zero damping and friction it leaves
  // with the speed it came in (restitution 1) and the wall felt the push.
  const std::string f = temp_file("wall.txt", "x y r thickness vx vy\n20e3 100e3 5e3 1.0 -0.5 0.1\n");
  Model m(make_config(scene(f,
                            "contact: {model: none}\n"
                            "walls: {left: {enabled: true}, kn: 1e8, damping_ratio: 0, mu: 0}\n"
                            "dynamics: {ocean_drag: false, coriolis: none, cfl: 0.01}\n")));
  for (int h = 0; h < 24; ++h) m.advance(3600.0);
  EXPECT_NEAR(m.elements().vx[0], 0.5, 1e-5);
  EXPECT_NEAR(m.elements().vy[0], 0.1, 1e-12);  // frictionless: tangential velocity kept
  EXPECT_GT(m.elements().x[0], 20e3);
}

TEST(Model, WallOnAPeriodicSideIsAConfigError) {
  const std::string f = temp_file("wallp.txt", "x y r thickness\n20e3 100e3 5e3 1.0\n");
  try {
    Model m(make_config(scene(f, "contact: {model: none}\ndomain: {periodic_x: true}\n"
                                 "walls: {left: {enabled: true}}\n")));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("walls.left.enabled"), std::string::npos) << e.what();
  }
}

TEST(Model, MassBudgetClosesWithFrazilCreationAndRemoval) {
  // T3 at scene level: dynamics, zero-layer columns, a slab ocean that freezes frazil into new
  // elements under a cold atmosphere, and thin elements melted away by a prescribed ocean heat
  // flux and removed. The ice+snow mass budget closes to 1e-12 every coupling step.
  // Four small elements start below thermo.a_min and are removed at the first step.
  std::string rows = "x y r thickness snow_depth vx area\n";
  for (int k = 0; k < 4; ++k) {
    rows += std::to_string(30e3 + 40e3 * k) + " 40e3 300 0.5 0.01 0.02 5e5\n";
    rows += std::to_string(30e3 + 40e3 * k) + " 160e3 3e3 2.0 0.1 -0.02 1e8\n";
  }
  const std::string f = temp_file("budget.txt", rows);
  Model m(make_config(scene(f,
                            "thermo: {model: zero_layer, ocean: slab, atm: {t_air: 240, lw_down: "
                            "150, snowfall: 1e-5}, ocean_heat_flux_mode: prescribed, "
                            "ocean_heat_flux: 5, h_min_new: 0.01, new_element_radius: 1 km, a_min: 1e6}\n"
                            "contact: {model: hooke, hooke: {kn: 1e4}}\n"
                            "domain: {periodic_x: true, periodic_y: true}\n"
                            "forcing: {wind: {kind: uniform, u: 5, v: 2}}\n")));
  std::size_t created = 0, removed = 0;
  double worst = 0;
  for (int h = 0; h < 48; ++h) {
    m.advance(3600.0);
    const StepBudget& b = m.thermo().budget();
    worst = std::max(worst, b.relative_error());
    created += b.created;
    removed += b.removed_count;
  }
  EXPECT_LE(worst, 1e-12);
  EXPECT_GT(created, 0u);
  EXPECT_EQ(removed, 4u);
  EXPECT_GT(m.thermo().budget().terms.growth_water, 0.0);
}

TEST(Model, MassBudgetClosesToRoundOffForManyElements) {
  // The budget totals are exact sums rounded once, so the residual does not grow with the
  // element count. 2 x 10^5 equal 0.24 km elements (hexagonal packing of the 200 km box)
  // growing under a cold atmosphere: a running sum of their masses is off by ~N eps of the
  // total (the default scene at 10^6 elements failed its 1e-11 check at the first step),
  // the exact totals close to a few eps.
  Model m(
      make_config("grid: {nx: 10, ny: 10, dx: 20 km, dy: 20 km}\n"
                  "packing: {kind: hexagonal, radius: 0.24 km}\n"
                  "ice: {thickness: 1.5 m, snow_depth: 0.1 m}\n"
                  "contact: {model: none}\n"
                  "dynamics: {max_substep: 3600 s}\n"
                  "thermo: {model: zero_layer, ocean: fixed, atm: {t_air: 240, lw_down: 150, "
                  "snowfall: 1e-5}}\n"));
  ASSERT_GT(m.elements().size(), 150000u);
  m.advance(3600.0);
  const StepBudget& b = m.thermo().budget();
  EXPECT_GT(b.terms.growth_bottom, 0.0);
  EXPECT_LE(b.relative_error(), 1e-15) << m.elements().size() << " " << b.relative_error();
}
