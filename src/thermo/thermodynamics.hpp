#pragma once
// The thermodynamics slot (STYLE rule 2): chosen once by name from `thermo.model`,
// `none` (does nothing, costs nothing) or `zero_layer` (column.hpp applied to every
// mobile element). The slot works on plain arrays (views of the ElementStore fields and
// per-element forcing sampled by the caller), so it depends on core only.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "thermo/column.hpp"
#include "thermo/open_water.hpp"
#include "thermo/semtner_fletcher.hpp"

namespace floes {
class Schema;
class Config;
}  // namespace floes

namespace floes::thermo {

/// Views of the element state the slot reads and writes (ElementStore fields of the same
/// names). `kind` holds ElementKind values: 1 (Fixed, coast) elements are skipped.
struct ElementColumns {
  std::span<double> ice_area;             // A, m2
  std::span<double> ice_volume;           // V, m3
  std::span<double> snow_volume;          // V_s, m3
  std::span<double> surface_temperature;  // T_s, K
  std::span<const std::uint8_t> kind;     // ElementKind (0 mobile, 1 fixed)
  std::size_t size() const { return ice_area.size(); }
};
inline constexpr std::uint8_t kFixedKind = 1;  // ElementKind::Fixed

/// Per-element forcing sampled at element centres (grid -> element). Each array has one
/// value per element, or exactly one value used for every element (uniform forcing).
/// `sensible`/`latent` are optional: empty = bulk formulae, otherwise prescribed fluxes.
/// `ocean_heat_flux` is read only with thermo.ocean_heat_flux_mode = prescribed;
/// `ocean_stress` only with bulk.
struct ElementForcing {
  std::span<const double> sw_down;          // W m-2 (Faxa_swdn)
  std::span<const double> lw_down;          // W m-2 (Faxa_lwdn)
  std::span<const double> t_air;            // K (Sa_tbot)
  std::span<const double> q_air;            // kg kg-1 (Sa_shum)
  std::span<const double> wind_speed;       // m s-1 (|Sa_u, Sa_v|)
  std::span<const double> rho_air;          // kg m-3 (Sa_dens)
  std::span<const double> snowfall;         // kg m-2 s-1 (Faxa_snow)
  std::span<const double> rain;             // kg m-2 s-1 (Faxa_rain)
  std::span<const double> t_water;          // K (So_t)
  std::span<const double> s_water;          // psu (So_s)
  std::span<const double> ocean_stress;     // N m-2, |tau_w| (from the dynamics' ocean drag)
  std::span<const double> ocean_heat_flux;  // W m-2 (Fioo_q style, ocean -> ice)
  std::span<const double> sensible;         // W m-2, optional
  std::span<const double> latent;           // W m-2, optional
  std::span<const double> albedo = {};  // 1, optional: prescribed broadband albedo (empty = scheme)
  // W m-2, optional: bound of the bulk flux (ColumnForcing::ocean_heat_flux_max)
  std::span<const double> ocean_heat_flux_max = {};
};

/// Budget totals over all elements of one call: the sum of the per-element ColumnBudget
/// terms (in element order) and counts.
struct ThermoTotals {
  ColumnBudget sum;         // albedo and newton_iterations fields: max over elements
  std::size_t columns = 0;  // mobile elements processed
  std::size_t flagged = 0;  // elements flagged for removal
};

/// Add the budget terms of b into acc (masses, energies, exchanges).
void accumulate(ColumnBudget& acc, const ColumnBudget& b);

class Thermodynamics {
 public:
  virtual ~Thermodynamics() = default;
  virtual std::string name() const = 0;

  /// Vertical thermodynamics of every mobile element over dt (s). `per_element`, when not
  /// null, is resized to the element count and receives each element's budget (fixed
  /// elements: zeros), for the element -> grid remap of fluxes to the ocean. `remove` is
  /// resized to the element count; elements whose ice area is below a_min or whose ice is
  /// gone get 1 (the caller removes them and books book_removal() for each).
  virtual ThermoTotals step_columns(double dt, ElementColumns& e, const ElementForcing& f,
                                    std::vector<ColumnBudget>* per_element,
                                    std::vector<char>& remove) const = 0;

  /// Lateral melt: element i loses the fraction fraction[i] of its area, ice and snow
  /// (lateral_melt_fraction() per cell, sampled at the element). Returns the bookings
  /// summed; `per_element` (optional) receives each. Flags elements as step_columns does,
  /// but adds to `remove`: flags already set (by step_columns) are kept; `remove` is
  /// resized (to zeros) only when its length is not the element count.
  virtual LateralMeltBooking apply_lateral_melt(ElementColumns& e, std::span<const double> fraction,
                                                std::vector<LateralMeltBooking>* per_element,
                                                std::vector<char>& remove) const = 0;

  /// Parameters of the column kernel (used for bookings by the caller).
  virtual const ZeroLayerParams& params() const = 0;
};

/// Slot-level options beyond the kernel parameters.
struct ThermoOptions {
  double a_min = 1.0e3;    // m2, elements below this ice area are flagged for removal
  double h_min_new = 0.1;  // m, thickness of new elements made from frazil
};

/// Declare every thermo.* key (model choice, albedo, i0, ocean flux mode, new ice, lateral
/// melt, slab ocean).
void declare_config(Schema& schema);
/// Kernel parameters, options and open-water parameters from a validated config.
ZeroLayerParams zero_layer_params(const Config& config);
ThermoOptions thermo_options(const Config& config);
LateralMeltParams lateral_melt_params(const Config& config);
SlabOceanParams slab_ocean_params(const Config& config);
OpenWaterParams open_water_params(const Config& config);

/// Options of the Semtner/Fletcher climatology declared here (thermo.semtner.months,
/// thermo.semtner.albedo): the month conversion of the monthly totals, and whether the MU71
/// monthly albedo is prescribed (then pass SemtnerFletcherForcing::albedo_mu71 as
/// ElementForcing::albedo).
MonthConversion semtner_month_conversion(const Config& config);
bool semtner_mu71_albedo(const Config& config);

/// The slot selected by `thermo.model`.
std::unique_ptr<Thermodynamics> make_thermodynamics(const Config& config);
/// Direct construction (tests, couplers): name is "none" or "zero_layer".
std::unique_ptr<Thermodynamics> make_thermodynamics(const std::string& name,
                                                    const ZeroLayerParams& params,
                                                    const ThermoOptions& options);

}  // namespace floes::thermo
