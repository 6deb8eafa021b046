#include "model/thermo_stage.hpp"

#include <algorithm>
#include <cmath>

#include "core/config.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "model/coupling_fields.hpp"
#include "parallel/exact_sum.hpp"

namespace floes {

using thermo::ColumnBudget;

double StepBudget::relative_error() const {
  if (mass_before <= 0 && mass_after <= 0) return 0.0;
  const double net = terms.net_ice() + terms.net_snow();
  return std::fabs((mass_after - mass_before) - net) / std::max(mass_before, mass_after);
}

void ThermoStage::declare_config(Schema& s) {
  thermo::declare_config(s);
  s.add_choice("thermo.atmosphere", "constant", {"constant", "semtner_fletcher"},
               "atmosphere over the ice when forcing.source = analytic: constant values "
               "(thermo.atm.*) or the Semtner (1976)/Fletcher monthly climatology");
  s.add_double("thermo.atm.sw_down", 0.0, "W m-2", 0.0, 1500.0, "downward shortwave");
  s.add_double("thermo.atm.lw_down", 180.0, "W m-2", 0.0, 600.0, "downward longwave");
  s.add_double("thermo.atm.t_air", 253.15, "K", 150.0, 330.0, "air temperature");
  s.add_double("thermo.atm.q_air", 5e-4, "kg kg-1", 0.0, 0.05, "specific humidity");
  s.add_double("thermo.atm.snowfall", 0.0, "kg m-2 s-1", 0.0, 1.0, "snowfall (water equivalent)");
  s.add_double("thermo.atm.rain", 0.0, "kg m-2 s-1", 0.0, 1.0, "rainfall");
  s.add_double("thermo.semtner.snow_per_year", 0.40, "m", 0.0, 10.0,
               "snow depth falling per year in the Semtner/Fletcher climatology");
  s.add_choice("thermo.semtner.schedule", "maykut_untersteiner", {"maykut_untersteiner", "uniform"},
               "snowfall schedule of the climatology");
  s.add_choice("thermo.ocean", "fixed", {"fixed", "slab"},
               "ocean under and between the ice when forcing.source = analytic: fixed "
               "temperature, or a slab mixed layer (thermo.slab_ocean.*) with frazil");
  s.add_double("thermo.ocean_temperature", 271.35, "K", 260.0, 310.0,
               "fixed ocean temperature; initial mixed-layer temperature of the slab");
  s.add_double("thermo.ocean_salinity", 34.0, "1", 0.0, 45.0, "ocean salinity (psu)");
  s.add_double("thermo.ocean_heat_flux", 0.0, "W m-2", -1e3, 1e3,
               "ocean-to-ice heat flux with thermo.ocean_heat_flux_mode = prescribed");
  s.add_double("thermo.new_element_radius", 0.0, "m", 0.0, {},
               "radius of elements made from frazil; 0: a quarter of the grid spacing");
  s.add_double("thermo.frazil_collection_thickness", 0.0, "m", 0.0, 10.0,
               "slab ocean: frazil in a cell that holds mobile ice consolidates onto that ice "
               "each step, closing open water of area (frazil volume) / this thickness (the "
               "lead-closing thickness h0 of Hibler 1979); 0: frazil waits for a new element");
  s.add_bool("thermo.slab_ocean.spill_capped_ice", false,
             "slab ocean: ice area remapped above a cell's area covers the open water of the "
             "neighbouring cells (removes the open water the cap at concentration 1 makes "
             "from the packing's moire); false: each cell capped on its own");
  s.add_bool("thermo.slab_ocean.limit_ocean_heat_flux", false,
             "slab ocean: the bulk ocean-to-ice heat flux takes at most the mixed layer's heat "
             "above freezing in the step (CICE frzmlt_bottom_lateral); false: unbounded (the "
             "excess supercools the layer into frazil)");
}

ThermoStage::~ThermoStage() = default;

ThermoStage::ThermoStage(const Config& c, const Grid& grid, bool coupled)
    : grid_(&grid), coupled_(coupled) {
  kernel_ = thermo::make_thermodynamics(c);
  enabled_ = c.get_string("thermo.model") != "none";
  options_ = thermo::thermo_options(c);
  lateral_ = thermo::lateral_melt_params(c);
  slab_params_ = thermo::slab_ocean_params(c);
  open_water_ = thermo::open_water_params(c);
  atmosphere_ = c.get_string("thermo.atmosphere");
  ocean_ = coupled ? "coupled" : c.get_string("thermo.ocean");
  semtner_.snow_per_year = c.get_double("thermo.semtner.snow_per_year");
  semtner_.schedule = c.get_string("thermo.semtner.schedule") == "uniform"
                          ? thermo::SnowSchedule::Uniform
                          : thermo::SnowSchedule::MaykutUntersteiner;
  semtner_.months = thermo::semtner_month_conversion(c);
  semtner_.mu71_albedo = thermo::semtner_mu71_albedo(c);
  try {
    start_ = parse_datetime(c.get_string("run.start"));
  } catch (const Error& e) {
    c.fail("run.start", e.what());
  }
  calendar_ = parse_calendar(c.get_string("run.calendar"));
  sw_ = c.get_double("thermo.atm.sw_down");
  lw_ = c.get_double("thermo.atm.lw_down");
  t_air_ = c.get_double("thermo.atm.t_air");
  q_air_ = c.get_double("thermo.atm.q_air");
  snow_rate_ = c.get_double("thermo.atm.snowfall");
  rain_rate_ = c.get_double("thermo.atm.rain");
  ocean_flux_ = c.get_double("thermo.ocean_heat_flux");
  sss_ = c.get_double("thermo.ocean_salinity");
  new_radius_ = c.get_double("thermo.new_element_radius");
  collection_h_ = c.get_double("thermo.frazil_collection_thickness");
  spill_ = c.get_bool("thermo.slab_ocean.spill_capped_ice");
  limit_flux_ = c.get_bool("thermo.slab_ocean.limit_ocean_heat_flux");
  if (new_radius_ <= 0) new_radius_ = 0.25 * std::min(grid.dx(0), grid.dy(0));
  sst_.assign(grid.size(), c.get_double("thermo.ocean_temperature"));
  frazil_.assign(grid.size(), 0.0);
}

namespace {
std::size_t import_index(const char* name) {
  const auto& info = import_field_info();
  for (std::size_t k = 0; k < info.size(); ++k) {
    if (info[k].name == name) return k;
  }
  throw std::logic_error(std::string("no import field ") + name);
}

/// The open water of each cell after the ice area above the cell's area (the capped part
/// a_c - A_c > 0) has covered the open water of its neighbours. An element's disc footprint
/// carries its ice area 1/eta = 1.10 times denser than its share of the packing, so on cells
/// of about the element size the remapped ice area of a closed pack alternates above and
/// below the cell area (the lattice's moire); capping each cell at 1 then shows open water
/// that is not there (2.7 % of the arctic_basin ocean with 25 km elements, 5 % with 50 km).
/// One pass in cell order: each capped cell's excess fills the open water of its 8
/// neighbours (ocean cells) in proportion to it, at most all of it. Total ice area is kept:
/// the open water removed equals the excess used.
void spill_capped_ice(const Grid& g, const std::vector<double>& ice_area,
                      const std::vector<double>& area, std::vector<double>& open) {
  const int nx = g.nx(), ny = g.ny();
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * nx + i;
      const double excess = ice_area[c] - area[c];
      if (!(area[c] > 0) || !(excess > 0)) continue;
      double room = 0;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj;
          if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= nx || b >= ny) continue;
          room += open[static_cast<std::size_t>(b) * nx + a];
        }
      if (!(room > 0)) continue;
      const double keep = 1.0 - std::min(excess, room) / room;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj;
          if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= nx || b >= ny) continue;
          open[static_cast<std::size_t>(b) * nx + a] *= keep;
        }
    }
  }
}

