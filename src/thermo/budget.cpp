#include "thermo/budget.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace floes::thermo {

double MassBudget::magnitude() const {
  return std::abs(growth_bottom) + std::abs(growth_water) + std::abs(snow_ice) +
         std::abs(melt_top) + std::abs(melt_bottom) + std::abs(melt_lateral) +
         std::abs(sublimation) + std::abs(removed_ice) + std::abs(snowfall) + std::abs(snow_melt) +
         std::abs(snow_sublimation) + std::abs(snow_condensation) + std::abs(snow_lateral) +
         std::abs(removed_snow);
}

void MassBudget::add_columns(const ColumnBudget& b) {
  growth_bottom += b.basal_growth;
  snow_ice += b.snow_to_ice;
  melt_top += b.top_melt_ice;
  melt_bottom += b.basal_melt_ice;
  sublimation += b.sublimation_ice - b.condensation_ice;
  snowfall += b.snowfall;
  snow_melt += b.top_melt_snow + b.basal_melt_snow;
  snow_sublimation += b.sublimation_snow;
  snow_condensation += b.condensation_snow;
}

void MassBudget::add_lateral(const LateralMeltBooking& b) {
  melt_lateral += b.ice_mass;
  snow_lateral += b.snow_mass;
}

void MassBudget::add_removal(const RemovalBooking& b) {
  removed_ice += b.ice_mass;
  removed_snow += b.snow_mass;
}

std::string describe(const MassBudget& b) {
  std::ostringstream s;
  s.precision(10);
  s << "sidmassgrowthbot = " << b.growth_bottom << " kg, sidmassgrowthwat = " << b.growth_water
    << " kg, sidmasssi = " << b.snow_ice << " kg, sidmassmelttop = " << b.melt_top
    << " kg, sidmassmeltbot = " << b.melt_bottom << " kg, sidmasslat = " << b.melt_lateral
    << " kg, sidmassevapsubl = " << b.sublimation << " kg, removed ice = " << b.removed_ice
    << " kg, sndmasssnf = " << b.snowfall << " kg, sndmassmelt = " << b.snow_melt
    << " kg, sndmasssubl = " << b.snow_sublimation
    << " kg, snow deposition = " << b.snow_condensation
    << " kg, snow lateral melt = " << b.snow_lateral << " kg, removed snow = " << b.removed_snow
    << " kg";
  return s.str();
}

double check_mass_closure(const MassBudget& b, double mass_before, double mass_after,
                          double rel_tol, const std::string& where) {
  const double resid = (mass_after - mass_before) - (b.net_ice() + b.net_snow());
  const double scale = std::abs(mass_before) + b.magnitude();
  const double rel = scale > 0 ? std::abs(resid) / scale : std::abs(resid);
  if (!(rel <= rel_tol)) {
    std::ostringstream s;
    s.precision(10);
    s << where << ": ice + snow mass budget does not close: change " << (mass_after - mass_before)
      << " kg, named terms " << (b.net_ice() + b.net_snow()) << " kg, residual " << resid << " kg ("
      << rel << " relative, limit " << rel_tol << "). Terms: " << describe(b)
      << ". A process changed the ice or snow without booking it.";
    throw InstabilityError(s.str());
  }
  return rel;
}

}  // namespace floes::thermo
