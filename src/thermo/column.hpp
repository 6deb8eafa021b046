#pragma once
// Zero-layer column thermodynamics for one element over one step (Semtner 1976, appendix
// "zero-layer model"; PHYSICS.md section 6). Ice and snow hold no sensible heat: the
// temperature is linear through the slab between the surface T_s and the freezing point
// T_f at the base, so the conductive flux is
//   F_c = k_i (T_f - T_s) / (h + (k_i / k_s) h_s)     [W m-2, positive upward]
// and the only energy stored in the column is latent: E = -L_f (m_ice + m_snow) relative to
// liquid water at the freezing point.
//
// Sign convention (CICE): fluxes toward the ice surface or into the ocean are positive.
// Temperatures are in K. Masses in kg, energies in J, per element (area A), over one step.
//
// The kernel is stateless: it takes the element's extensive state (A, V, V_s, T_s), the
// forcing at the element and a Params struct, and returns the new state and every budget
// term. It performs no I/O and keeps no clock.
#include <cstdint>
#include <limits>

#include "core/constants.hpp"

namespace floes::thermo {

/// How the ocean-to-ice heat flux at the base is obtained.
enum class OceanHeatFluxMode : std::uint8_t {
  Bulk,        // F_ocn = rho_w c_w c_h u* (T_w - T_f), u* = max(sqrt(|tau_w|/rho_w), u*_min)
  Prescribed,  // F_ocn = ColumnForcing::ocean_heat_flux
};

/// Broadband albedo in the manner of the CICE "ccsm3" scheme (Briegleb et al. 2004; CICE
/// documentation, "Shortwave radiation, CCSM3"): dry ice and dry snow values, lowered
/// linearly as T_s rises from T_melt - dT_melt to T_melt, with thin ice tending to the
/// ocean albedo below h_ref (arctangent ramp) and a snow cover fraction
/// f_s = h_s / (h_s + h_snow_patch).
struct AlbedoParams {
  double ice_dry = 0.64;         // 1, bare cold ice
  double snow_dry = 0.80;        // 1, cold snow
  double ice_melt_drop = 0.0;    // 1, ice albedo reduction at T_melt (ice_dry - this)
  double snow_melt_drop = 0.05;  // 1, snow albedo reduction at T_melt
  double melt_range = 1.0;       // K, dT_melt: width of the melt ramp below T_melt
  double ocean = 0.06;           // 1, open water (thin-ice limit)
  double h_ref = 0.5;            // m, thickness above which ice albedo is not reduced
  double h_snow_patch = 0.02;    // m, snow depth at which half the surface is snow covered
};

/// Where the brine-pocket reservoir gives its heat back (ZeroLayerParams::brine_reservoir).
enum class ReservoirRelease : std::uint8_t {
  Surface,     // to a surface that would freeze, up to holding it at T_melt (the atmosphere
               // takes the heat; the freeze-up of the surface is delayed)
  Conduction,  // to the conductive flux F_c > 0 of a frozen column before it reaches the base
               // (basal growth waits until the heat has been conducted away)
};

/// Named parameters of the zero-layer kernel (defaults: PHYSICS.md section 6 constants).
struct ZeroLayerParams {
  double rho_ice = constants::kRhoIce;                        // kg m-3
  double rho_snow = constants::kRhoSnow;                      // kg m-3
  double rho_water = constants::kRhoWater;                    // kg m-3
  double latent_fusion = constants::kLatentFusion;            // L_f, J kg-1
  double latent_sublimation = constants::kLatentSublimation;  // L_sub, J kg-1
  double k_ice = constants::kCondIce;                         // W m-1 K-1
  double k_snow = constants::kCondSnow;                       // W m-1 K-1
  double emissivity = constants::kEmissivity;                 // 1
  double sigma = constants::kStefanBoltzmann;                 // W m-2 K-4
  double cp_air = constants::kCpAir;                          // J kg-1 K-1
  double cp_water = constants::kCpWater;                      // J kg-1 K-1
  double bulk_ch = 1.3e-3;         // 1, sensible-heat transfer coefficient over ice
  double bulk_ce = 1.3e-3;         // 1, latent-heat (moisture) transfer coefficient over ice
  double t_melt = constants::kT0;  // K, melting point of the (fresh) ice/snow surface
  double ocean_ch = 0.006;         // 1, ice-ocean heat transfer coefficient c_h (McPhee 1992)
  double u_star_min = 5.0e-4;      // m s-1, minimum friction velocity
  double ice_salinity = 4.0;       // psu (g kg-1), constant bulk ice salinity
  double i0 = 0.17;                // 1, fraction of net shortwave that penetrates snow-free ice
  double h_cond_min = 1.0e-3;      // m, floor of h + (k_i/k_s) h_s in the conduction term
  AlbedoParams albedo;
  OceanHeatFluxMode ocean_mode = OceanHeatFluxMode::Bulk;
  bool snow_ice = true;  // convert flooded snow to ice at negative freeboard
  // Brine-pocket heat reservoir of Semtner's (1976) zero-layer model (docs/science-thermo.md
  // section 1.1): the shortwave that penetrates the bare ice, i0 (1 - alpha_i) F_sw, is held
  // in the element (ColumnState::brine_heat) instead of passing to the ocean, up to
  // Q_max = reservoir_max_fraction * rho_i L_f h per unit area (beyond that it is absorbed at
  // the surface). The heat comes back to a surface that would freeze or to the conductive
  // flux (reservoir_release). Heat above Q_max (after the ice thinned) melts ice at the top.
  bool brine_reservoir = false;
  double reservoir_max_fraction = 0.5;  // 1, Q_max / (rho_i L_f h), in [0, 1)
  ReservoirRelease reservoir_release = ReservoirRelease::Conduction;
  int newton_max_iter = 50;    // surface-temperature Newton iterations before failure
  double newton_tol = 1.0e-9;  // K, Newton convergence on T_s
};

/// Forcing at one element for one step (all per unit ice area).
struct ColumnForcing {
  double sw_down = 0;                   // W m-2, downward shortwave
  double lw_down = 0;                   // W m-2, downward longwave
  double t_air = 253.15;                // K, air temperature at reference height
  double q_air = 0;                     // kg kg-1, specific humidity at reference height
  double wind_speed = 0;                // m s-1, |U_a|
  double rho_air = constants::kRhoAir;  // kg m-3
  double snowfall = 0;                  // kg m-2 s-1, snowfall (water equivalent mass flux)
  double rain = 0;                      // kg m-2 s-1, rain (passes to the ocean)
  double t_water = 271.35;              // K, ocean temperature under the ice
  double s_water = 34.0;                // psu, ocean salinity (sets T_f = T0 - 0.054 S)
  double ocean_stress = 0;              // N m-2, |tau_w| ice-ocean stress magnitude
  double ocean_heat_flux = 0;           // W m-2, used when ocean_mode == Prescribed (ocean -> ice)
  // Upper bound of the bulk ocean-to-ice flux (W m-2): the mixed layer's heat above freezing
  // per ice area and step, rho_w c_w h_ml (T_w - T_f) A_cell / (A_ice dt) (CICE
  // frzmlt_bottom_lateral); infinity = no bound (a fixed, unlimited ocean).
  double ocean_heat_flux_max = std::numeric_limits<double>::infinity();
  // Prescribed turbulent fluxes (Semtner/Fletcher test): when set, sensible and latent are
  // these constants (W m-2, positive toward the surface) instead of the bulk formulae.
  bool prescribed_turbulent = false;
  double sensible = 0;  // W m-2
  double latent = 0;    // W m-2
  // Prescribed broadband surface albedo (the Maykut & Untersteiner 1971 monthly values of the
  // T2 comparison): when set, alpha = albedo over snow and bare ice alike, instead of
  // surface_albedo(); i0 still applies to the snow-free fraction.
  bool prescribed_albedo = false;
  double albedo = 0.64;  // 1
  // Prescribed surface temperature (Stefan test): no surface balance, no surface melt.
  bool prescribed_t_surface = false;
  double t_surface = 253.15;  // K
};

/// Extensive state of one element (same meaning as the ElementStore fields).
struct ColumnState {
  double ice_area = 0;        // A, m2 (unchanged by the vertical physics)
  double ice_volume = 0;      // V, m3
  double snow_volume = 0;     // V_s, m3
  double t_surface = 271.35;  // T_s, K
  double brine_heat = 0;      // J, heat held in the brine-pocket reservoir (brine_reservoir)
};

/// Every source and sink of one step for one element. Masses in kg (all >= 0 unless
/// noted), energies in J. Closure (exact up to round-off, checked in tests):
///   d(m_ice)  = basal_growth + snow_to_ice + condensation_ice
///               - top_melt_ice - basal_melt_ice - sublimation_ice
///   d(m_snow) = snowfall + condensation_snow
///               - top_melt_snow - basal_melt_snow - sublimation_snow - snow_to_ice
/// Energy (latent only, E = -L_f m): d(E) = heat_top_melt + heat_basal
///               - L_f (snowfall + condensation) + L_f (sublimation_ice + sublimation_snow)
/// Ice + ocean: d(E) + d(brine_heat) + heat_to_ocean = heat_atm + sw_penetrating
///               - L_f (snowfall + condensation) + L_f (sublimation)
///               - (L_sub - L_f) vapour_from_ocean
struct ColumnBudget {
  // masses, kg
  double basal_growth = 0;       // ice frozen at the base
  double top_melt_ice = 0;       // ice melted at the surface
  double top_melt_snow = 0;      // snow melted at the surface
  double basal_melt_ice = 0;     // ice melted at the base
  double basal_melt_snow = 0;    // snow melted by basal heat once the ice is gone
  double snow_to_ice = 0;        // snow converted to ice at negative freeboard (mass conserving)
  double snowfall = 0;           // snow added by snowfall
  double sublimation_ice = 0;    // ice lost to sublimation
  double sublimation_snow = 0;   // snow lost to sublimation
  double condensation_snow = 0;  // deposition onto snow (or onto the ice surface as snow)
  double condensation_ice = 0;   // unused by the zero-layer kernel (kept for the closure form)
  double rain = 0;               // rain passed through to the ocean
  double vapour_from_ocean = 0;  // sublimation the vanished column could not supply (kg)
  // brine-pocket reservoir (J, all >= 0; zero unless ZeroLayerParams::brine_reservoir):
  //   d(brine_heat) = sw_to_reservoir - heat_from_reservoir - reservoir_melt - reservoir_to_ocean
  double sw_to_reservoir = 0;      // penetrating shortwave stored (part of sw_penetrating)
  double heat_from_reservoir = 0;  // given to a surface that would freeze
  double reservoir_melt = 0;      // heat above Q_max used to melt ice at the top (in heat_top_melt)
  double reservoir_to_ocean = 0;  // heat left when the ice is gone (in heat_to_ocean)
  // energies, J (sign: positive into the ice column unless named *_to_ocean)
  double heat_top_melt = 0;    // surface surplus F_sfc + F_c at T_melt, times A dt (>= 0)
  double heat_basal = 0;       // (F_ocn - F_c) A dt actually used at the base (melt > 0)
  double heat_atm = 0;         // F_sfc(T_s) A dt: net atmospheric heat into the surface
                               // (frozen: heat_atm + heat_conductive + heat_from_reservoir = 0)
  double heat_conductive = 0;  // F_c A dt (upward)
  double heat_ocean_used = 0;  // F_ocn A dt taken from the ocean by the base (>= 0 or < 0)
  double sw_absorbed = 0;      // (1 - alpha)(1 - i0) F_sw A dt absorbed at the surface
  double sw_penetrating = 0;   // (1 - alpha) i0 F_sw A dt passed below the surface (to the
                               // ocean, or to the reservoir: sw_to_reservoir)
  double heat_sensible = 0;    // F_sens A dt (positive toward the surface)
  double heat_latent = 0;      // F_lat A dt (positive toward the surface)
  double lw_up = 0;            // emitted longwave eps sigma T_s^4 A dt (positive upward)
  // exchanges with the ocean (positive into the ocean)
  double heat_to_ocean = 0;        // J: -F_ocn A dt + unused melt energy + penetrating SW
  double freshwater_to_ocean = 0;  // kg: melt water (incl. its salt) + rain - basal growth
  double salt_to_ocean = 0;        // kg of salt: S_ice/1000 (ice melted - ice frozen - snow-ice)
  // diagnostics
  double albedo = 0;          // 1, broadband surface albedo used
  int newton_iterations = 0;  // iterations of the surface-temperature solve
};

/// Freezing temperature of sea water, K: T_f = T0 - 0.054 S (PHYSICS.md section 6).
inline double freezing_temperature(double salinity_psu) {
  return constants::kT0 - constants::kFreezingSalinityCoeff * salinity_psu;
}

/// Saturation specific humidity over ice, kg kg-1 (CICE: q_sat = (q1 / rho_a) exp(-q2 / T),
/// q1 = 11637800 kg m-3, q2 = 5897.8 K). Returns q_sat and its derivative dq/dT.
struct Qsat {
  double q;     // kg kg-1
  double dqdt;  // kg kg-1 K-1
};
Qsat qsat_ice(double t, double rho_air);

/// Broadband albedo of an element surface (see AlbedoParams).
double surface_albedo(const AlbedoParams& p, double h_ice, double h_snow, double t_surface,
                      double t_melt);

/// Result of the surface-temperature solve.
struct SurfaceSolve {
  double t_surface = 0;     // K, in [., t_melt]
  double f_conductive = 0;  // W m-2, F_c at the solution (positive upward)
  double f_atm = 0;         // W m-2, F_sfc at the solution (net atmospheric flux into surface)
  double f_melt = 0;        // W m-2, surplus F_sfc + F_c at T_melt (>= 0; 0 when frozen)
  double sensible = 0;      // W m-2
  double latent = 0;        // W m-2
  double residual = 0;      // W m-2, F_sfc(T_s) + F_c(T_s) left by Newton (frozen surface)
  double g_melt = 0;        // W m-2, F_sfc + F_c evaluated at T_melt (> 0: melting surface)
  int iterations = 0;
  bool converged = false;
};

/// Solve F_sfc(T_s) + F_c(T_s) = 0 by Newton from T_melt. F_sfc + F_c is strictly
/// decreasing and concave in T_s, so Newton started at T_melt (right of the root) decreases
/// monotonically onto the root. If F_sfc + F_c >= 0 at T_melt the surface is melting:
/// T_s = T_melt and the surplus is f_melt. `sw_absorbed` is (1-alpha)(1-i0) F_sw;
/// `conductance` is k_i / (h + (k_i/k_s) h_s) in W m-2 K-1; `t_base` is T_f.
SurfaceSolve solve_surface_temperature(const ZeroLayerParams& p, const ColumnForcing& f,
                                       double sw_absorbed, double conductance, double t_base);

/// Advance one element by dt (s). `state` is updated in place (A unchanged); the budget of
/// the step is returned. Throws InstabilityError if the surface solve fails to converge or
/// a state value is not finite.
ColumnBudget zero_layer_step(const ZeroLayerParams& p, const ColumnForcing& f, double dt,
                             ColumnState& state);

/// Fluxes of one element's step as rates per unit ice area for the coupling export
/// (PHYSICS.md section 8, CICE NUOPC names; W m-2, kg m-2 s-1; signs as CICE exports them:
/// atmosphere fluxes positive downward, ocean fluxes positive into the ocean).
struct CouplingFluxes {
  double faii_lat = 0;    // W m-2, latent heat flux
  double faii_sen = 0;    // W m-2, sensible heat flux
  double faii_lwup = 0;   // W m-2, emitted longwave (negative: upward)
  double faii_evap = 0;   // kg m-2 s-1, evaporation/sublimation (negative: loss to the air)
  double faii_swnet = 0;  // W m-2, net shortwave absorbed by the ice and passed through
  double fioi_melth = 0;  // W m-2, heat to the ocean (without the penetrating shortwave)
  double fioi_swpen = 0;  // W m-2, shortwave through the ice to the ocean
  double fioi_meltw = 0;  // kg m-2 s-1, freshwater to the ocean
  double fioi_salt = 0;   // kg m-2 s-1, salt to the ocean
};
CouplingFluxes coupling_fluxes(const ColumnBudget& b, double ice_area, double dt);

/// What the ocean receives when an element is removed (its ice and snow melted into it).
struct RemovalBooking {
  double ice_mass = 0;             // kg removed from the ice budget
  double snow_mass = 0;            // kg removed from the snow budget
  double freshwater_to_ocean = 0;  // kg (ice + snow mass)
  double salt_to_ocean = 0;        // kg of salt held by the ice
  double heat_to_ocean = 0;        // J, -L_f (ice + snow mass): the ocean supplies the melt heat
};
RemovalBooking book_removal(const ZeroLayerParams& p, double ice_volume, double snow_volume);

}  // namespace floes::thermo