// Ice and snow mass of the mobile elements plus the frazil held in the cells (kg), summed
// exactly (ExactSum) and rounded once. A plain running sum of 10^6 near-equal element masses
// is off by up to ~N eps of the total (3e-11 of it in the default scene at 0.44 km), more
// than the step's growth can be checked against; the exact total is within one rounding.
double ice_snow_mass(const ElementStore& e, const std::vector<double>& frazil,
                     const thermo::ZeroLayerParams& p) {
  ExactSum m;
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (!e.is_fixed(i)) m.add(p.rho_ice * e.ice_volume[i] + p.rho_snow * e.snow_volume[i]);
  }
  for (double v : frazil) m.add(p.rho_ice * v);
  return m.value();
}
}  // namespace

void ThermoStage::element_forcing(const ThermoInputs& in, const RemapWeights& w,
                                  const ElementStore& e) {
  const std::size_t n = e.size();
  auto fill = [n](std::vector<double>& v, double value) { v.assign(n, value); };
  const double t_mid = in.time + 0.5 * in.dt;
  sens_e_.clear();
  lat_e_.clear();
  alb_e_.clear();
  if (coupled_) {
    const auto& imp = *in.imports;
    sw_e_ = w.to_elements_per_ice_area(imp[import_index("Faxa_swdn")]);
    lw_e_ = w.to_elements_per_ice_area(imp[import_index("Faxa_lwdn")]);
    ta_e_ = w.to_elements_per_ice_area(imp[import_index("Sa_tbot")]);
    qa_e_ = w.to_elements_per_ice_area(imp[import_index("Sa_shum")]);
    rho_e_ = w.to_elements_per_ice_area(imp[import_index("Sa_dens")]);
    snow_e_ = w.to_elements_per_ice_area(imp[import_index("Faxa_snow")]);
    rain_e_ = w.to_elements_per_ice_area(imp[import_index("Faxa_rain")]);
    tw_e_ = w.to_elements_per_ice_area(imp[import_index("So_t")]);
    sal_e_ = w.to_elements_per_ice_area(imp[import_index("So_s")]);
    qocn_e_ = w.to_elements_per_ice_area(imp[import_index("Fioo_q")]);
  } else {
    if (atmosphere_ == "semtner_fletcher") {
      const DateTime now = add_seconds(start_, t_mid, calendar_);
      DateTime jan1;
      jan1.year = now.year;
      // Seconds since 1 January, scaled to the climatology's 365-day year.
      const double since = seconds_between(jan1, now, calendar_) *
                           (thermo::kSecondsPerYear365 / seconds_per_year(calendar_));
      const auto sf = thermo::semtner_fletcher_forcing(semtner_, since);
      fill(sw_e_, sf.sw_down);
      fill(lw_e_, sf.lw_down);
      fill(snow_e_, sf.snowfall);
      fill(sens_e_, sf.sensible);
      fill(lat_e_, sf.latent);
      if (semtner_.mu71_albedo) fill(alb_e_, sf.albedo_mu71);
    } else {
      fill(sw_e_, sw_);
      fill(lw_e_, lw_);
      fill(snow_e_, snow_rate_);
    }
    fill(ta_e_, t_air_);
    fill(qa_e_, q_air_);
    fill(rho_e_, constants::kRhoAir);
    fill(rain_e_, rain_rate_);
    tw_e_ = w.to_elements_per_ice_area(sst_);
    fill(sal_e_, sss_);
    fill(qocn_e_, ocean_flux_);
  }
  // Wind speed from the air stress |τ_a| = ρ_a C_a |u_a|² (C_a = 1.2e-3), and |τ_w| from the
  // dynamics' time-mean ocean stress.
  wind_e_.assign(n, 0.0);
  stress_e_.assign(n, 0.0);
  if (in.tau_air_x && in.tau_air_x->size() == n) {
    for (std::size_t i = 0; i < n; ++i) {
      wind_e_[i] = std::sqrt(std::hypot((*in.tau_air_x)[i], (*in.tau_air_y)[i]) /
                             (constants::kRhoAir * 1.2e-3));
    }
  }
  if (in.tau_ocean_x && in.tau_ocean_x->size() == n) {
    for (std::size_t i = 0; i < n; ++i) {
      stress_e_[i] = std::hypot((*in.tau_ocean_x)[i], (*in.tau_ocean_y)[i]);
    }
  }
}

