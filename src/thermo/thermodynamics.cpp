#include "thermo/thermodynamics.hpp"

#include <algorithm>
#include <sstream>

#include "core/config.hpp"
#include "core/error.hpp"

namespace floes::thermo {
namespace {

/// Value i of a forcing array: one value per element, or one value for all.
inline double at(std::span<const double> v, std::size_t i) {
  return v.size() == 1 ? v[0] : v[i];
}

void check_forcing_size(std::span<const double> v, const char* name, std::size_t n, bool required) {
  if (v.empty() && !required) return;
  if (v.size() != n && v.size() != 1) {
    std::ostringstream s;
    s << "thermodynamics: forcing array '" << name << "' has " << v.size() << " values for " << n
      << " elements; give one value per element or a single value for all";
    throw InputError(s.str());
  }
}

void check_columns(const ElementColumns& e) {
  const std::size_t n = e.size();
  if (e.ice_volume.size() != n || e.snow_volume.size() != n || e.surface_temperature.size() != n ||
      e.kind.size() != n) {
    throw InputError(
        "thermodynamics: element arrays ice_area, ice_volume, snow_volume, "
        "surface_temperature and kind must have the same length");
  }
}

class NoThermodynamics final : public Thermodynamics {
 public:
  NoThermodynamics(const ZeroLayerParams& p, const ThermoOptions& o) : params_(p), options_(o) {}
  std::string name() const override { return "none"; }
  ThermoTotals step_columns(double, ElementColumns& e, const ElementForcing&,
                            std::vector<ColumnBudget>* per_element,
                            std::vector<char>& remove) const override {
    if (per_element) per_element->assign(e.size(), ColumnBudget{});
    remove.assign(e.size(), 0);
    return {};
  }
  LateralMeltBooking apply_lateral_melt(ElementColumns& e, std::span<const double>,
                                        std::vector<LateralMeltBooking>* per_element,
                                        std::vector<char>& remove) const override {
    if (per_element) per_element->assign(e.size(), LateralMeltBooking{});
    if (remove.size() != e.size()) remove.assign(e.size(), 0);
    return {};
  }
  const ZeroLayerParams& params() const override { return params_; }

 private:
  ZeroLayerParams params_;
  ThermoOptions options_;
};

class ZeroLayerThermodynamics final : public Thermodynamics {
 public:
  ZeroLayerThermodynamics(const ZeroLayerParams& p, const ThermoOptions& o)
      : params_(p), options_(o) {
    if (p.brine_reservoir) {
      throw ConfigError(
          "thermo.brine_reservoir: the element store holds no reservoir heat, so the brine "
          "reservoir is available in the column model only (zero_layer_step, T2); set "
          "thermo.brine_reservoir: false for a model run");
    }
    lateral_.rho_ice = p.rho_ice;
    lateral_.rho_snow = p.rho_snow;
    lateral_.latent_fusion = p.latent_fusion;
    lateral_.ice_salinity = p.ice_salinity;
  }
  std::string name() const override { return "zero_layer"; }

