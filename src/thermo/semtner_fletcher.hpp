#pragma once
// Monthly climatological forcing of Semtner (1976) after Fletcher (1965), the forcing of the
// Maykut & Untersteiner (1971) and Semtner (1976) central-Arctic experiments
// (VERIFICATION.md, T2). Monthly means are taken as values at mid-month and interpolated
// linearly in time, periodically across December-January. Fluxes in W m-2, positive toward
// the surface. A year has 365 days; t is seconds since 1 January 00:00.
#include <array>

namespace floes::thermo {

/// Snowfall schedule for the climatology.
enum class SnowSchedule {
  MaykutUntersteiner,  // 30/40 of the total from 20 Aug to 30 Oct, 5/40 Nov-Apr, 5/40 May
  Uniform,             // the annual total spread evenly over the year
};

struct SemtnerFletcherParams {
  double snow_per_year = 0.40;  // m of snow (at rho_snow) per year
  double rho_snow = 330.0;      // kg m-3
  SnowSchedule schedule = SnowSchedule::MaykutUntersteiner;
};

/// Forcing at one instant.
struct SemtnerFletcherForcing {
  double sw_down = 0;   // W m-2
  double lw_down = 0;   // W m-2
  double sensible = 0;  // W m-2
  double latent = 0;    // W m-2
  double snowfall = 0;  // kg m-2 s-1
};

inline constexpr double kSecondsPerYear365 = 365.0 * 86400.0;

/// The monthly table (January..December) of VERIFICATION.md.
struct SemtnerFletcherTable {
  static const std::array<double, 12> sw_down, lw_down, sensible, latent;
};

/// Linear interpolation between mid-month values of a 12-month table at time t (s).
double interpolate_monthly(const std::array<double, 12>& monthly, double t);

/// Snowfall rate (kg m-2 s-1) of the schedule at time t (s).
double snowfall_rate(const SemtnerFletcherParams& p, double t);

SemtnerFletcherForcing semtner_fletcher_forcing(const SemtnerFletcherParams& p, double t);

}  // namespace floes::thermo
