// G2 (VERIFICATION.md): floes coupled to a slab ocean through the coupling API; the fresh
// water the ocean receives from the ice balances the ice budget to 1e-12 every coupling step.
//
// Fresh water into the ocean over a step, from the exports (per unit ice area, weighted by
// the ice fraction, PHYSICS §8):  W_ocean = sum_c Si_ifrac_c Fioi_meltw_c A_c dt   (kg).
// From the ice budget (Model::thermo().budget(), thermo/budget.hpp) the same water is the
// ice and snow that melted or was removed, minus the ice that grew from the ocean:
//   W_ice = melt_top + melt_bottom + melt_lateral + removed_ice
//         + snow_melt + snow_lateral + removed_snow - growth_bottom - growth_water   (kg)
// (snowfall, sublimation and condensation exchange with the atmosphere, not the ocean).
// The test needs |W_ocean - W_ice| <= 1e-12 (mass_before + sum of |terms|).
//
// Heat into the ocean over a step, from the exports: H_ocean = sum_c Si_ifrac_c (Fioi_melth_c
// + Fioi_swpen_c) A_c dt (J); from the ice's bookings (ThermoStage::export_totals, per
// ice area of each element): H_ice = sum_e (melth_e + swpen_e) A_e dt. The test needs
// |H_ocean - H_ice| <= 1e-12 sum_e |melth_e + swpen_e| A_e dt.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "floes/bmi.hpp"
#include "model/model.hpp"
#include "slab_ocean.hpp"

namespace {

namespace ex = floes::examples;

struct G2Result {
  double max_relative = 0;       // largest |W_ocean - W_ice| / scale over the steps
  double water_to_ocean = 0;     // kg over the run
  double water_from_budget = 0;  // kg over the run
  double heat_to_ocean = 0;      // J over the run
  double heat_from_ice = 0;      // J over the run
  long steps = 0;
};

G2Result run_g2(const std::string& scene) {
  floes::Bmi ice;
  ice.initialize(scene);
  int shape[2];
  ice.get_grid_shape(0, shape);
  const int ny = shape[0], nx = shape[1];
  const std::size_t n = static_cast<std::size_t>(nx) * ny;
  std::vector<double> xc(nx), yc(ny), area(n);
  std::vector<int> mask(n);
  ice.get_grid_x(0, xc.data());
  ice.get_grid_y(0, yc.data());
  ice.get_grid_cell_area(0, area.data());
  ice.get_grid_mask(0, mask.data());
  const ex::SlabOceanParams params;
  ex::SlabOcean ocean = ex::make_slab_ocean(params, nx, ny, xc, yc, mask, area);
  const ex::IceToOcean fluxes{ice.get_value_ptr("Si_ifrac"),   ice.get_value_ptr("Fioi_melth"),
                              ice.get_value_ptr("Fioi_swpen"), ice.get_value_ptr("Fioi_meltw"),
                              ice.get_value_ptr("Fioi_taux"),  ice.get_value_ptr("Fioi_tauy")};
  const double dt = ice.get_time_step();
  G2Result r;
  r.steps = std::lround(ice.get_end_time() / dt);
  for (long step = 0; step < r.steps; ++step) {
    ex::set_winds(params, ocean, ice.get_current_time());
    ice.set_value("So_t", ocean.sst.data());
    ice.set_value("So_s", ocean.sss.data());
    ice.set_value("So_u", ocean.u.data());
    ice.set_value("So_v", ocean.v.data());
    ice.set_value("Sa_u", ocean.sa_u.data());
    ice.set_value("Sa_v", ocean.sa_v.data());
    ice.update();
    const double before = ocean.water_from_ice, heat_before = ocean.heat_from_ice;
    ex::step_slab_ocean(params, ocean, fluxes, dt);
    const double w_ocean = ocean.water_from_ice - before;
    const double h_ocean = ocean.heat_from_ice - heat_before;

    const auto& b = ice.model().thermo().budget();
    const auto& t = b.terms;
    const double w_ice = t.melt_top + t.melt_bottom + t.melt_lateral + t.removed_ice + t.snow_melt +
                         t.snow_lateral + t.removed_snow - t.growth_bottom - t.growth_water;
    const double scale = b.mass_before + t.magnitude();
    const double rel = std::fabs(w_ocean - w_ice) / scale;
    // Diagnostics for a failure: the same water without the concentration clip (gridded ice
    // area instead of Si_ifrac * cell area), and summed over the elements' own fluxes.
    const floes::Model& m = ice.model();
    double w_unclipped = 0, w_elements = 0;
    for (std::size_t c = 0; c < n; ++c) {
      if (mask[c] == 1) w_unclipped += m.grid_ice().ice_area[c] * fluxes.meltw[c] * dt;
    }
    // Heat and water the ice booked for the ocean this step: per element (columns, lateral
    // melt) and per cell for the elements removed in the step.
    const auto& tot = m.thermo().export_totals();
    double h_ice = 0, h_scale = 0;
    for (std::size_t e = 0; e < tot.element[0].size(); ++e) {
      h_ice += tot.element[0][e] + tot.element[1][e];
      h_scale += std::fabs(tot.element[0][e]) + std::fabs(tot.element[1][e]);
      w_elements += tot.element[2][e];
    }
    for (std::size_t c = 0; c < n; ++c) {
      h_ice += tot.removed[0][c] + tot.removed[1][c];
      h_scale += std::fabs(tot.removed[0][c]) + std::fabs(tot.removed[1][c]);
      w_elements += tot.removed[2][c];
    }
    EXPECT_LE(std::fabs(h_ocean - h_ice), 1e-12 * h_scale)
        << "step " << step << ": heat to the ocean " << h_ocean << " J, booked by the ice " << h_ice
        << " J";
    r.heat_to_ocean += h_ocean;
    r.heat_from_ice += h_ice;
    EXPECT_LE(rel, 1e-12) << "step " << step << ": water to the ocean " << w_ocean
                          << " kg, from the ice budget " << w_ice << " kg (scale " << scale
                          << " kg); unclipped " << w_unclipped << " kg, element sum " << w_elements
                          << " kg";
    r.max_relative = std::max(r.max_relative, rel);
    r.water_to_ocean += w_ocean;
    r.water_from_budget += w_ice;
  }
  return r;
}

TEST(G2, FreshWaterToTheOceanBalancesTheIceBudget) {
  const G2Result r =
      run_g2(std::string(FLOES_SOURCE_DIR) + "/tests/regression/coupler/g2_scene.yaml");
  std::printf(
      "G2: %ld steps, water to the ocean %.9e kg, from the ice budget %.9e kg, largest "
      "relative step residual %.3e; heat to the ocean %.9e J, booked by the ice %.9e J\n",
      r.steps, r.water_to_ocean, r.water_from_budget, r.max_relative, r.heat_to_ocean,
      r.heat_from_ice);
  EXPECT_NE(r.water_from_budget, 0.0);  // the scene must exchange water
}

// With lateral melt on: its water and heat reach the ocean through the same exports (each step
// is checked inside run_g2 to 1e-12).
TEST(G2, WithLateralMelt) {
  const G2Result r = run_g2(std::string(FLOES_SOURCE_DIR) +
                            "/tests/regression/coupler/g2_scene_lateral_melt.yaml");
  std::printf("G2 with lateral melt: water to the ocean %.9e kg, from the ice budget %.9e kg, "
              "largest relative step residual %.3e\n",
              r.water_to_ocean, r.water_from_budget, r.max_relative);
  EXPECT_NE(r.water_from_budget, 0.0);
  EXPECT_LE(r.max_relative, 1e-12);
}

}  // namespace