  ThermoTotals step_columns(double dt, ElementColumns& e, const ElementForcing& f,
                            std::vector<ColumnBudget>* per_element,
                            std::vector<char>& remove) const override {
    check_columns(e);
    const std::size_t n = e.size();
    check_forcing_size(f.sw_down, "sw_down", n, true);
    check_forcing_size(f.lw_down, "lw_down", n, true);
    check_forcing_size(f.t_air, "t_air", n, true);
    check_forcing_size(f.q_air, "q_air", n, true);
    check_forcing_size(f.wind_speed, "wind_speed", n, true);
    check_forcing_size(f.rho_air, "rho_air", n, true);
    check_forcing_size(f.snowfall, "snowfall", n, true);
    check_forcing_size(f.rain, "rain", n, true);
    check_forcing_size(f.t_water, "t_water", n, true);
    check_forcing_size(f.s_water, "s_water", n, true);
    const bool bulk = params_.ocean_mode == OceanHeatFluxMode::Bulk;
    check_forcing_size(f.ocean_stress, "ocean_stress", n, bulk);
    check_forcing_size(f.ocean_heat_flux, "ocean_heat_flux", n, !bulk);
    const bool prescribed = !f.sensible.empty() || !f.latent.empty();
    check_forcing_size(f.sensible, "sensible", n, prescribed);
    check_forcing_size(f.latent, "latent", n, prescribed);
    check_forcing_size(f.albedo, "albedo", n, false);
    check_forcing_size(f.ocean_heat_flux_max, "ocean_heat_flux_max", n, false);

    if (per_element) per_element->assign(n, ColumnBudget{});
    remove.assign(n, 0);
    ThermoTotals tot;
    if (n == 0) return tot;
    ColumnForcing cf;
    cf.prescribed_turbulent = prescribed;
    cf.prescribed_albedo = !f.albedo.empty();
    for (std::size_t i = 0; i < n; ++i) {
      if (e.kind[i] == kFixedKind) continue;
      cf.sw_down = at(f.sw_down, i);
      cf.lw_down = at(f.lw_down, i);
      cf.t_air = at(f.t_air, i);
      cf.q_air = at(f.q_air, i);
      cf.wind_speed = at(f.wind_speed, i);
      cf.rho_air = at(f.rho_air, i);
      cf.snowfall = at(f.snowfall, i);
      cf.rain = at(f.rain, i);
      cf.t_water = at(f.t_water, i);
      cf.s_water = at(f.s_water, i);
      cf.ocean_stress = bulk ? at(f.ocean_stress, i) : 0.0;
      cf.ocean_heat_flux = bulk ? 0.0 : at(f.ocean_heat_flux, i);
      if (prescribed) {
        cf.sensible = at(f.sensible, i);
        cf.latent = at(f.latent, i);
      }
      if (cf.prescribed_albedo) cf.albedo = at(f.albedo, i);
      if (!f.ocean_heat_flux_max.empty()) cf.ocean_heat_flux_max = at(f.ocean_heat_flux_max, i);
      ColumnState s{e.ice_area[i], e.ice_volume[i], e.snow_volume[i], e.surface_temperature[i]};
      const ColumnBudget b = zero_layer_step(params_, cf, dt, s);
      e.ice_volume[i] = s.ice_volume;
      e.snow_volume[i] = s.snow_volume;
      e.surface_temperature[i] = s.t_surface;
      accumulate(tot.sum, b);
      ++tot.columns;
      if (per_element) (*per_element)[i] = b;
      if (flag(s)) {
        remove[i] = 1;
        ++tot.flagged;
      }
    }
    return tot;
  }

  LateralMeltBooking apply_lateral_melt(ElementColumns& e, std::span<const double> fraction,
                                        std::vector<LateralMeltBooking>* per_element,
                                        std::vector<char>& remove) const override {
    check_columns(e);
    const std::size_t n = e.size();
    check_forcing_size(fraction, "lateral melt fraction", n, true);
    if (per_element) per_element->assign(n, LateralMeltBooking{});
    if (remove.size() != n) remove.assign(n, 0);  // keep flags already set (step_columns)
    LateralMeltBooking tot;
    for (std::size_t i = 0; i < n; ++i) {
      if (e.kind[i] == kFixedKind) continue;
      ColumnState s{e.ice_area[i], e.ice_volume[i], e.snow_volume[i], e.surface_temperature[i]};
      const LateralMeltBooking b = lateral_melt_element(lateral_, at(fraction, i), s);
      e.ice_area[i] = s.ice_area;
      e.ice_volume[i] = s.ice_volume;
      e.snow_volume[i] = s.snow_volume;
      accumulate(tot, b);
      if (per_element) (*per_element)[i] = b;
      if (flag(s)) remove[i] = 1;
    }
    return tot;
  }

  const ZeroLayerParams& params() const override { return params_; }