void ThermoStage::atmosphere_on_cells(const ThermoInputs& in,
                                      std::vector<thermo::OpenWaterForcing>& f) const {
  const std::size_t nc = grid_->size();
  f.assign(nc, {});
  const double t_mid = in.time + 0.5 * in.dt;
  thermo::SemtnerFletcherForcing sf{};
  if (!coupled_ && atmosphere_ == "semtner_fletcher") {
    const DateTime now = add_seconds(start_, t_mid, calendar_);
    DateTime jan1;
    jan1.year = now.year;
    sf = thermo::semtner_fletcher_forcing(
        semtner_, seconds_between(jan1, now, calendar_) *
                      (thermo::kSecondsPerYear365 / seconds_per_year(calendar_)));
  }
  for (std::size_t c = 0; c < nc; ++c) {
    auto& o = f[c];
    if (coupled_) {
      const auto& imp = *in.imports;
      o.sw_down = imp[import_index("Faxa_swdn")][c];
      o.lw_down = imp[import_index("Faxa_lwdn")][c];
      o.t_air = imp[import_index("Sa_tbot")][c];
      o.q_air = imp[import_index("Sa_shum")][c];
      o.rho_air = imp[import_index("Sa_dens")][c];
      o.wind_speed = std::hypot(imp[import_index("Sa_u")][c], imp[import_index("Sa_v")][c]);
    } else if (atmosphere_ == "semtner_fletcher") {
      o.sw_down = sf.sw_down;
      o.lw_down = sf.lw_down;
      o.t_air = t_air_;
      o.q_air = q_air_;
    } else {
      o.sw_down = sw_;
      o.lw_down = lw_;
      o.t_air = t_air_;
      o.q_air = q_air_;
    }
  }
}

