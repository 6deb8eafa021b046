// T1 (VERIFICATION.md): Stefan growth with a fixed surface temperature, no ocean heat flux.
//  - bare ice:  h^2 = h0^2 + 2 k_i dT t / (rho_i L_f)
//  - constant snow layer h_s (resistance R = (k_i/k_s) h_s, docs/science-thermo.md):
//    (h + R)^2 = (h0 + R)^2 + 2 k_i dT t / (rho_i L_f)
// within 0.1 % after 100 days with a 1-hour step; the kernel's explicit step is first
// order in dt (the error halves when dt halves).
#include <gtest/gtest.h>

#include <cmath>

#include "thermo/column.hpp"

using namespace floes::thermo;

namespace {

constexpr double kDay = 86400.0;

double grow(const ZeroLayerParams& p, double h0, double hs, double dT, double days, double dt) {
  ColumnForcing f;
  f.s_water = 34.0;
  f.t_water = freezing_temperature(f.s_water);
  f.prescribed_t_surface = true;
  f.t_surface = f.t_water - dT;
  ColumnState s{1.0, h0, hs, f.t_surface};
  const int n = static_cast<int>(std::lround(days * kDay / dt));
  for (int k = 0; k < n; ++k) zero_layer_step(p, f, dt, s);
  EXPECT_DOUBLE_EQ(s.snow_volume, hs);  // no snowfall, freeboard stays positive
  return s.ice_volume;
}

double stefan(const ZeroLayerParams& p, double h0, double hs, double dT, double t) {
  const double r = p.k_ice / p.k_snow * hs;
  return -r + std::sqrt((h0 + r) * (h0 + r) + 2 * p.k_ice * dT * t / (p.rho_ice * p.latent_fusion));
}

ZeroLayerParams stefan_params() {
  ZeroLayerParams p;
  p.ocean_mode = OceanHeatFluxMode::Prescribed;  // F_ocn = 0
  return p;
}

}  // namespace

TEST(ThermoStefan, BareIceWithin0p1PercentAfter100Days) {
  const ZeroLayerParams p = stefan_params();
  const double h0 = 0.2, dT = 20.0;
  const double exact = stefan(p, h0, 0.0, dT, 100 * kDay);
  const double h1 = grow(p, h0, 0.0, dT, 100, 3600.0);
  const double h2 = grow(p, h0, 0.0, dT, 100, 1800.0);
  const double e1 = std::abs(h1 - exact) / exact, e2 = std::abs(h2 - exact) / exact;
  RecordProperty("exact_m", std::to_string(exact));
  RecordProperty("rel_error_dt3600", std::to_string(e1));
  EXPECT_LT(e1, 1e-3);
  EXPECT_NEAR(e1 / e2, 2.0, 0.1);    // first order in dt
  EXPECT_NEAR(exact, 1.5155, 1e-3);  // sqrt(0.04 + 2 * 2 * 20 * 8.64e6 / (917 * 3.34e5))
}

TEST(ThermoStefan, ConstantSnowLayerWithin0p1PercentAfter100Days) {
  const ZeroLayerParams p = stefan_params();
  const double h0 = 0.5, hs = 0.1, dT = 20.0;
  const double exact = stefan(p, h0, hs, dT, 100 * kDay);
  const double h1 = grow(p, h0, hs, dT, 100, 3600.0);
  EXPECT_LT(std::abs(h1 - exact) / exact, 1e-3);
  // the snow slows growth: less than the bare-ice answer
  EXPECT_LT(exact, stefan(p, h0, 0.0, dT, 100 * kDay) - 0.2);
}
