#pragma once
// The coupling fields (PHYSICS §8) with the names of CICE's NUOPC cap. Imports are set on the
// grid by a coupler or by the driver's data models before Model::advance; exports are filled
// by the Remap/Export stage of Model::advance. All are cell-centred, on floes' grid
// (index j * nx + i), in the units listed; fluxes follow CICE's sign convention (positive
// downward, into the ice or ocean).
#include <string>
#include <vector>

namespace floes {

struct CouplingFieldInfo {
  std::string name;       // NUOPC short name, e.g. "So_t"
  std::string units;      // UDUNITS-2 string
  std::string long_name;
  double default_value;   // used until the field is set
};

/// Fields a host may set (So_t, So_s, So_u, So_v, So_dhdx, So_dhdy, Fioo_q, Sa_u, Sa_v,
/// Sa_tbot, Sa_shum, Sa_pbot, Sa_dens, Faxa_lwdn, Faxa_swdn, Faxa_snow, Faxa_rain).
const std::vector<CouplingFieldInfo>& import_field_info();
/// Fields floes computes (Si_ifrac, Si_t, Si_vice, Si_vsno, albedos, Faii_*, Fioi_*).
const std::vector<CouplingFieldInfo>& export_field_info();
/// nullptr when the name is not a coupling field.
const CouplingFieldInfo* find_import_field(const std::string& name);
const CouplingFieldInfo* find_export_field(const std::string& name);

}  // namespace floes
