// R1 (VERIFICATION.md) for the lab-scene walls: configs/uniaxial_tension.yaml (a bonded plate
// held by two glued walls that move apart) for 2 N coupling steps in one go, and N steps,
// a restart file, a fresh Model restored from it and N more steps. Asserted: the restart
// files at the end are equal entry for entry, bit for bit (element state, bonds, wall
// positions, velocities, reactions and glued sets), and the right wall's reaction after
// each of the last N steps is the same double. And the glued sets matter: a state whose
// glued sets are emptied (glue_ready 0) re-glues the discs at their stretched distances on
// the next pass, and the reaction differs from the first step on.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "driver/run_loop.hpp"
#include "io/restart.hpp"
#include "model/model.hpp"

namespace fs = std::filesystem;
using namespace floes;

namespace {

constexpr int kHalf = 10;      // coupling steps before and after the restart
constexpr double kStep = 2.0;  // s, the scene's run.coupling_interval

Config scene() {
  static const Schema schema = build_schema();
  return Config::from_file(schema, FLOES_SOURCE_DIR "/configs/uniaxial_tension.yaml");
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// The right wall's reaction after each of kHalf steps from the restart file `path`, with
// `edit` applied to the state first.
template <class Edit>
std::vector<double> continue_from(const Config& cfg, const std::string& path, Edit edit,
                                  StateBundle* end = nullptr);

std::size_t right_wall(const Model& m) {
  for (std::size_t k = 0; k < m.walls().size(); ++k)
    if (m.walls()[k].side == "right") return k;
  ADD_FAILURE() << "the scene has no right wall";
  return 0;
}

template <class Edit>
std::vector<double> continue_from(const Config& cfg, const std::string& path, Edit edit,
                                  StateBundle* end) {
  StateBundle state = read_restart(path);
  edit(state);
  Model c(cfg);
  c.restore_state(state);
  const std::size_t rw = right_wall(c);
  std::vector<double> force;
  for (int k = 0; k < kHalf; ++k) {
    c.advance(kStep);
    force.push_back(c.walls()[rw].force_x);
  }
  if (end) c.save_state(*end);
  return force;
}

}  // namespace

TEST(RestartWalls, GluedPullingWallsContinueBitForBit) {
  fs::create_directories("restart_walls_out");
  const std::string mid = "restart_walls_out/mid.nc", end_a = "restart_walls_out/a.nc",
                    end_c = "restart_walls_out/c.nc";
  const Config cfg = scene();

  // A: 2 N steps in one go.
  std::vector<double> force_a;
  {
    Model a(cfg);
    const std::size_t rw = right_wall(a);
    for (int k = 0; k < 2 * kHalf; ++k) {
      a.advance(kStep);
      if (k >= kHalf) force_a.push_back(a.walls()[rw].force_x);
    }
    // The scene exercises what the restart must carry: glued discs on both walls (the first
    // disc of each of the 20 rows), walls that moved, a plate in tension.
    for (const Wall& w : a.walls()) {
      EXPECT_TRUE(w.glue_ready) << w.side;
      EXPECT_EQ(w.glued_id.size(), 20u) << w.side;
    }
    EXPECT_NEAR(a.walls()[rw].position, -4000.0 - 2 * kHalf * kStep * 5e-3, 1e-9);
    EXPECT_LT(force_a.back(), 0.0);  // the plate pulls the right wall inward (-x)
    StateBundle s;
    a.save_state(s);
    write_restart(end_a, s);
  }
  // B: N steps and a restart file.
  {
    Model b(cfg);
    for (int k = 0; k < kHalf; ++k) b.advance(kStep);
    StateBundle s;
    b.save_state(s);
    write_restart(mid, s);
  }
  // C: a fresh Model from the same configuration, restored, N more steps.
  StateBundle sc;
  const std::vector<double> force_c = continue_from(
      cfg, mid, [](StateBundle&) {}, &sc);
  write_restart(end_c, sc);
  // D: the same with the glued sets emptied (as if the state did not hold them).
  const std::vector<double> force_d = continue_from(cfg, mid, [](StateBundle& s) {
    for (auto& v : s.integers.at("wall.glue_ready")) v = 0;
    for (auto& v : s.integers.at("wall.glued_count")) v = 0;
    s.integers.at("wall.glued_id").clear();
    s.integers.at("wall.glued_at").clear();
    s.reals.at("wall.glued_d0").clear();
  });
  ASSERT_EQ(force_d.size(), force_a.size());
  for (std::size_t k = 0; k < force_d.size(); ++k)
    EXPECT_NE(force_d[k], force_a[k]) << "step " << kHalf + k + 1 << " after a re-glue";
  std::printf(
      "re-glued at the restart: right-wall F_x %.6e N after the first step, %.6e N "
      "in one go\n",
      force_d.front(), force_a.front());
  for (std::size_t k = 0; k < force_a.size(); ++k)
    std::printf("step %zu: right-wall F_x %.17g N (in one go), %.17g N (restarted)\n",
                kHalf + k + 1, force_a[k], force_c[k]);
  EXPECT_TRUE(same_bits(force_a, force_c))
      << "right-wall reaction after the restart: " << force_c.front() << " N, in one go "
      << force_a.front() << " N";
  const StateBundle ra = read_restart(end_a), rc = read_restart(end_c);
  EXPECT_EQ(ra.texts, rc.texts);
  EXPECT_EQ(ra.integers, rc.integers);
  ASSERT_EQ(ra.reals.size(), rc.reals.size());
  for (const auto& [name, v] : ra.reals) {
    const auto it = rc.reals.find(name);
    ASSERT_NE(it, rc.reals.end()) << name;
    EXPECT_TRUE(same_bits(v, it->second)) << name;
  }
  for (const char* name : {"wall.glued_id", "wall.glued_count", "wall.glue_ready"})
    EXPECT_EQ(ra.integers.at(name), rc.integers.at(name)) << name;
  EXPECT_EQ(ra.reals.at("wall.glued_d0").size(), 40u);
}
