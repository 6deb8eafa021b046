// The seasonal cycle of configs/arctic_basin.yaml's thermodynamics (issue 8,
// docs/results/arctic_seasons.md), in a cheap form: the scene's forcing, slab ocean,
// frazil, lateral melt and new elements as shipped, but 100 km elements (new elements of
// 18 km, as the scene) and no dynamics (contact none, no wind, no current), one year from
// 1 January in 3-hour steps (~5 s on one core). Asserted:
//  - every step's ice + snow mass budget closes to 1e-12 relative, and the year's change of
//    the stored mass equals the sum of the named sources and sinks to 1e-12 (T3);
//  - the documented seasonal numbers of this coarse run (arctic_seasons.md, "coarse check"):
//    March mean thickness, the September / March ratio of the mean ice volume (perennial
//    ice: about half survives the summer), the December / January volume ratio.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "core/config.hpp"
#include "driver/run_loop.hpp"
#include "model/model.hpp"

using namespace floes;

namespace {
const Schema schema = build_schema();  // outlives every Config made from it
constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
}  // namespace

TEST(ArcticBasinSeasons, CoarseThermodynamicYear) {
  Config c = Config::from_file(schema, FLOES_SOURCE_DIR "/configs/arctic_basin.yaml");
  for (const char* o :
       {"packing.radius=100000", "coast.radius=50000", "thermo.new_element_radius=18000",
        "contact.model=none", "forcing.wind.kind=none", "forcing.ocean.kind=none"}) {
    c.set_override(o);
  }
  Model m(c);
  const double dt = c.get_double("run.coupling_interval");
  ASSERT_EQ(dt, 10800.0);
  std::array<double, 12> vol{}, area{};
  double worst = 0, mass0 = -1, mass1 = 0, net = 0;
  for (int month = 0; month < 12; ++month) {
    const int steps = kDays[month] * 8;
    for (int k = 0; k < steps; ++k) {
      m.advance(dt);
      const StepBudget& b = m.thermo().budget();
      if (mass0 < 0) mass0 = b.mass_before;
      mass1 = b.mass_after;
      net += b.terms.net_ice() + b.terms.net_snow();
      worst = std::max(worst, b.relative_error());
      const ElementStore& e = m.elements();
      double v = 0, a = 0;
      for (std::size_t i = 0; i < e.size(); ++i) {
        if (e.is_fixed(i)) continue;
        v += e.ice_volume[i];
        a += e.ice_area[i];
      }
      vol[month] += v / steps;
      area[month] += a / steps;
    }
    std::printf("month %2d: mean ice volume %.4e m3, area %.4e m2, thickness %.3f m\n", month + 1,
                vol[month], area[month], vol[month] / area[month]);
  }
  const double cumulative = std::fabs((mass1 - mass0) - net) / mass0;
  std::printf("worst step budget %.2e, cumulative %.2e; March %.3f m, Sep/Mar %.3f, Dec/Jan %.3f\n",
              worst, cumulative, vol[2] / area[2], vol[8] / vol[2], vol[11] / vol[0]);
  EXPECT_LE(worst, 1e-12);
  EXPECT_LE(cumulative, 1e-12);
  EXPECT_NEAR(vol[2] / area[2], 2.22, 0.05);  // March mean thickness, m
  EXPECT_NEAR(vol[8] / vol[2], 0.62, 0.03);   // September / March mean volume
  EXPECT_NEAR(vol[11] / vol[0], 0.83, 0.03);  // December / January mean volume
}
