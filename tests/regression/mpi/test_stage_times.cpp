// Model::stage_times(): the per-stage wall-clock times add up to the time spent in
// Model::advance (within the clock reads between stages) and are charged to the stages that
// ran: no thermodynamics time without thermodynamics.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "core/config.hpp"
#include "driver/run_loop.hpp"
#include "model/model.hpp"

using namespace floes;

TEST(StageTimes, SumToTheAdvanceTimeAndFollowTheStages) {
  const Schema schema = build_schema();
  Config cfg =
      Config::from_file(schema, FLOES_SOURCE_DIR "/tests/regression/mpi/thermo_scene.yaml");
  Model m(cfg);
  // The share outside the stages is taken as the best of a few tries: a preemption between
  // two stages' clock reads (this runs ~5 ms a try on a shared machine) can only lower it.
  double best_share = 0.0;
  for (int attempt = 0; attempt < 5 && best_share <= 0.95; ++attempt) {
    m.reset_stage_times();  // this try's steps only (not the constructor's first remap)
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < 4; ++k) m.advance(3 * 3600.0);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const StageTimes& t = m.stage_times();
    for (double v :
         {t.import, t.forcing, t.thermo, t.neighbors, t.forces, t.integrate, t.remap, t.export_}) {
      EXPECT_GE(v, 0.0);
    }
    EXPECT_GT(t.thermo, 0.0);
    EXPECT_GT(t.forces, 0.0);
    EXPECT_GT(t.integrate, 0.0);
    EXPECT_GT(t.remap, 0.0);
    EXPECT_LE(t.total(), wall);
    best_share = std::max(best_share, t.total() / wall);
  }
  EXPECT_GT(best_share, 0.95);  // nothing of substance outside the stages
  m.reset_stage_times();
  EXPECT_EQ(m.stage_times().total(), 0.0);
  m.advance(3 * 3600.0);
  EXPECT_GT(m.stage_times().total(), 0.0);

  Config dry =
      Config::from_file(schema, FLOES_SOURCE_DIR "/tests/regression/mpi/thermo_scene.yaml");
  dry.set_override("thermo.model=none");
  dry.set_override("contact.model=none");
  Model d(dry);
  d.advance(3 * 3600.0);
  EXPECT_EQ(d.stage_times().thermo, 0.0);
}
