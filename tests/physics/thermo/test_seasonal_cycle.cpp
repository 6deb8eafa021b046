// T2 (VERIFICATION.md): seasonal cycle of the zero-layer column under the Semtner (1976) /
// Fletcher (1965) monthly fluxes, 0.40 m of snow a year (Maykut & Untersteiner 1971
// schedule), 2 W m-2 ocean heat flux, 50 years from 3 m of bare ice. Asserts a periodic
// state (year-to-year change of the annual mean, maximum and minimum thickness < 1 cm) and
// writes the last year (t2_seasonal.csv) and the yearly summary (t2_years.csv) to the
// working directory for docs/results (scripts/plot_seasonal.py).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "thermo/column.hpp"
#include "thermo/semtner_fletcher.hpp"

using namespace floes::thermo;

namespace {

struct Year {
  double mean = 0, max = -1e30, min = 1e30, snow_max = 0;
};

}  // namespace

TEST(ThermoSeasonalCycle, SemtnerFletcherReachesPeriodicState) {
  ZeroLayerParams p;
  p.ocean_mode = OceanHeatFluxMode::Prescribed;
  SemtnerFletcherParams sf;
  sf.rho_snow = p.rho_snow;
  const double dt = 3600.0;
  const int steps_per_year = 365 * 24;
  const int years = 50;
  ColumnForcing f;
  f.prescribed_turbulent = true;
  f.s_water = 30.0;  // T_f = -1.62 degC
  f.t_water = freezing_temperature(f.s_water);
  f.ocean_heat_flux = 2.0;
  ColumnState s{1.0, 3.0, 0.0, 250.0};
  std::vector<Year> stats;
  FILE* daily = std::fopen("t2_seasonal.csv", "w");
  ASSERT_NE(daily, nullptr);
  std::fprintf(daily, "day,ice_thickness_m,snow_depth_m,surface_temperature_K,albedo\n");
  double t = 0;
  for (int y = 0; y < years; ++y) {
    Year yr;
    for (int k = 0; k < steps_per_year; ++k) {
      const SemtnerFletcherForcing sff = semtner_fletcher_forcing(sf, t + 0.5 * dt);
      f.sw_down = sff.sw_down;
      f.lw_down = sff.lw_down;
      f.sensible = sff.sensible;
      f.latent = sff.latent;
      f.snowfall = sff.snowfall;
      const ColumnBudget b = zero_layer_step(p, f, dt, s);
      ASSERT_GT(s.ice_volume, 0.0) << "the ice melted out in year " << y;
      t += dt;
      const double h = s.ice_volume;
      yr.mean += h / steps_per_year;
      yr.max = std::max(yr.max, h);
      yr.min = std::min(yr.min, h);
      yr.snow_max = std::max(yr.snow_max, s.snow_volume);
      if (y == years - 1 && (k + 1) % 24 == 0) {
        std::fprintf(daily, "%d,%.6f,%.6f,%.4f,%.4f\n", (k + 1) / 24, h, s.snow_volume, s.t_surface,
                     b.albedo);
      }
    }
    stats.push_back(yr);
  }
  std::fclose(daily);
  FILE* ys = std::fopen("t2_years.csv", "w");
  ASSERT_NE(ys, nullptr);
  std::fprintf(ys, "year,mean_m,max_m,min_m,snow_max_m\n");
  for (int y = 0; y < years; ++y) {
    std::fprintf(ys, "%d,%.6f,%.6f,%.6f,%.6f\n", y + 1, stats[y].mean, stats[y].max, stats[y].min,
                 stats[y].snow_max);
  }
  std::fclose(ys);
  const Year& last = stats.back();
  const Year& prev = stats[years - 2];
  RecordProperty("annual_mean_m", std::to_string(last.mean));
  RecordProperty("annual_max_m", std::to_string(last.max));
  RecordProperty("annual_min_m", std::to_string(last.min));
  std::printf("T2 year %d: mean %.4f m, max %.4f m, min %.4f m, max snow %.4f m\n", years,
              last.mean, last.max, last.min, last.snow_max);
  EXPECT_LT(std::abs(last.mean - prev.mean), 0.01);
  EXPECT_LT(std::abs(last.max - prev.max), 0.01);
  EXPECT_LT(std::abs(last.min - prev.min), 0.01);
}
