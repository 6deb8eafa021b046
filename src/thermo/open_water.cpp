#include "thermo/open_water.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace floes::thermo {

double qsat_water(double t, double rho_air) {
  return 0.98 * 640380.0 / rho_air * std::exp(-5107.4 / t);
}

OpenWaterFlux open_water_flux(const OpenWaterParams& p, const OpenWaterForcing& f, double sst) {
  OpenWaterFlux r;
  r.sw_net = (1.0 - p.albedo) * f.sw_down;
  const double t2 = sst * sst;
  r.lw_net = p.emissivity * (f.lw_down - p.sigma * t2 * t2);
  r.sensible = f.rho_air * p.cp_air * p.bulk_ch * f.wind_speed * (f.t_air - sst);
  const double evap = f.rho_air * p.bulk_ce * f.wind_speed * (qsat_water(sst, f.rho_air) - f.q_air);
  r.evaporation = evap;
  r.latent = -p.latent_vaporisation * evap;
  r.net = r.sw_net + r.lw_net + r.sensible + r.latent;
  return r;
}

SlabOceanTotals slab_ocean_step(const SlabOceanParams& p, SlabOceanCells& c, double dt) {
  const std::size_t n = c.sst.size();
  auto check = [&](std::size_t m, const char* name) {
    if (m != n) {
      std::ostringstream s;
      s << "slab ocean: array '" << name << "' has " << m << " values for " << n
        << " cells; give one value per cell";
      throw InputError(s.str());
    }
  };
  check(c.frazil_volume.size(), "frazil_volume");
  check(c.cell_area.size(), "cell_area");
  check(c.open_area.size(), "open_area");
  check(c.salinity.size(), "salinity");
  check(c.open_water_heat.size(), "open_water_heat");
  check(c.ice_heat.size(), "ice_heat");
  const bool relax = p.relaxation_time > 0 && !c.sst_climatology.empty();
  if (relax) check(c.sst_climatology.size(), "sst_climatology");
  const double relax_factor = relax ? -std::expm1(-dt / p.relaxation_time) : 0.0;

  SlabOceanTotals t;
  for (std::size_t i = 0; i < n; ++i) {
    const double cap = p.rho_water * p.cp_water * p.mixed_layer_depth * c.cell_area[i];  // J K-1
    if (!(cap > 0)) continue;  // land or empty cell
    const double e_open = c.open_water_heat[i] * c.open_area[i] * dt;
    const double e_deep = p.deep_heat_flux * c.cell_area[i] * dt;
    const double e_ice = c.ice_heat[i];
    const double sst0 = c.sst[i];
    double sst = sst0 + (e_open + e_deep + e_ice) / cap;
    double e_relax = 0;
    if (relax) {
      e_relax = cap * (c.sst_climatology[i] - sst) * relax_factor;
      sst += e_relax / cap;
    }
    const double t_f = freezing_temperature(c.salinity[i]);
    double e_frazil = 0;
    if (sst < t_f) {
      e_frazil = cap * (t_f - sst);  // J released by freezing, brings SST back to T_f
      const double mass = e_frazil / p.latent_fusion;
      c.frazil_volume[i] += mass / p.rho_ice;
      t.frazil_mass += mass;
      sst = t_f;
    }
    c.sst[i] = sst;
    t.heat_open_water += e_open;
    t.heat_deep += e_deep;
    t.heat_from_ice += e_ice;
    t.heat_relaxation += e_relax;
    t.heat_frazil += e_frazil;
    t.heat_content_change += cap * (sst - sst0);
  }
  t.freshwater_to_ocean = -t.frazil_mass;
  t.salt_to_ocean = -1e-3 * p.ice_salinity * t.frazil_mass;
  return t;
}

std::vector<std::size_t> cells_ready_for_new_element(std::span<const double> frazil_volume,
                                                     double element_volume) {
  std::vector<std::size_t> ready;
  for (std::size_t i = 0; i < frazil_volume.size(); ++i) {
    if (frazil_volume[i] >= element_volume) ready.push_back(i);
  }
  return ready;
}