bool ThermoStage::step(const ThermoInputs& in, const RemapWeights& w, const GridIceState& ice,
                       ElementStore& e) {
  if (!enabled_) return false;
  const thermo::ZeroLayerParams& zp = kernel_->params();
  const std::size_t nc = grid_->size();
  budget_ = StepBudget{};
  heat_ = HeatTerms{};
  removal_heat_c_.assign(nc, 0.0);
  budget_.mass_before = ice_snow_mass(e, frazil_, zp);

  // 1. Column physics of every mobile element.
  element_forcing(in, w, e);
  thermo::ElementColumns cols{e.ice_area, e.ice_volume, e.snow_volume, e.surface_temperature,
                              e.kind};
  thermo::ElementForcing f;
  f.sw_down = sw_e_;
  f.lw_down = lw_e_;
  f.t_air = ta_e_;
  f.q_air = qa_e_;
  f.wind_speed = wind_e_;
  f.rho_air = rho_e_;
  f.snowfall = snow_e_;
  f.rain = rain_e_;
  f.t_water = tw_e_;
  f.s_water = sal_e_;
  f.ocean_stress = stress_e_;
  f.ocean_heat_flux = qocn_e_;
  f.sensible = sens_e_;
  f.latent = lat_e_;
  f.albedo = alb_e_;
  // The bulk ocean-to-ice flux of each element at most the slab's heat above freezing in its
  // cell per ice area and step (thermo.slab_ocean.limit_ocean_heat_flux, CICE's
  // frzmlt_bottom_lateral): a 3-hour step must not take more heat than the mixed layer has.
  std::vector<double> fmax_e;
  if (limit_flux_ && !coupled_ && ocean_ == "slab") {
    std::vector<double> fmax_c(nc, 0.0);
    for (std::size_t c = 0; c < nc; ++c) {
      if (!grid_->is_ocean(c) || !(ice.ice_area[c] > 0)) continue;
      const double heat = slab_params_.rho_water * slab_params_.cp_water *
                          slab_params_.mixed_layer_depth * grid_->cell_area(c) *
                          std::max(sst_[c] - thermo::freezing_temperature(sss_), 0.0);
      fmax_c[c] = heat / (ice.ice_area[c] * in.dt);
    }
    fmax_e = w.to_elements_per_ice_area(fmax_c);
    f.ocean_heat_flux_max = fmax_e;
  }
  std::vector<ColumnBudget> per;
  std::vector<char> remove;
  const thermo::ThermoTotals tot = kernel_->step_columns(in.dt, cols, f, &per, remove);
  budget_.terms.add_columns(tot.sum);
  heat_.columns = tot.sum;

  const std::size_t n = e.size();
  // Heat the ice hands the ocean, per cell (J).
  std::vector<double> heat_e(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) heat_e[i] = per[i].heat_to_ocean;

  // 2. Lateral melt where the water is above freezing (slab or fixed ocean).
  std::vector<thermo::LateralMeltBooking> lat;
  if (lateral_.m1 > 0) {
    std::vector<double> cell_mass = w.to_grid([&] {
      std::vector<double> m(n);
      for (std::size_t i = 0; i < n; ++i) {
        m[i] = e.is_fixed(i) ? 0.0 : zp.rho_ice * e.ice_volume[i] + zp.rho_snow * e.snow_volume[i];
      }
      return m;
    }());
    const std::vector<double>& sst_cells = coupled_ ? (*in.imports)[import_index("So_t")] : sst_;
    const std::vector<double> sal_cells =
        coupled_ ? (*in.imports)[import_index("So_s")] : std::vector<double>(nc, sss_);
    std::vector<double> frac_cell(nc, 0.0);
    thermo::lateral_melt_fractions(lateral_, slab_params_, sst_cells, sal_cells,
                                   grid_->cell_areas(), cell_mass, in.dt, frac_cell);
    const std::vector<double> frac_e = w.to_elements_per_ice_area(frac_cell);
    const thermo::LateralMeltBooking lt = kernel_->apply_lateral_melt(cols, frac_e, &lat, remove);
    budget_.terms.add_lateral(lt);
    heat_.lateral = lt;
    for (std::size_t i = 0; i < n; ++i) heat_e[i] += lat[i].heat_to_ocean;
  }

  // 3. Elements that vanished: their ice and snow go to the ocean.
  bool changed = false;
  const std::vector<double> ice_heat_c = w.to_grid(heat_e);  // J per cell, before removal
  std::size_t nremove = 0;
  for (std::size_t i = 0; i < n; ++i) nremove += remove[i] ? 1 : 0;
  book_cell_totals(w, e, per, lat, remove, zp);
  if (nremove > 0) {
    std::vector<char> keep(n, 1);
    for (std::size_t i = 0; i < n; ++i) {
      if (!remove[i] || e.is_fixed(i)) continue;
      const thermo::RemovalBooking b = thermo::book_removal(zp, e.ice_volume[i], e.snow_volume[i]);
      budget_.terms.add_removal(b);
      heat_e[i] = b.heat_to_ocean;
      keep[i] = 0;
      ++budget_.removed_count;
    }
    std::vector<double> removal_heat(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) removal_heat[i] = keep[i] ? 0.0 : heat_e[i];
    const std::vector<double> removal_c = w.to_grid(removal_heat);
    for (std::size_t c = 0; c < nc; ++c) removal_heat_c_[c] = removal_c[c];
    e.compact(keep);
    compact_totals(keep);
    changed = true;
  }

  // 4. Open water: the slab mixed layer with frazil (not when the host owns the ocean).
  if (ocean_ == "slab") {
    std::vector<thermo::OpenWaterForcing> atm;
    atmosphere_on_cells(in, atm);
    std::vector<double> open(nc, 0.0), area(nc, 0.0), sal(nc, sss_), q(nc, 0.0);
    for (std::size_t c = 0; c < nc; ++c) {
      if (!grid_->is_ocean(c)) continue;
      area[c] = grid_->cell_area(c);
      open[c] = std::max(0.0, area[c] - std::min(ice.ice_area[c], area[c]));
      q[c] = thermo::open_water_flux(open_water_, atm[c], sst_[c]).net;
    }
    if (spill_) spill_capped_ice(*grid_, ice.ice_area, area, open);
    std::vector<double> heat_in(nc);
    for (std::size_t c = 0; c < nc; ++c) heat_in[c] = ice_heat_c[c] + removal_heat_c_[c];
    // Relaxation of the mixed layer to the freezing point (thermo.slab_ocean.relaxation_time:
    // the heat the summer mixed layer loses below and sideways, docs/science-thermo.md).
    std::vector<double> t_freeze;
    if (slab_params_.relaxation_time > 0) {
      t_freeze.resize(nc);
      for (std::size_t c = 0; c < nc; ++c) t_freeze[c] = thermo::freezing_temperature(sal[c]);
    }
    thermo::SlabOceanCells cells{sst_, frazil_, area, open, sal, q, heat_in, t_freeze};
    const thermo::SlabOceanTotals st = thermo::slab_ocean_step(slab_params_, cells, in.dt);
    budget_.terms.add_frazil(st);
    heat_.slab = st;
    std::vector<char> placed(nc, 0);
    if (create_from_frazil(e, placed)) changed = true;
    if (collection_h_ > 0 && accrete_frazil(e, open, placed)) changed = true;
  }

  budget_.mass_after = ice_snow_mass(e, frazil_, zp);
  if (changed) e.update_radius_from_area();
  e.update_mass();
  thermo::check_mass_closure(budget_.terms, budget_.mass_before, budget_.mass_after, 1e-11,
                             "coupling step at t = " + std::to_string(in.time) + " s");
  return changed;
}

