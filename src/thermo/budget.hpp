#pragma once
// Ice and snow mass budget of one coupling step with every source and sink named (issue 5;
// CMIP6 SIMIP names where they exist), assembled from the bookings of the column kernel,
// lateral melt, element removal and frazil, and a closure check that fails loudly.
//
// The ice store is the ice in elements plus the frazil waiting in the cells' accumulators
// (formed, booked as sidmassgrowthwat, not yet an element); creating an element moves mass
// between the two and is not a budget term.
#include <string>

#include "thermo/column.hpp"
#include "thermo/open_water.hpp"

namespace floes::thermo {

struct ThermoTotals;

/// Masses in kg over one step (all >= 0 except where noted).
struct MassBudget {
  double growth_bottom = 0;      // sidmassgrowthbot: basal congelation growth
  double growth_water = 0;       // sidmassgrowthwat: frazil formed in open water
  double snow_ice = 0;           // sidmasssi: snow turned into ice (ice +, snow -)
  double melt_top = 0;           // sidmassmelttop: ice melted at the surface
  double melt_bottom = 0;        // sidmassmeltbot: ice melted at the base
  double melt_lateral = 0;       // sidmasslat: ice melted laterally
  double sublimation = 0;        // sidmassevapsubl (ice part, > 0 = loss)
  double removed_ice = 0;        // ice of removed elements (to the ocean)
  double snowfall = 0;           // sndmasssnf
  double snow_melt = 0;          // sndmassmelt: snow melted at the surface and at the base
  double snow_sublimation = 0;   // sndmasssubl (> 0 = loss)
  double snow_condensation = 0;  // deposition onto the snow
  double snow_lateral = 0;       // snow melted with the laterally melted ice
  double removed_snow = 0;       // snow of removed elements

  double net_ice() const {
    return growth_bottom + growth_water + snow_ice - melt_top - melt_bottom - melt_lateral -
           sublimation - removed_ice;
  }
  double net_snow() const {
    return snowfall + snow_condensation - snow_melt - snow_sublimation - snow_ice - snow_lateral -
           removed_snow;
  }
  /// Sum of the magnitudes of all terms (scale for closure tolerances).
  double magnitude() const;

  void add_columns(const ColumnBudget& b);
  void add_lateral(const LateralMeltBooking& b);
  void add_removal(const RemovalBooking& b);
  void add_frazil(const SlabOceanTotals& t) { growth_water += t.frazil_mass; }
};

/// Check d(mass) = net over a step. `mass_before`/`mass_after` are the ice + snow mass of
/// the store (elements + pending frazil). Throws InstabilityError naming every term when
/// |residual| > rel_tol (mass_before + magnitude). Returns the relative residual.
double check_mass_closure(const MassBudget& b, double mass_before, double mass_after,
                          double rel_tol, const std::string& where);

/// Text "name = value kg" of every term, for messages and logs.
std::string describe(const MassBudget& b);

}  // namespace floes::thermo