 private:
  bool flag(const ColumnState& s) const {
    return s.ice_area < options_.a_min || !(s.ice_volume > 0);
  }
  ZeroLayerParams params_;
  ThermoOptions options_;
  LateralMeltParams lateral_;
};

}  // namespace

void accumulate(ColumnBudget& acc, const ColumnBudget& b) {
  acc.basal_growth += b.basal_growth;
  acc.top_melt_ice += b.top_melt_ice;
  acc.top_melt_snow += b.top_melt_snow;
  acc.basal_melt_ice += b.basal_melt_ice;
  acc.basal_melt_snow += b.basal_melt_snow;
  acc.snow_to_ice += b.snow_to_ice;
  acc.snowfall += b.snowfall;
  acc.sublimation_ice += b.sublimation_ice;
  acc.sublimation_snow += b.sublimation_snow;
  acc.condensation_snow += b.condensation_snow;
  acc.condensation_ice += b.condensation_ice;
  acc.rain += b.rain;
  acc.vapour_from_ocean += b.vapour_from_ocean;
  acc.heat_top_melt += b.heat_top_melt;
  acc.heat_basal += b.heat_basal;
  acc.heat_atm += b.heat_atm;
  acc.heat_conductive += b.heat_conductive;
  acc.heat_ocean_used += b.heat_ocean_used;
  acc.sw_absorbed += b.sw_absorbed;
  acc.sw_penetrating += b.sw_penetrating;
  acc.heat_sensible += b.heat_sensible;
  acc.heat_latent += b.heat_latent;
  acc.lw_up += b.lw_up;
  acc.heat_to_ocean += b.heat_to_ocean;
  acc.freshwater_to_ocean += b.freshwater_to_ocean;
  acc.salt_to_ocean += b.salt_to_ocean;
  acc.albedo = std::max(acc.albedo, b.albedo);
  acc.newton_iterations = std::max(acc.newton_iterations, b.newton_iterations);
}

void declare_config(Schema& s) {
  s.add_choice("thermo.model", "zero_layer", {"none", "zero_layer"},
               "Thermodynamics: none (ice neither grows nor melts) or zero_layer (Semtner 1976)");
  s.add_double("thermo.albedo_ice", 0.64, "1", 0.0, 1.0, "Albedo of cold bare thick ice");
  s.add_double("thermo.albedo_snow", 0.80, "1", 0.0, 1.0, "Albedo of cold dry snow");
  s.add_double("thermo.albedo_ice_melt_drop", 0.0, "1", 0.0, 1.0,
               "Reduction of the ice albedo at the melting point (ramped over melt_range)");
  s.add_double("thermo.albedo_snow_melt_drop", 0.05, "1", 0.0, 1.0,
               "Reduction of the snow albedo at the melting point (ramped over melt_range)");
  s.add_double("thermo.albedo_melt_range", 1.0, "K", 0.0, 20.0,
               "Width below the melting point over which albedos drop to their melting values");
  s.add_double("thermo.albedo_ocean", 0.06, "1", 0.0, 1.0,
               "Open-water albedo (also the thin-ice limit of the ice albedo)");
  s.add_double("thermo.albedo_h_ref", 0.5, "m", 0.0, 10.0,
               "Ice thinner than this has its albedo lowered toward the ocean value (0: off)");
  s.add_double("thermo.snow_patch_depth", 0.02, "m", 1e-6, 1.0,
               "Snow depth at which half the surface is snow covered (f_s = h_s/(h_s + this))");
  s.add_double("thermo.i0", 0.17, "1", 0.0, 1.0,
               "Fraction of the net shortwave over bare ice that passes through to the ocean");
  s.add_double("thermo.ice_salinity", 4.0, "1", 0.0, 40.0,
               "Constant bulk ice salinity in psu (g/kg), for the salt flux");
  s.add_double("thermo.bulk_ch", 1.3e-3, "1", 0.0, 0.1, "Bulk sensible-heat coefficient over ice");
  s.add_double("thermo.bulk_ce", 1.3e-3, "1", 0.0, 0.1, "Bulk moisture coefficient over ice");
  s.add_choice("thermo.ocean_heat_flux_mode", "bulk", {"bulk", "prescribed"},
               "Ocean-to-ice heat flux: bulk rho_w c_w c_h u* (T_w - T_f), or prescribed "
               "(the forcing's ocean heat flux)");
  s.add_double("thermo.ocean_ch", 0.006, "1", 0.0, 1.0,
               "Ice-ocean heat transfer coefficient c_h (McPhee 1992)");
  s.add_double("thermo.u_star_min", 5e-4, "m s-1", 0.0, 1.0, "Minimum friction velocity u*");
  s.add_bool("thermo.snow_ice", true,
             "Convert snow to ice when its load pushes the freeboard below zero");
  s.add_bool("thermo.brine_reservoir", false,
             "Semtner (1976) zero-layer brine-pocket reservoir: store the penetrating shortwave "
             "in the ice and release it to a surface that would freeze (column model only)");
  s.add_double("thermo.reservoir_max_fraction", 0.5, "1", 0.0, 0.99,
               "Cap of the brine-pocket reservoir as a fraction of the ice's latent heat "
               "rho_i L_f h");
  s.add_choice("thermo.reservoir_release", "conduction", {"conduction", "surface"},
               "Where the brine-pocket reservoir gives its heat back: to the conductive flux "
               "before it reaches the base, or to a surface that would freeze");
  s.add_choice("thermo.semtner.months", "thirty_day", {"thirty_day", "calendar"},
               "Semtner/Fletcher monthly totals to W m-2: 30-day months (the VERIFICATION.md "
               "table) or each month's own length (annual totals kept)");
  s.add_choice("thermo.semtner.albedo", "scheme", {"scheme", "mu71"},
               "Albedo under the Semtner/Fletcher climatology: floes' scheme, or the monthly "
               "surface albedo of Maykut & Untersteiner (1971)");
  s.add_double("thermo.h_min_new", 0.1, "m", 1e-3, 10.0,
               "Thickness of a new element made from frazil in open water");
  s.add_double("thermo.a_min", 1.0e3, "m2", 0.0, 1e12,
               "Elements whose ice area falls below this are removed (ice and snow to the ocean)");
  s.add_bool("thermo.lateral_melt", true,
             "Lateral melt (Maykut & Perovich 1987) when the water is above freezing");
  s.add_double("thermo.lateral_m1", 1.6e-6, "m s-1", 0.0, 1.0,
               "Lateral melt rate factor m1 in w = m1 (T_w - T_f)^m2 (per K^m2)");
  s.add_double("thermo.lateral_m2", 1.36, "1", 0.0, 5.0, "Lateral melt exponent m2");
  s.add_double("thermo.floe_diameter", 300.0, "m", 1.0, 1e6,
               "Floe diameter D in the lateral melt floe-size factor pi / (0.66 D)");
  s.add_double("thermo.slab_ocean.mixed_layer_depth", 30.0, "m", 0.1, 1e4,
               "Depth of the slab mixed layer");
  s.add_double("thermo.slab_ocean.relaxation_time", 0.0, "s", 0.0, 1e12,
               "Relaxation time of the slab mixed-layer temperature to the freezing point "
               "(thermo.ocean: slab; 0: no relaxation)");
  s.add_double("thermo.slab_ocean.deep_heat_flux", 0.0, "W m-2", -1e3, 1e3,
               "Heat flux into the mixed layer from below (positive warms)");
}

ZeroLayerParams zero_layer_params(const Config& c) {
  ZeroLayerParams p;
  p.albedo.ice_dry = c.get_double("thermo.albedo_ice");
  p.albedo.snow_dry = c.get_double("thermo.albedo_snow");
  p.albedo.ice_melt_drop = c.get_double("thermo.albedo_ice_melt_drop");
  p.albedo.snow_melt_drop = c.get_double("thermo.albedo_snow_melt_drop");
  p.albedo.melt_range = c.get_double("thermo.albedo_melt_range");
  p.albedo.ocean = c.get_double("thermo.albedo_ocean");
  p.albedo.h_ref = c.get_double("thermo.albedo_h_ref");
  p.albedo.h_snow_patch = c.get_double("thermo.snow_patch_depth");
  p.i0 = c.get_double("thermo.i0");
  p.ice_salinity = c.get_double("thermo.ice_salinity");
  p.bulk_ch = c.get_double("thermo.bulk_ch");
  p.bulk_ce = c.get_double("thermo.bulk_ce");
  p.ocean_mode = c.get_string("thermo.ocean_heat_flux_mode") == "prescribed"
                     ? OceanHeatFluxMode::Prescribed
                     : OceanHeatFluxMode::Bulk;
  p.ocean_ch = c.get_double("thermo.ocean_ch");
  p.u_star_min = c.get_double("thermo.u_star_min");
  p.snow_ice = c.get_bool("thermo.snow_ice");
  p.brine_reservoir = c.get_bool("thermo.brine_reservoir");
  p.reservoir_max_fraction = c.get_double("thermo.reservoir_max_fraction");
  p.reservoir_release = c.get_string("thermo.reservoir_release") == "surface"
                            ? ReservoirRelease::Surface
                            : ReservoirRelease::Conduction;
  if (p.albedo.ice_melt_drop > p.albedo.ice_dry) {
    c.fail("thermo.albedo_ice_melt_drop",
           "is larger than thermo.albedo_ice, which would give a negative albedo; lower it");
  }
  if (p.albedo.snow_melt_drop > p.albedo.snow_dry) {
    c.fail("thermo.albedo_snow_melt_drop",
           "is larger than thermo.albedo_snow, which would give a negative albedo; lower it");
  }
  return p;
}

MonthConversion semtner_month_conversion(const Config& c) {
  return c.get_string("thermo.semtner.months") == "calendar" ? MonthConversion::Calendar
                                                             : MonthConversion::ThirtyDay;
}

bool semtner_mu71_albedo(const Config& c) {
  return c.get_string("thermo.semtner.albedo") == "mu71";
}

ThermoOptions thermo_options(const Config& c) {
  ThermoOptions o;
  o.a_min = c.get_double("thermo.a_min");
  o.h_min_new = c.get_double("thermo.h_min_new");
  return o;
}

LateralMeltParams lateral_melt_params(const Config& c) {
  LateralMeltParams p;
  p.m1 = c.get_bool("thermo.lateral_melt") ? c.get_double("thermo.lateral_m1") : 0.0;
  p.m2 = c.get_double("thermo.lateral_m2");
  p.floe_diameter = c.get_double("thermo.floe_diameter");
  p.ice_salinity = c.get_double("thermo.ice_salinity");
  return p;
}

SlabOceanParams slab_ocean_params(const Config& c) {
  SlabOceanParams p;
  p.mixed_layer_depth = c.get_double("thermo.slab_ocean.mixed_layer_depth");
  p.relaxation_time = c.get_double("thermo.slab_ocean.relaxation_time");
  p.deep_heat_flux = c.get_double("thermo.slab_ocean.deep_heat_flux");
  p.ice_salinity = c.get_double("thermo.ice_salinity");
  return p;
}

OpenWaterParams open_water_params(const Config& c) {
  OpenWaterParams p;
  p.albedo = c.get_double("thermo.albedo_ocean");
  return p;
}

std::unique_ptr<Thermodynamics> make_thermodynamics(const Config& c) {
  return make_thermodynamics(c.get_string("thermo.model"), zero_layer_params(c), thermo_options(c));
}

std::unique_ptr<Thermodynamics> make_thermodynamics(const std::string& name,
                                                    const ZeroLayerParams& params,
                                                    const ThermoOptions& options) {
  if (name == "none") return std::make_unique<NoThermodynamics>(params, options);
  if (name == "zero_layer") return std::make_unique<ZeroLayerThermodynamics>(params, options);
  throw ConfigError("thermo.model: unknown thermodynamics '" + name +
                    "'; choose none or zero_layer");
}

}  // namespace floes::thermo