void ThermoStage::book_cell_totals(const RemapWeights& w, const ElementStore& e,
                                   const std::vector<ColumnBudget>& per,
                                   const std::vector<thermo::LateralMeltBooking>& lat,
                                   const std::vector<char>& remove,
                                   const thermo::ZeroLayerParams& zp) {
  const std::size_t n = e.size();
  totals_.element.assign(kExportTotals, std::vector<double>(n, 0.0));
  std::vector<std::vector<double>> gone(kExportTotals, std::vector<double>(n, 0.0));
  bool any_removed = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (e.is_fixed(i)) continue;
    const ColumnBudget& b = per[i];
    const thermo::LateralMeltBooking l = lat.empty() ? thermo::LateralMeltBooking{} : lat[i];
    thermo::RemovalBooking r{};
    if (remove[i]) r = thermo::book_removal(zp, e.ice_volume[i], e.snow_volume[i]);
    const double v[kExportTotals] = {
        b.heat_to_ocean - b.sw_penetrating + l.heat_to_ocean + r.heat_to_ocean,
        b.sw_penetrating,
        b.freshwater_to_ocean + l.freshwater_to_ocean + r.freshwater_to_ocean,
        b.salt_to_ocean + l.salt_to_ocean + r.salt_to_ocean,
        b.heat_latent,
        b.heat_sensible,
        b.lw_up,
        b.sw_absorbed + b.sw_penetrating,
        b.sublimation_ice + b.sublimation_snow - b.condensation_snow - b.condensation_ice,
        b.albedo * e.ice_area[i]};
    auto& dest = remove[i] ? gone : totals_.element;
    any_removed = any_removed || remove[i];
    for (std::size_t k = 0; k < kExportTotals; ++k) dest[k][i] = v[k];
  }
  // Removed elements leave the store: their share goes to the cells they covered.
  totals_.removed.assign(kExportTotals, std::vector<double>(grid_->size(), 0.0));
  if (any_removed) {
    std::vector<std::span<const double>> fields;
    for (const auto& g : gone) fields.push_back(g);
    totals_.removed = w.to_grid(fields);  // one reduction
  }
}

