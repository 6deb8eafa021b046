#include "model/coupling_fields.hpp"

#include <algorithm>

namespace floes {

const std::vector<CouplingFieldInfo>& import_field_info() {
  static const std::vector<CouplingFieldInfo> fields = {
      {"So_t", "K", "sea surface temperature", 271.35},
      {"So_s", "1e-3", "sea surface salinity (psu)", 34.0},
      {"So_u", "m s-1", "eastward surface ocean current", 0.0},
      {"So_v", "m s-1", "northward surface ocean current", 0.0},
      {"So_dhdx", "1", "sea surface slope along grid x (d eta / dx)", 0.0},
      {"So_dhdy", "1", "sea surface slope along grid y (d eta / dy)", 0.0},
      {"Fioo_q", "W m-2", "ocean freezing/melting potential (positive: freezing)", 0.0},
      {"Sa_u", "m s-1", "eastward wind at the lowest atmospheric level", 0.0},
      {"Sa_v", "m s-1", "northward wind at the lowest atmospheric level", 0.0},
      {"Sa_tbot", "K", "air temperature at the lowest atmospheric level", 253.15},
      {"Sa_shum", "kg kg-1", "specific humidity at the lowest atmospheric level", 5e-4},
      {"Sa_pbot", "Pa", "air pressure at the lowest atmospheric level", 101325.0},
      {"Sa_dens", "kg m-3", "air density at the lowest atmospheric level", 1.3},
      {"Faxa_lwdn", "W m-2", "downward longwave radiation", 180.0},
      {"Faxa_swdn", "W m-2", "downward shortwave radiation", 0.0},
      {"Faxa_snow", "kg m-2 s-1", "snowfall (water equivalent)", 0.0},
      {"Faxa_rain", "kg m-2 s-1", "rainfall", 0.0},
  };
  return fields;
}

const std::vector<CouplingFieldInfo>& export_field_info() {
  static const std::vector<CouplingFieldInfo> fields = {
      {"Si_ifrac", "1", "sea-ice area fraction", 0.0},
      {"Si_t", "K", "sea-ice surface temperature (over ice)", 0.0},
      {"Si_vice", "m", "sea-ice volume per unit cell area", 0.0},
      {"Si_vsno", "m", "snow volume per unit cell area", 0.0},
      {"Si_avsdr", "1", "albedo, visible direct", 0.0},
      {"Si_avsdf", "1", "albedo, visible diffuse", 0.0},
      {"Si_anidr", "1", "albedo, near-infrared direct", 0.0},
      {"Si_anidf", "1", "albedo, near-infrared diffuse", 0.0},
      {"Faii_taux", "N m-2", "eastward air-ice stress (per unit ice area)", 0.0},
      {"Faii_tauy", "N m-2", "northward air-ice stress (per unit ice area)", 0.0},
      {"Faii_lat", "W m-2", "latent heat flux (per unit ice area)", 0.0},
      {"Faii_sen", "W m-2", "sensible heat flux (per unit ice area)", 0.0},
      {"Faii_lwup", "W m-2", "upward longwave (per unit ice area)", 0.0},
      {"Faii_evap", "kg m-2 s-1", "evaporation (per unit ice area)", 0.0},
      {"Faii_swnet", "W m-2", "net shortwave (per unit ice area)", 0.0},
      {"Fioi_melth", "W m-2", "heat flux from ice to ocean (per unit ice area)", 0.0},
      {"Fioi_swpen", "W m-2", "shortwave penetrating to the ocean (per unit ice area)", 0.0},
      {"Fioi_meltw", "kg m-2 s-1", "fresh water from ice to ocean (per unit ice area)", 0.0},
      {"Fioi_salt", "kg m-2 s-1", "salt from ice to ocean (per unit ice area)", 0.0},
      {"Fioi_taux", "N m-2", "eastward stress of the ice on the ocean (per unit ice area)", 0.0},
      {"Fioi_tauy", "N m-2", "northward stress of the ice on the ocean (per unit ice area)", 0.0},
  };
  return fields;
}

namespace {
const CouplingFieldInfo* find_in(const std::vector<CouplingFieldInfo>& v, const std::string& n) {
  auto it = std::find_if(v.begin(), v.end(), [&](const CouplingFieldInfo& f) { return f.name == n; });
  return it == v.end() ? nullptr : &*it;
}
}  // namespace

const CouplingFieldInfo* find_import_field(const std::string& n) {
  return find_in(import_field_info(), n);
}
const CouplingFieldInfo* find_export_field(const std::string& n) {
  return find_in(export_field_info(), n);
}

}  // namespace floes
