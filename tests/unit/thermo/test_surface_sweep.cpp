// Surface-temperature solve over the whole range of forcing (issue 5): -50 degC polar night
// to melting summer, 1 cm to 10 m ice, 0 to 1 m snow. Every case converges, is finite,
// stays at or below the melting point, and satisfies the surface balance it solved.
#include <gtest/gtest.h>

#include <cmath>

#include "thermo/column.hpp"

using namespace floes::thermo;

TEST(ThermoSurfaceSweep, ConvergesEverywhere) {
  ZeroLayerParams p;
  constexpr double kT0 = 273.15;
  const double t_f = freezing_temperature(34.0);
  int cases = 0, melting = 0, max_iter = 0;
  for (double t_air_c = -50; t_air_c <= 10.0; t_air_c += 2.5) {
    for (double sw : {0.0, 50.0, 150.0, 300.0, 450.0, 700.0}) {
      for (double lw : {120.0, 170.0, 230.0, 300.0, 350.0}) {
        for (double h : {0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0}) {
          for (double hs : {0.0, 0.01, 0.05, 0.2, 0.5, 1.0}) {
            for (double wind : {0.0, 5.0, 25.0}) {
              ColumnForcing f;
              f.sw_down = sw;
              f.lw_down = lw;
              f.t_air = kT0 + t_air_c;
              // relative humidity 90 % over ice at the air temperature
              f.q_air = 0.9 * qsat_ice(f.t_air, f.rho_air).q;
              f.wind_speed = wind;
              const double alpha = surface_albedo(p.albedo, h, hs, kT0 - 5, p.t_melt);
              const double sw_abs = (1 - alpha) * sw * (hs > 0 ? 1.0 : 1 - p.i0);
              const double cond = p.k_ice / std::max(h + p.k_ice / p.k_snow * hs, p.h_cond_min);
              const SurfaceSolve r = solve_surface_temperature(p, f, sw_abs, cond, t_f);
              ++cases;
              ASSERT_TRUE(r.converged)
                  << t_air_c << " " << sw << " " << lw << " " << h << " " << hs;
              ASSERT_TRUE(std::isfinite(r.t_surface));
              ASSERT_LE(r.t_surface, p.t_melt);
              ASSERT_GT(r.t_surface, 150.0);
              if (r.t_surface < p.t_melt) {
                // residual of the balance below 1e-6 W m-2
                ASSERT_LE(std::abs(r.residual), 1e-6);
                ASSERT_EQ(r.f_atm, -r.f_conductive);
              } else {
                ++melting;
                ASSERT_GE(r.f_melt, 0.0);
              }
              max_iter = std::max(max_iter, r.iterations);
            }
          }
        }
      }
    }
  }
  EXPECT_GT(melting, 0);
  EXPECT_LT(melting, cases);
  EXPECT_LE(max_iter, 12);
  RecordProperty("cases", cases);
  RecordProperty("max_newton_iterations", max_iter);
}