void ThermoStage::compact_totals(const std::vector<char>& keep) {
  for (auto& v : totals_.element) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (keep[i]) v[k++] = v[i];
    }
    v.resize(k);
  }
}

void ThermoStage::permute_elements(const std::vector<std::size_t>& perm) {
  for (auto& v : totals_.element) {
    if (v.size() != perm.size()) continue;
    const std::vector<double> old = v;
    for (std::size_t k = 0; k < perm.size(); ++k) v[k] = old[perm[k]];
  }
}

bool ThermoStage::accrete_frazil(ElementStore& e, const std::vector<double>& open,
                                 const std::vector<char>& placed) {
  // Frazil in a lead is herded against the floes and consolidates onto them (Hibler 1979:
  // open water freezes over at the lead-closing thickness h0). Per cell with mobile ice and
  // no new element this step: the cell's frazil V_f joins the elements whose centres lie in
  // the cell, in proportion to their ice area; they gain ice volume V_f and ice area
  // min(V_f / h0, open water of the cell). Mass moves between two ice stores (the cell's
  // frazil and the elements): no budget term, as for a new element.
  const std::size_t nc = grid_->size();
  std::vector<double> cell_ice(nc, 0.0);
  std::vector<std::ptrdiff_t> cell_of(e.size(), -1);
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (e.is_fixed(i)) continue;
    const int ci = grid_->find_i(e.x[i]), cj = grid_->find_j(e.y[i]);
    if (ci < 0 || cj < 0 || ci >= grid_->nx() || cj >= grid_->ny()) continue;
    const std::size_t c = static_cast<std::size_t>(cj) * grid_->nx() + ci;
    if (placed[c] || !(frazil_[c] > 0)) continue;
    cell_of[i] = static_cast<std::ptrdiff_t>(c);
    cell_ice[c] += e.ice_area[i];
  }
  bool any = false;
  std::vector<double> gain_area(nc, 0.0), volume(nc, 0.0);
  for (std::size_t c = 0; c < nc; ++c) {
    if (!(cell_ice[c] > 0)) continue;
    volume[c] = frazil_[c];
    gain_area[c] = std::min(frazil_[c] / collection_h_, open[c]);
    frazil_[c] = 0.0;
    any = true;
  }
  if (!any) return false;
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (cell_of[i] < 0) continue;
    const std::size_t c = static_cast<std::size_t>(cell_of[i]);
    const double w = e.ice_area[i] / cell_ice[c];
    e.ice_volume[i] += w * volume[c];
    e.ice_area[i] += w * gain_area[c];
    budget_.accreted_volume += w * volume[c];
  }
  return true;
}

