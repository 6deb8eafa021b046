// Open water: slab mixed-layer heat budget closes to round-off, frazil amount is the heat
// deficit over L_f, relaxation decays exactly, lateral melt rate and heat limit, element
// creation from frazil, and the Semtner/Fletcher climatology interpolation.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "thermo/open_water.hpp"
#include "thermo/semtner_fletcher.hpp"

using namespace floes::thermo;

TEST(ThermoOpenWater, SlabHeatBudgetAndFrazil) {
  SlabOceanParams p;
  p.mixed_layer_depth = 20;
  p.deep_heat_flux = 2.0;
  const double t_f = freezing_temperature(34.0);
  std::vector<double> sst{t_f + 0.01, t_f + 2.0, t_f}, frazil{0, 0, 0};
  const std::vector<double> area{1e8, 1e8, 4e7}, open{1e8, 5e7, 0.0}, sal{34, 34, 34},
      q{-300.0, -50.0, -300.0}, ice{0.0, -1e12, 0.0};
  SlabOceanCells c{sst, frazil, area, open, sal, q, ice, {}};
  const double dt = 86400;
  const double cap0 = p.rho_water * p.cp_water * p.mixed_layer_depth * 1e8;
  const SlabOceanTotals t = slab_ocean_step(p, c, dt);
  // Cell 0: cooled from T_f + 0.01 by 300 W m-2 for a day: frazil takes the deficit.
  const double deficit = 300.0 * 1e8 * dt - 2.0 * 1e8 * dt - cap0 * 0.01;
  EXPECT_NEAR(frazil[0] * p.rho_ice, deficit / p.latent_fusion, 1e-9 * deficit / p.latent_fusion);
  EXPECT_EQ(sst[0], t_f);
  EXPECT_GT(sst[1], t_f);
  EXPECT_EQ(sst[2], t_f + 2.0 * 86400 / (p.rho_water * p.cp_water * 20));  // deep flux only
  EXPECT_EQ(frazil[2], 0.0);
  const double closure = t.heat_open_water + t.heat_from_ice + t.heat_deep + t.heat_relaxation +
                         t.heat_frazil - t.heat_content_change;
  EXPECT_LE(std::abs(closure), 1e-12 * (std::abs(t.heat_open_water) + std::abs(t.heat_from_ice)));
  EXPECT_DOUBLE_EQ(t.freshwater_to_ocean, -t.frazil_mass);
}

TEST(ThermoOpenWater, RelaxationDecaysExactly) {
  SlabOceanParams p;
  p.relaxation_time = 10 * 86400.0;
  std::vector<double> sst{275.0}, frazil{0}, clim{273.0};
  const std::vector<double> area{1}, open{1}, sal{34}, q{0}, ice{0};
  SlabOceanCells c{sst, frazil, area, open, sal, q, ice, clim};
  for (int k = 0; k < 10; ++k) slab_ocean_step(p, c, 86400.0);
  EXPECT_NEAR(sst[0] - 273.0, 2.0 * std::exp(-1.0), 1e-12);
}

TEST(ThermoOpenWater, FrazilBecomesElements) {
  SlabOceanParams p;
  std::vector<double> frazil{5.0, 0.5, 1.0};
  const auto ready = cells_ready_for_new_element(frazil, 1.0);
  ASSERT_EQ(ready, (std::vector<std::size_t>{0, 2}));
  const double m = take_frazil(p, frazil[0], 1.0);
  EXPECT_EQ(m, p.rho_ice);
  EXPECT_EQ(frazil[0], 4.0);
  EXPECT_THROW(take_frazil(p, frazil[1], 1.0), floes::InputError);
}

TEST(ThermoOpenWater, LateralMeltRateAndHeatLimit) {
  LateralMeltParams p;
  const double t_f = freezing_temperature(34.0);
  const double dt = 3600;
  const double f = lateral_melt_fraction(p, t_f + 1.0, t_f, dt, 1e6, 1e30);
  EXPECT_NEAR(f, 1.6e-6 * std::acos(-1.0) / (0.66 * 300.0) * dt, 1e-15);
  EXPECT_EQ(lateral_melt_fraction(p, t_f - 0.1, t_f, dt, 1e6, 1e30), 0.0);
  // heat-limited: exactly the available heat is used
  const double g = lateral_melt_fraction(p, t_f + 1.0, t_f, dt, 1e6, 1e5);
  EXPECT_NEAR(g * p.latent_fusion * 1e6, 1e5, 1e-6);
  ColumnState s{100.0, 200.0, 10.0, 270.0};
  const LateralMeltBooking b = lateral_melt_element(p, 0.25, s);
  EXPECT_DOUBLE_EQ(s.ice_area, 75.0);
  EXPECT_DOUBLE_EQ(s.ice_volume / s.ice_area, 2.0);  // thickness unchanged
  EXPECT_NEAR(b.ice_mass, 50.0 * p.rho_ice, 1e-9);
  EXPECT_NEAR(b.heat_to_ocean, -p.latent_fusion * (b.ice_mass + b.snow_mass), 1e-3);
}

TEST(ThermoOpenWater, FluxesOverWater) {
  OpenWaterParams p;
  OpenWaterForcing f;
  f.sw_down = 100;
  f.lw_down = 300;
  f.t_air = 270;
  f.q_air = 1e-3;
  f.wind_speed = 10;
  const OpenWaterFlux r = open_water_flux(p, f, 272.0);
  EXPECT_NEAR(r.sw_net, 94.0, 1e-12);
  EXPECT_LT(r.sensible, 0.0);  // air colder than water: ocean loses heat
  EXPECT_LT(r.latent, 0.0);
  EXPECT_GT(r.evaporation, 0.0);
  EXPECT_NEAR(r.net, r.sw_net + r.lw_net + r.sensible + r.latent, 1e-12);
}

TEST(ThermoSemtnerFletcher, MidMonthValuesAndInterpolation) {
  const double day = 86400;
  // mid-January is day 15.5; mid-June is 151 + 15 = day 166
  EXPECT_NEAR(interpolate_monthly(SemtnerFletcherTable::lw_down, 15.5 * day), 167.9, 1e-12);
  EXPECT_NEAR(interpolate_monthly(SemtnerFletcherTable::sw_down, 166.0 * day), 309.9, 1e-12);
  // halfway between mid-December (day 349.5) and mid-January (day 380.5 = 15.5 next year)
  EXPECT_NEAR(interpolate_monthly(SemtnerFletcherTable::sensible, 365.0 * day), 0.5 * (12.8 + 19.0),
              1e-12);
  // periodic in the year
  EXPECT_NEAR(interpolate_monthly(SemtnerFletcherTable::latent, 200 * day),
              interpolate_monthly(SemtnerFletcherTable::latent, (200 + 365) * day), 1e-12);
}

TEST(ThermoSemtnerFletcher, SnowfallTotalsFortyCentimetres) {
  SemtnerFletcherParams p;
  for (SnowSchedule s : {SnowSchedule::MaykutUntersteiner, SnowSchedule::Uniform}) {
    p.schedule = s;
    double total = 0;
    const double dt = 3600;
    for (double t = 0.5 * dt; t < kSecondsPerYear365; t += dt) total += snowfall_rate(p, t) * dt;
    EXPECT_NEAR(total, 0.40 * 330.0, 1e-9);
  }
  p.schedule = SnowSchedule::MaykutUntersteiner;
  EXPECT_EQ(snowfall_rate(p, 200 * 86400.0), 0.0);  // July: no snow
  EXPECT_GT(snowfall_rate(p, 250 * 86400.0), 0.0);  // September
}
