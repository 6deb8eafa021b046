#pragma once
// Open-water processes as plain functions of per-cell values (grid-agnostic: the caller
// passes arrays over its cells), PHYSICS.md section 6:
//  - surface fluxes over open water (bulk formulae, Large & Yeager 2004 saturation),
//  - a slab mixed-layer ocean (prognostic SST, relaxation to a climatology, deep heat flux)
//    that forms frazil when cooled to the freezing point; new-ice volume accumulates per
//    cell until it makes one element's worth,
//  - lateral melt (Maykut & Perovich 1987; Steele 1992 floe-size factor; CICE
//    "Lateral melting"), limited by the mixed layer's heat above freezing.
// Sign convention: heat fluxes positive into the ocean; temperatures in K.
#include <cstddef>
#include <span>
#include <vector>

#include "core/constants.hpp"
#include "thermo/column.hpp"

namespace floes::thermo {

struct OpenWaterParams {
  double albedo = 0.06;               // 1, open-ocean broadband albedo
  double emissivity = 0.97;           // 1, sea-water longwave emissivity
  double bulk_ch = 1.0e-3;            // 1, sensible-heat transfer coefficient over water
  double bulk_ce = 1.2e-3;            // 1, moisture transfer coefficient over water
  double cp_air = constants::kCpAir;  // J kg-1 K-1
  double latent_vaporisation = constants::kLatentVaporisation;  // J kg-1
  double sigma = constants::kStefanBoltzmann;                   // W m-2 K-4
};

/// Atmospheric state over a cell's open water.
struct OpenWaterForcing {
  double sw_down = 0;                   // W m-2
  double lw_down = 0;                   // W m-2
  double t_air = 273.15;                // K
  double q_air = 0;                     // kg kg-1
  double wind_speed = 0;                // m s-1
  double rho_air = constants::kRhoAir;  // kg m-3
};

/// Net fluxes into the ocean surface per unit open-water area.
struct OpenWaterFlux {
  double sw_net = 0;       // W m-2, (1 - alpha_o) SW
  double lw_net = 0;       // W m-2, eps (LW_down - sigma T^4)
  double sensible = 0;     // W m-2
  double latent = 0;       // W m-2
  double net = 0;          // W m-2, sum of the four
  double evaporation = 0;  // kg m-2 s-1, > 0 = water leaves the ocean
};

/// Saturation specific humidity over sea water (Large & Yeager 2004):
/// q_sat = 0.98 (640380 kg m-3 / rho_a) exp(-5107.4 K / T).
double qsat_water(double t, double rho_air);

/// Open-water surface fluxes at sea-surface temperature `sst` (K).
OpenWaterFlux open_water_flux(const OpenWaterParams& p, const OpenWaterForcing& f, double sst);

struct SlabOceanParams {
  double mixed_layer_depth = 30.0;          // m, h_ml
  double rho_water = constants::kRhoWater;  // kg m-3
  double cp_water = constants::kCpWater;    // J kg-1 K-1
  double relaxation_time = 0.0;             // s, tau of relaxation to the SST climatology (0: off)
  double deep_heat_flux = 0.0;              // W m-2 into the mixed layer from below (> 0 warms)
  double rho_ice = constants::kRhoIce;      // kg m-3 (frazil volume)
  double latent_fusion = constants::kLatentFusion;  // J kg-1
  double ice_salinity = 4.0;                        // psu, salinity of new ice (salt flux)
};

/// Per-cell arrays for one slab-ocean step (all the same length: the number of cells).
struct SlabOceanCells {
  std::span<double> sst;                    // K, prognostic, updated
  std::span<double> frazil_volume;          // m3, new-ice volume waiting to become an element
  std::span<const double> cell_area;        // m2, ocean area of the cell
  std::span<const double> open_area;        // m2, open-water area of the cell
  std::span<const double> salinity;         // psu (freezing point T_f = T0 - 0.054 S)
  std::span<const double> open_water_heat;  // W m-2 net into the ocean over open water
  std::span<const double> ice_heat;         // J this step from the ice into the cell (sum of
                                            // the elements' heat_to_ocean, lateral melt and
                                            // removal bookings; < 0 cools)
  std::span<const double> sst_climatology;  // K, target of the relaxation; empty = none
};

/// Energy and new-ice totals of a slab step (J and kg, sums over cells).
struct SlabOceanTotals {
  double heat_open_water = 0;      // J through the open water surface
  double heat_from_ice = 0;        // J from the ice (ice_heat)
  double heat_deep = 0;            // J from below
  double heat_relaxation = 0;      // J added by the relaxation
  double heat_frazil = 0;          // J released by freezing (= L_f frazil_mass)
  double frazil_mass = 0;          // kg of new ice formed (sidmassgrowthwat)
  double freshwater_to_ocean = 0;  // kg, -frazil_mass
  double salt_to_ocean = 0;        // kg, -S_ice/1000 frazil_mass
  double heat_content_change = 0;  // J, sum of rho c h A_cell dSST
};

/// Advance the mixed layer of every cell by dt. Per cell:
///   rho_w c_w h_ml A_cell dSST = [open_water_heat A_open + deep_heat_flux A_cell] dt
///                                + ice_heat + relaxation,
/// relaxation = rho_w c_w h_ml A_cell (SST_clim - SST*) (1 - exp(-dt / tau)) (exact decay).
/// If SST falls below T_f, the deficit rho_w c_w h_ml A_cell (T_f - SST) freezes as frazil
/// of mass deficit / L_f (added to frazil_volume) and SST = T_f. Closure:
///   heat_content_change = heat_open_water + heat_from_ice + heat_deep + heat_relaxation
///                         + heat_frazil  (to round-off).
SlabOceanTotals slab_ocean_step(const SlabOceanParams& p, SlabOceanCells& c, double dt);

/// Cells whose accumulated frazil reaches `element_volume` (m3): candidates for a new element.
std::vector<std::size_t> cells_ready_for_new_element(std::span<const double> frazil_volume,
                                                     double element_volume);

/// Move one element's worth of frazil (element_volume, m3) from the cell's accumulator into
/// a new element; returns the ice mass moved (kg) for the creation booking. The frazil was
/// already booked as growth when it formed, so creation moves mass between two ice stores.
double take_frazil(const SlabOceanParams& p, double& frazil_volume, double element_volume);

struct LateralMeltParams {
  double m1 = 1.6e-6;                     // m s-1 K^-m2, Maykut & Perovich (1987) melt-rate factor
  double m2 = 1.36;                       // 1, exponent of (SST - T_f)
  double floe_diameter = 300.0;           // m, D in the floe-size factor pi / (alpha D)
  double alpha_shape = 0.66;              // 1, Rothrock & Thorndike (1984) floe shape factor
  double rho_ice = constants::kRhoIce;    // kg m-3
  double rho_snow = constants::kRhoSnow;  // kg m-3
  double latent_fusion = constants::kLatentFusion;  // J kg-1
  double ice_salinity = 4.0;                        // psu
};

/// Fraction of the ice area melted laterally in one step in one cell:
///   w_lat = m1 (SST - T_f)^m2 (m s-1),  r_side = w_lat pi / (alpha D) (s-1),
///   f = min(r_side dt, 1), reduced so that f L_f M_cell <= heat_available
/// (M_cell the ice + snow mass in the cell, heat_available = rho_w c_w h_ml A_cell
/// (SST - T_f), J). Zero when SST <= T_f.
double lateral_melt_fraction(const LateralMeltParams& p, double sst, double t_freeze, double dt,
                             double ice_snow_mass_in_cell, double heat_available);

/// lateral_melt_fraction for every cell: heat_available = rho_w c_w h_ml A_cell (SST - T_f)
/// of the slab mixed layer, T_f from the cell salinity. All arrays have one value per cell.
void lateral_melt_fractions(const LateralMeltParams& p, const SlabOceanParams& slab,
                            std::span<const double> sst, std::span<const double> salinity,
                            std::span<const double> cell_area,
                            std::span<const double> ice_snow_mass, double dt,
                            std::span<double> fraction);

/// What lateral melt of a fraction f of one element moves (area, volume and snow scale by
/// 1 - f, thickness unchanged).
struct LateralMeltBooking {
  double area = 0;                 // m2 removed
  double ice_mass = 0;             // kg melted (sidmasslat)
  double snow_mass = 0;            // kg melted
  double heat_to_ocean = 0;        // J, -L_f (ice + snow mass): taken from the mixed layer
  double freshwater_to_ocean = 0;  // kg
  double salt_to_ocean = 0;        // kg
};
LateralMeltBooking lateral_melt_element(const LateralMeltParams& p, double fraction,
                                        ColumnState& s);
void accumulate(LateralMeltBooking& acc, const LateralMeltBooking& b);

}  // namespace floes::thermo