bool ThermoStage::create_from_frazil(ElementStore& e, std::vector<char>& placed_in) {
  const double area = constants::kPi * new_radius_ * new_radius_ / new_eta_;
  const double volume = area * options_.h_min_new;
  const std::vector<std::size_t> ready = thermo::cells_ready_for_new_element(frazil_, volume);
  bool created = false;
  for (std::size_t c : ready) {
    const int ci = static_cast<int>(c % grid_->nx()), cj = static_cast<int>(c / grid_->nx());
    const double x0 = grid_->x_edges()[ci], x1 = grid_->x_edges()[ci + 1];
    const double y0 = grid_->y_edges()[cj], y1 = grid_->y_edges()[cj + 1];
    // A spot in the cell's open water: the first point of a 4 x 4 lattice whose disc overlaps
    // no element and stays inside the cell (deterministic; otherwise the frazil waits).
    const int k = 4;
    bool placed = false;
    for (int a = 0; a < k * k && !placed; ++a) {
      const double px = x0 + (a % k + 0.5) * (x1 - x0) / k;
      const double py = y0 + (a / k + 0.5) * (y1 - y0) / k;
      if (px - new_radius_ < x0 || px + new_radius_ > x1 || py - new_radius_ < y0 ||
          py + new_radius_ > y1) {
        continue;
      }
      bool free = true;
      for (std::size_t i = 0; i < e.size() && free; ++i) {
        const double d = std::hypot(e.x[i] - px, e.y[i] - py);
        free = d >= e.radius[i] + new_radius_;
      }
      if (!free) continue;
      thermo::take_frazil(slab_params_, frazil_[c], volume);
      ElementInit init;
      init.x = px;
      init.y = py;
      init.radius = new_radius_;
      init.ice_area = area;
      init.ice_volume = volume;
      init.surface_temperature = sst_[c];
      e.add(init);
      for (auto& v : totals_.element) v.push_back(0.0);
      ++budget_.created;
      placed = created = true;
      placed_in[c] = 1;
    }
  }
  return created;
}

}  // namespace floes