double take_frazil(const SlabOceanParams& p, double& frazil_volume, double element_volume) {
  if (element_volume > frazil_volume) {
    std::ostringstream s;
    s << "new ice: asked for " << element_volume << " m3 of frazil but the cell holds "
      << frazil_volume << " m3; call cells_ready_for_new_element first";
    throw InputError(s.str());
  }
  frazil_volume -= element_volume;
  return p.rho_ice * element_volume;
}

double lateral_melt_fraction(const LateralMeltParams& p, double sst, double t_freeze, double dt,
                             double ice_snow_mass_in_cell, double heat_available) {
  const double dT = sst - t_freeze;
  if (!(dT > 0) || !(ice_snow_mass_in_cell > 0) || !(heat_available > 0)) return 0.0;
  const double w_lat = p.m1 * std::pow(dT, p.m2);                                    // m s-1
  const double r_side = w_lat * constants::kPi / (p.alpha_shape * p.floe_diameter);  // s-1
  double f = std::min(r_side * dt, 1.0);
  const double need = f * p.latent_fusion * ice_snow_mass_in_cell;  // J
  if (need > heat_available) f *= heat_available / need;
  return f;
}

void lateral_melt_fractions(const LateralMeltParams& p, const SlabOceanParams& slab,
                            std::span<const double> sst, std::span<const double> salinity,
                            std::span<const double> cell_area,
                            std::span<const double> ice_snow_mass, double dt,
                            std::span<double> fraction) {
  const std::size_t n = sst.size();
  if (salinity.size() != n || cell_area.size() != n || ice_snow_mass.size() != n ||
      fraction.size() != n) {
    throw InputError(
        "lateral melt: arrays sst, salinity, cell_area, ice_snow_mass and fraction must have "
        "one value per cell");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double t_f = freezing_temperature(salinity[i]);
    const double heat =
        slab.rho_water * slab.cp_water * slab.mixed_layer_depth * cell_area[i] * (sst[i] - t_f);
    fraction[i] = lateral_melt_fraction(p, sst[i], t_f, dt, ice_snow_mass[i], heat);
  }
}

LateralMeltBooking lateral_melt_element(const LateralMeltParams& p, double fraction,
                                        ColumnState& s) {
  LateralMeltBooking b;
  if (!(fraction > 0)) return b;
  if (fraction > 1.0 || !std::isfinite(fraction)) {
    std::ostringstream m;
    m << "lateral melt: fraction " << fraction << " is outside [0, 1]";
    throw InstabilityError(m.str());
  }
  const double keep = 1.0 - fraction;
  const double a_new = s.ice_area * keep;
  const double v_new = s.ice_volume * keep;
  const double vs_new = s.snow_volume * keep;
  b.area = s.ice_area - a_new;
  b.ice_mass = p.rho_ice * s.ice_volume - p.rho_ice * v_new;
  b.snow_mass = p.rho_snow * s.snow_volume - p.rho_snow * vs_new;
  b.heat_to_ocean = -p.latent_fusion * (b.ice_mass + b.snow_mass);
  b.freshwater_to_ocean = b.ice_mass + b.snow_mass;
  b.salt_to_ocean = 1e-3 * p.ice_salinity * b.ice_mass;
  s.ice_area = a_new;
  s.ice_volume = v_new;
  s.snow_volume = vs_new;
  return b;
}

void accumulate(LateralMeltBooking& acc, const LateralMeltBooking& b) {
  acc.area += b.area;
  acc.ice_mass += b.ice_mass;
  acc.snow_mass += b.snow_mass;
  acc.heat_to_ocean += b.heat_to_ocean;
  acc.freshwater_to_ocean += b.freshwater_to_ocean;
  acc.salt_to_ocean += b.salt_to_ocean;
}

}  // namespace floes::thermo
