#include "model/model.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <span>
#include <sstream>

#include "bonds/hopkins_contact.hpp"
#include "contact/hertz.hpp"
#include "contact/hooke.hpp"
#include "contact/window_pack.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "model/coupling_fields.hpp"
#include "model/integrator.hpp"
#include "model/scene_setup.hpp"
#include "parallel/decomposition.hpp"

namespace floes {

namespace {
using StageClock = std::chrono::steady_clock;
// A window reopening without a rebuild keeps the last plan while its blocks' largest share of
// the current work is within this fraction of the mean: 1 % of a coupling step's dynamics
// against planning afresh (~0.7 % of P1's 300 sub-steps at 1M elements on 2 ranks).
constexpr double kReplanSlack = 0.01;
// What a closing window learns counts fully from this many busy seconds on every rank, and
// in proportion below (windows between two rebuilds can be a few milliseconds long).
constexpr double kLearnBusySeconds = 0.05;

/// Add the time since t to acc (s) and restart t: one clock read per stage boundary.
inline void lap(StageClock::time_point& t, double& acc) {
  const auto now = StageClock::now();
  acc += std::chrono::duration<double>(now - t).count();
  t = now;
}
}  // namespace

void Model::declare_config(Schema& s) {
  Grid::declare_config(s);
  declare_velocity_field_config(s);
  declare_scene_config(s);
  declare_wall_config(s);
  ThermoStage::declare_config(s);
  s.add_string("run.start", "2000-01-01",
               "start date of the run (model time 0), YYYY-MM-DD or YYYY-MM-DD HH:MM:SS");
  s.add_choice("run.calendar", "noleap", {"standard", "noleap", "360_day"}, "model calendar (CF)");
  s.add_choice("forcing.source", "analytic", {"analytic", "coupled"},
               "where winds, currents and the atmosphere/ocean state come from: the analytic "
               "fields of forcing.wind/forcing.ocean, or import fields set by a coupler or the "
               "driver's data models (So_u, Sa_u, ...)");
  s.add_bool("domain.periodic_x", false,
             "periodic boundary in x (the grid's extent is the period)");
  s.add_bool("domain.periodic_y", false,
             "periodic boundary in y (the grid's extent is the period)");

  s.add_choice("parallel.dynamics", "decomposed", {"decomposed", "replicated"},
               "on several MPI ranks: decomposed (each rank advances the elements it owns, with "
               "ghost copies of their neighbours, between neighbor rebuilds) or replicated "
               "(every rank does every pair; only the implicit drag kicks are split). Both "
               "give the serial answer bit for bit");
  s.add_choice("parallel.balance", "measured", {"measured", "model"},
               "decomposed dynamics: how the blocks of equal work are found. model: a cost "
               "model (element 1, listed pair 0.5, intact bond 3); measured: that model "
               "corrected by each rank's measured busy time per unit of work, learnt at every "
               "window close, and the window reopened mid-step when the imbalance costs more "
               "than reopening. The answer is the same bit for bit either way");
  s.add_bool("dynamics.enabled", true, "integrate element motion (false: thermodynamics only)");
  s.add_double("dynamics.cfl", 0.15, "1", 1e-3, 0.5,
               "C_dt in dt_stable = C_dt min sqrt(m_red / k_pair) (PHYSICS §2)");
  s.add_double("dynamics.max_substep", 3600.0, "s", 1e-9, {},
               "largest dynamics sub-step, also when no pair limits it");
  s.add_double("dynamics.skin_fraction", 0.2, "1", 0.0, 2.0,
               "Verlet skin as a fraction of the largest mobile element radius");
  s.add_double("dynamics.max_speed", 10.0, "m s-1", 0.0, {},
               "instability guard: the run stops when an element moves faster");
  s.add_choice("dynamics.coriolis", "grid_latitude", {"none", "f_plane", "grid_latitude"},
               "Coriolis: none, f_plane (f = 2 Omega sin(dynamics.latitude)) or from the "
               "grid projection's latitude at each element");
  s.add_double("dynamics.latitude", 80.0, "degree", -90.0, 90.0, "latitude of the f-plane");
  s.add_bool("dynamics.ocean_drag", true, "ice-ocean drag (implicit in the half kick)");
  s.add_double("dynamics.rho_air", constants::kRhoAir, "kg m-3", 0.0, {}, "air density");
  s.add_double("dynamics.c_air", 1.2e-3, "1", 0.0, 1.0, "air-ice drag coefficient C_a");
  s.add_double("dynamics.c_water", 5.5e-3, "1", 0.0, 1.0, "ice-ocean drag coefficient C_w");
  s.add_double("dynamics.turning_angle", 0.0, "degree", -90.0, 90.0,
               "ocean turning angle theta_w (anticlockwise positive)");
  s.add_choice("dynamics.tilt", "geostrophic", {"none", "geostrophic"},
               "sea-surface tilt force: none, or the geostrophic estimate m f k x u_w");
  s.add_double("ice.h_min_mass", 0.05, "m", 0.0, {}, "thickness floor used for the mass only");

  s.add_choice("contact.model", "hooke", {"none", "hooke", "hertz", "hopkins"},
               "contact model between elements: none (costs nothing), hooke and hertz (lab "
               "models), hopkins (bonded sea ice: bonds, failure, ridging, friction)");
  HopkinsContact::declare_config(s);
  s.add_choice("contact.hopkins.initial_bonds", "tessellation", {"none", "tessellation", "gap"},
               "bonds at the start: none, between neighbours of the initial power diagram "
               "(width = shared edge), or between discs closer than contact.hopkins.bond_gap");
  HertzContact::declare_config(s);
  s.add_double("contact.hooke.kn", 1e7, "N m-1", 0.0, {}, "normal stiffness kn");
  s.add_double("contact.hooke.kt", -1.0, "N m-1", {}, {},
               "tangential stiffness kt; negative: 2/7 kn (LAMMPS default)");
  s.add_double("contact.hooke.gamma_n", -1.0, "s-1", {}, {},
               "normal damping rate; negative: from contact.hooke.damping_ratio");
  s.add_double("contact.hooke.gamma_t", -1.0, "s-1", {}, {},
               "tangential damping rate; negative: gamma_n / 2 (LAMMPS default)");
  s.add_double("contact.hooke.damping_ratio", 0.3, "1", 0.0, 0.999,
               "normal damping ratio for a pair of two mean elements (when gamma_n < 0)");
  s.add_double("contact.hooke.mu", 0.5, "1", 0.0, {}, "Coulomb friction coefficient");
}

const Schema& Model::schema() {
  static const Schema s = [] {
    Schema declared;
    declare_config(declared);
    return declared;
  }();
  return s;
}

Model::~Model() = default;

Model::Model(const Config& cfg) : Model(cfg, Comm()) {}

Model::Model(const Config& cfg, Comm comm) : comm_(std::move(comm)), grid_(Grid::from_config(cfg)) {
  domain_ = grid_.domain();
  domain_.periodic_x = cfg.get_bool("domain.periodic_x");
  domain_.periodic_y = cfg.get_bool("domain.periodic_y");

  MassParams mp;
  mp.h_min = cfg.get_double("ice.h_min_mass");
  elements_.set_mass_params(mp);
  initialize_elements(cfg);

  dynamics_on_ = cfg.get_bool("dynamics.enabled");
  cfl_ = cfg.get_double("dynamics.cfl");
  max_substep_ = cfg.get_double("dynamics.max_substep");
  max_speed_ = cfg.get_double("dynamics.max_speed");
  air_.rho_air = cfg.get_double("dynamics.rho_air");
  air_.c_air = cfg.get_double("dynamics.c_air");
  ocean_.c_water = cfg.get_double("dynamics.c_water");
  ocean_.turning_angle = cfg.get_double("dynamics.turning_angle") * constants::kPi / 180.0;
  coupled_ = cfg.get_string("forcing.source") == "coupled";
  for (const auto& f : import_field_info()) imports_.emplace_back(grid_.size(), f.default_value);
  imports_set_.assign(import_field_info().size(), 0);
  for (const auto& f : export_field_info()) exports_.emplace_back(grid_.size(), f.default_value);
  east_x_.assign(grid_.size(), 1.0);
  east_y_.assign(grid_.size(), 0.0);
  if (grid_.projection().kind != Projection::Plane) {
    // East from a centred difference of the projection along the parallel.
    const double dl = 1e-4;  // degrees
    for (std::size_t c = 0; c < grid_.size(); ++c) {
      double x1, y1, x2, y2;
      geographic_to_plane(grid_.projection(), grid_.lat()[c], grid_.lon()[c] - dl, x1, y1);
      geographic_to_plane(grid_.projection(), grid_.lat()[c], grid_.lon()[c] + dl, x2, y2);
      const double len = std::hypot(x2 - x1, y2 - y1);
      if (len > 0) {
        east_x_[c] = (x2 - x1) / len;
        east_y_[c] = (y2 - y1) / len;
      }
    }
  }
  walls_ = make_walls(cfg, domain_, wall_params_);
  thermo_ = std::make_unique<ThermoStage>(cfg, grid_, coupled_);
  wind_ = make_wind_field(cfg, domain_);
  current_ = make_current_field(cfg, domain_);

  const std::string& cor = cfg.get_string("dynamics.coriolis");
  const bool coriolis = cor != "none";
  coriolis_from_grid_ = cor == "grid_latitude";
  if (coriolis_from_grid_ && grid_.projection().kind == Projection::Plane &&
      !cfg.is_set("grid.projection")) {
    // The plane projection labels idealised scenes with a reference latitude; fine to use.
  }
  f_plane_ = coriolis_parameter(cfg.get_double("dynamics.latitude"));
  const bool drag = cfg.get_bool("dynamics.ocean_drag");
  kick_kind_ = drag ? (coriolis ? KickKind::DragCoriolis : KickKind::Drag)
                    : (coriolis ? KickKind::Coriolis : KickKind::Explicit);
  geostrophic_tilt_ = coriolis && cfg.get_string("dynamics.tilt") == "geostrophic" &&
                      (coupled_ || !current_->is_zero());
  if (coupled_ && (cfg.is_set("forcing.wind.kind") || cfg.is_set("forcing.ocean.kind"))) {
    cfg.fail("forcing.source",
             "is 'coupled': winds and currents come from the import fields, "
             "so forcing.wind.kind / forcing.ocean.kind must not be set");
  }

  const std::string& contact = cfg.get_string("contact.model");
  if (contact == "hooke") {
    HookeParams hp;
    hp.kn = cfg.get_double("contact.hooke.kn");
    hp.kt = cfg.get_double("contact.hooke.kt");
    if (hp.kt < 0) hp.kt = 2.0 / 7.0 * hp.kn;
    hp.mu = cfg.get_double("contact.hooke.mu");
    hp.gamma_n = cfg.get_double("contact.hooke.gamma_n");
    if (hp.gamma_n < 0) {
      double mean_mass = 0;
      std::size_t n = 0;
      for (std::size_t i = 0; i < elements_.size(); ++i) {
        if (!elements_.is_fixed(i)) mean_mass += elements_.mass[i], ++n;
      }
      mean_mass = n ? mean_mass / n : 1.0;
      const double zeta = cfg.get_double("contact.hooke.damping_ratio");
      hp.gamma_n = 2.0 * zeta * std::sqrt(hp.kn / (0.5 * mean_mass));
    }
    hp.gamma_t = cfg.get_double("contact.hooke.gamma_t");
    if (hp.gamma_t < 0) hp.gamma_t = 0.5 * hp.gamma_n;
    hp.validate();
    contact_ = std::make_unique<HookeContact>(hp);
  } else if (contact == "hertz") {
    contact_ = std::make_unique<HertzContact>(HertzContact::params_from_config(cfg));
  } else if (contact == "hopkins") {
    auto hopkins = std::make_unique<HopkinsContact>(HopkinsContact::params_from_config(cfg));
    const std::string& bonds = cfg.get_string("contact.hopkins.initial_bonds");
    if (bonds == "tessellation") {
      std::vector<BondSpec> specs;
      specs.reserve(scene_edges_.size());
      for (const BondEdge& e : scene_edges_) specs.push_back({e.i, e.j, e.length, -1.0});
      hopkins->create_bonds_from_tessellation(elements_, domain_, specs);
    } else if (bonds == "gap") {
      hopkins->create_bonds_by_gap(elements_, domain_);
    }
    hopkins_ = hopkins.get();
    contact_ = std::move(hopkins);
  }
  scene_edges_.clear();
  scene_edges_.shrink_to_fit();
  if (contact_ && dynamics_on_) {
    // The skin covers the motion of the mobile elements; coast elements (half a grid spacing,
    // often many times the ice elements) would otherwise make it, and the candidate pairs
    // per element, several times larger.
    double rmax = 0, rmax_all = 0;
    for (std::size_t i = 0; i < elements_.size(); ++i) {
      rmax_all = std::max(rmax_all, elements_.radius[i]);
      if (!elements_.is_fixed(i)) rmax = std::max(rmax, elements_.radius[i]);
    }
    if (rmax == 0) rmax = rmax_all;
    NeighborParams np;
    np.skin = std::max(cfg.get_double("dynamics.skin_fraction") * rmax, 1e-9 * (rmax + 1.0));
    neighbors_ = std::make_unique<NeighborList>(np);
  }
  windowed_ = comm_.parallel() && neighbors_ && walls_.empty() &&
              cfg.get_string("parallel.dynamics") == "decomposed" &&
              (contact == "hooke" || contact == "hopkins");
  measured_balance_ = cfg.get_string("parallel.balance") == "measured";
  if (dynamics_on_ && elements_.size() > 0) {
    sample_forcing();
    tau_ocean_x_.assign(elements_.size(), 0.0);
    tau_ocean_y_.assign(elements_.size(), 0.0);
    rebuild_neighbors();
    compute_forces(0.0);  // forces at t = 0 for the first half kick (no spring increment)
    if (windowed_) {
      // A window opened and closed once here, in the set-up: the first window of a run
      // spends most of its time faulting in its new arrays (1M elements on 2 ranks: open
      // 0.5 s and close 0.38 s, against 0.08 s and 0.15 s later, when the capacity is
      // there). The state is unchanged: the window copies it and gives it back.
      open_window();
      close_window();
      // The close's buffers, sized for a pack of every pair (the set-up's springs are all
      // zero, so this close packed next to nothing) and written once: the first close in the
      // run then fills pages already there, not ~40 MB of fresh ones at 1M elements with
      // hooke (measured 0.10 s for the gather buffer alone on 2 ranks). The gather buffer is
      // on huge pages, where MPI's first transfer into it is fast too (comm.hpp).
      if (const std::size_t per_pair = contact_->pack_bytes_per_pair(); per_pair > 0) {
        const std::size_t headroom = 1 << 20;
        win_.pack_buf.resize(per_pair * win_.pairs.size() + headroom);
        win_.gather_buf.resize(per_pair * neighbors_->pairs().size() + comm_.size() * headroom);
        win_.pack_buf.clear();
      }
    }
  }
  remap_and_export();  // weights and gridded state of the initial elements
}

void Model::initialize_elements(const Config& cfg) {
  scene_edges_ = build_scene_elements(cfg, grid_, domain_, elements_).initial.edges;
}

double Model::stable_substep() const {
  double dt = max_substep_;
  if (contact_) {
    const double k = contact_->max_stiffness(elements_);
    double mmin = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < elements_.size(); ++i) {
      if (!elements_.is_fixed(i)) mmin = std::min(mmin, elements_.mass[i]);
    }
    // The smallest reduced mass of any pair is at least half the smallest element mass.
    if (k > 0 && std::isfinite(mmin)) dt = std::min(dt, cfl_ * std::sqrt(0.5 * mmin / k));
  }
  if (!walls_.empty() && wall_params_.kn > 0) {
    double mmin = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < elements_.size(); ++i) {
      if (!elements_.is_fixed(i)) mmin = std::min(mmin, elements_.mass[i]);
    }
    if (std::isfinite(mmin)) dt = std::min(dt, cfl_ * std::sqrt(mmin / wall_params_.kn));
  }
  return dt;
}

void Model::sample_forcing() {
  const std::size_t n = elements_.size();
  uw_.resize(n);
  vw_.resize(n);
  fext_x_.resize(n);
  fext_y_.resize(n);
  coriolis_.resize(n);
  mobile_.resize(n);
  tau_air_x_.resize(n);
  tau_air_y_.resize(n);
  for (std::size_t i = 0; i < n; ++i) mobile_[i] = elements_.is_fixed(i) ? 0 : 1;
  std::vector<double> dhdx, dhdy;
  if (coupled_) {
    sampler_.build(grid_, elements_, domain_.periodic_x, domain_.periodic_y);
    // East/north components on the grid -> grid x/y, then sampled at the elements.
    auto to_grid_xy = [this](const char* east, const char* north, std::vector<double>& gx,
                             std::vector<double>& gy) {
      const auto& ue = import_field(east);
      const auto& un = import_field(north);
      gx.resize(ue.size());
      gy.resize(ue.size());
      for (std::size_t c = 0; c < ue.size(); ++c) {
        gx[c] = ue[c] * east_x_[c] - un[c] * east_y_[c];
        gy[c] = ue[c] * east_y_[c] + un[c] * east_x_[c];
      }
    };
    std::vector<double> gx, gy;
    to_grid_xy("So_u", "So_v", gx, gy);
    uw_ = sampler_.sample(gx);
    vw_ = sampler_.sample(gy);
    to_grid_xy("Sa_u", "Sa_v", gx, gy);
    fext_x_ = sampler_.sample(gx);
    fext_y_ = sampler_.sample(gy);
    if (slope_imported()) {
      dhdx = sampler_.sample(import_field("So_dhdx"));
      dhdy = sampler_.sample(import_field("So_dhdy"));
    }
  } else {
    current_->sample(time_, n, elements_.x.data(), elements_.y.data(), uw_.data(), vw_.data());
    wind_->sample(time_, n, elements_.x.data(), elements_.y.data(), fext_x_.data(), fext_y_.data());
  }
  // Air stress (absolute wind) is constant over the coupling step: force τ_a A, N.
  for (std::size_t i = 0; i < n; ++i) {
    air_stress(air_, fext_x_[i], fext_y_[i], tau_air_x_[i], tau_air_y_[i]);
    fext_x_[i] = tau_air_x_[i] * elements_.ice_area[i];
    fext_y_[i] = tau_air_y_[i] * elements_.ice_area[i];
  }
  if (coriolis_from_grid_) {
    for (std::size_t i = 0; i < n; ++i) {
      double lat, lon;
      plane_to_geographic(grid_.projection(), elements_.x[i], elements_.y[i], lat, lon);
      coriolis_[i] = coriolis_parameter(lat);
    }
  } else {
    std::fill(coriolis_.begin(), coriolis_.end(), f_plane_);
  }
  if (!dhdx.empty()) {
    // Imported sea-surface slope: −m g ∇η.
    for (std::size_t i = 0; i < n; ++i) {
      fext_x_[i] -= elements_.mass[i] * constants::kGravity * dhdx[i];
      fext_y_[i] -= elements_.mass[i] * constants::kGravity * dhdy[i];
    }
  } else if (geostrophic_tilt_) {
    // Geostrophic estimate: f k×u_w = −g ∇η, so −m g ∇η = m f k×u_w
    // (PHYSICS §3 wrote −m f k×u_w; that sign would push ice against a geostrophic current).
    for (std::size_t i = 0; i < n; ++i) {
      const double mf = elements_.mass[i] * coriolis_[i];
      fext_x_[i] += -mf * vw_[i];
      fext_y_[i] += mf * uw_[i];
    }
  }
}

bool Model::slope_imported() const {
  const auto& info = import_field_info();
  for (std::size_t k = 0; k < info.size(); ++k) {
    if ((info[k].name == "So_dhdx" || info[k].name == "So_dhdy") && imports_set_[k]) return true;
  }
  return false;
}

namespace {
std::size_t field_index(const std::vector<CouplingFieldInfo>& info, const std::string& name,
                        const char* kind) {
  for (std::size_t k = 0; k < info.size(); ++k) {
    if (info[k].name == name) return k;
  }
  std::string list;
  for (const auto& f : info) list += (list.empty() ? "" : ", ") + f.name;
  throw Error(std::string("'") + name + "' is not a floes " + kind + " field; the " + kind +
              " fields are: " + list);
}
}  // namespace

std::vector<double>& Model::import_field(const std::string& name) {
  const std::size_t k = field_index(import_field_info(), name, "import");
  imports_set_[k] = 1;
  return imports_[k];
}
const std::vector<double>& Model::import_field(const std::string& name) const {
  return imports_[field_index(import_field_info(), name, "import")];
}
const std::vector<double>& Model::export_field(const std::string& name) const {
  return exports_[field_index(export_field_info(), name, "export")];
}

void Model::remap_and_export() {
  RemapParams rp;
  rp.periodic_x = domain_.periodic_x;
  rp.periodic_y = domain_.periodic_y;
  auto t_stage = StageClock::now();
  weights_.build(grid_, elements_, rp, &comm_);  // each rank the columns of its block
  grid_ice_ = remap_ice_state(grid_, elements_, weights_);
  lap(t_stage, times_.remap);
  struct ExportLap {  // the rest of this function is the Export stage
    StageClock::time_point t;
    double& acc;
    ~ExportLap() { lap(t, acc); }
  } export_lap{t_stage, times_.export_};
  const std::size_t nc = grid_.size(), n = elements_.size();
  // Over-ice means Σ_e w_ec A_e q_e / a (a = a_c for state, or the clipped ice area
  // Si_ifrac × cell area for fluxes and stresses, so that Si_ifrac A_c F_c = Σ w A q),
  // remapped together in one reduction at the end.
  // The products A_e q_e of this rank's own elements (the remap's block), in storage kept
  // between coupling steps: fresh vectors of every element faulted in 40 MB of pages per step
  // at 1M elements.
  struct OverIce {
    double sign;
    std::vector<double>* out;
    bool clipped;
  };
  std::vector<OverIce> over;
  const std::size_t own_lo = weights_.own_begin(), nown = weights_.own_end() - own_lo;
  auto over_ice = [&](std::span<const double> q, double sign, std::vector<double>& out,
                      bool clipped = false) {
    if (over_ice_products_.size() <= over.size()) over_ice_products_.emplace_back();
    std::vector<double>& aq = over_ice_products_[over.size()];
    aq.resize(nown);
    const double* a = elements_.ice_area.data() + own_lo;
    const double* v = q.data() + own_lo;
    for (std::size_t k = 0; k < nown; ++k) aq[k] = a[k] * v[k];
    over.push_back({sign, &out, clipped});
  };
  auto& ex = exports_;
  const auto idx = [](const char* name) {
    return field_index(export_field_info(), name, "export");
  };
  for (std::size_t c = 0; c < nc; ++c) {
    ex[idx("Si_ifrac")][c] = grid_ice_.concentration[c];
    ex[idx("Si_vice")][c] = grid_ice_.ice_volume[c] / grid_.cell_area(c);
    ex[idx("Si_vsno")][c] = grid_ice_.snow_volume[c] / grid_.cell_area(c);
  }
  over_ice(elements_.surface_temperature, 1.0, ex[idx("Si_t")]);
  if (tau_air_x_.size() == n) {
    over_ice(tau_air_x_, 1.0, ex[idx("Faii_taux")], true);
    over_ice(tau_air_y_, 1.0, ex[idx("Faii_tauy")], true);
  }
  if (thermo_->enabled()) {
    // Thermodynamic fluxes per unit ice area, for a host that multiplies them by
    // Si_ifrac × cell area: what each element gave over the step, mapped with the
    // end-of-step weights and divided by the clipped ice area of the cell, so that
    // Si_ifrac A_c F_c dt equals what the ice gave (G2). An element always covers cells where
    // it is ice, so only the share of elements removed in the step can meet a cell without
    // ice; that share waits for the next step with ice there (nothing is lost).
    const auto& t = thermo_->export_totals();
    static const char* const kNames[] = {"Fioi_melth", "Fioi_swpen", "Fioi_meltw",
                                         "Fioi_salt",  "Faii_lat",   "Faii_sen",
                                         "Faii_lwup",  "Faii_swnet", "Faii_evap"};
    const std::size_t nflux = std::size(kNames);
    if (pending_flux_.size() != nflux) pending_flux_.assign(nflux, std::vector<double>(nc, 0.0));
    std::vector<double> albedo_area(nc, 0.0);
    const bool have = t.element.size() == ThermoStage::kExportTotals &&
                      std::all_of(t.element.begin(), t.element.begin() + nflux + 1,
                                  [n](const std::vector<double>& v) { return v.size() == n; });
    std::vector<std::vector<double>> totals;  // the nflux + 1 element totals in one reduction
    if (have) {
      std::vector<std::span<const double>> fields;
      for (std::size_t k = 0; k <= nflux; ++k) fields.push_back(t.element[k]);
      totals = weights_.to_grid(fields);
    }
    for (std::size_t k = 0; k <= nflux; ++k) {
      std::vector<double> total = have ? std::move(totals[k]) : std::vector<double>(nc, 0.0);
      if (k == nflux) {  // albedo_area: an intensive mean, no carry-over
        albedo_area = total;
        break;
      }
      auto& pend = pending_flux_[k];
      auto& out = ex[idx(kNames[k])];
      for (std::size_t c = 0; c < nc; ++c) {
        pend[c] += total[c] + (t.removed.empty() ? 0.0 : t.removed[k][c]);
        const double a = grid_ice_.concentration[c] * grid_.cell_area(c);
        out[c] = a > 0 ? pend[c] / (a * last_dt_) : 0.0;
        if (a > 0) pend[c] = 0.0;
      }
    }
    for (const char* a : {"Si_avsdr", "Si_avsdf", "Si_anidr", "Si_anidf"}) {
      auto& out = ex[idx(a)];  // broadband albedo in all four bands
      for (std::size_t c = 0; c < nc; ++c) {
        out[c] = grid_ice_.ice_area[c] > 0 ? albedo_area[c] / grid_ice_.ice_area[c] : 0.0;
      }
    }
  }
  if (tau_ocean_x_.size() == n) {
    // Fioi_tau*: the stress of the ice on the ocean, the opposite of the ocean's on the ice.
    over_ice(tau_ocean_x_, -1.0, ex[idx("Fioi_taux")], true);
    over_ice(tau_ocean_y_, -1.0, ex[idx("Fioi_tauy")], true);
  }
  std::vector<const double*> fields;
  for (std::size_t k = 0; k < over.size(); ++k) fields.push_back(over_ice_products_[k].data());
  const std::vector<std::vector<double>> g = weights_.to_grid_own(fields);
  for (std::size_t k = 0; k < over.size(); ++k) {
    for (std::size_t c = 0; c < nc; ++c) {
      const double a =
          over[k].clipped ? grid_ice_.concentration[c] * grid_.cell_area(c) : grid_ice_.ice_area[c];
      (*over[k].out)[c] = a > 0 ? over[k].sign * g[k][c] / a : 0.0;
    }
  }
  // Exported vectors are eastward/northward (CICE's convention): rotate from grid x/y.
  for (const auto& [xn, yn] :
       {std::pair{"Faii_taux", "Faii_tauy"}, std::pair{"Fioi_taux", "Fioi_tauy"}}) {
    auto& tx = ex[idx(xn)];
    auto& ty = ex[idx(yn)];
    for (std::size_t c = 0; c < nc; ++c) {
      const double e = tx[c] * east_x_[c] + ty[c] * east_y_[c];
      const double nn = -tx[c] * east_y_[c] + ty[c] * east_x_[c];
      tx[c] = e;
      ty[c] = nn;
    }
  }
}

void Model::rebuild_neighbors() {
  if (!neighbors_) return;
  // In a parallel run the ranks share the pair search (each its block of the elements).
  PairSearchSplit split;
  const std::vector<std::size_t> block = block_offsets(elements_.size(), comm_.size());
  split.begin = block[comm_.rank()];
  split.end = block[comm_.rank() + 1];
  split.concat = [this](const std::vector<char>& mine, AlignedVector<char>& all,
                        std::vector<std::size_t>& counts) {
    comm_.allgatherv_into(mine.data(), mine.size(), all, counts);
  };
  const std::vector<std::size_t>& perm =
      neighbors_->build(elements_, domain_, comm_.parallel() ? &split : nullptr);
  auto permute = [&perm](auto& v) {
    if (v.size() != perm.size()) return;  // not in use
    auto old = v;
    for (std::size_t k = 0; k < perm.size(); ++k) v[k] = old[perm[k]];
  };
  if (windowed_) rebuild_perm_ = perm;  // owner changes: counted when the window opens
  if (split_kicks() && !perm.empty()) {
    // New element k was old element perm[k]: its owner changes when the two positions fall in
    // different blocks (the offsets depend only on the count, which a build does not change).
    const std::vector<std::size_t> off = block_offsets(perm.size(), comm_.size());
    for (std::size_t k = 0; k < perm.size(); ++k)
      stats_.owner_changes += block_of(off, k) != block_of(off, perm[k]);
  }
  if (!perm.empty()) {
    permute(uw_);
    permute(vw_);
    permute(fext_x_);
    permute(fext_y_);
    permute(coriolis_);
    permute(mobile_);
    permute(tau_air_x_);
    permute(tau_air_y_);
    permute(tau_ocean_x_);
    permute(tau_ocean_y_);
    permute(balance_);
    thermo_->permute_elements(perm);
  }
  contact_->on_rebuild(elements_, neighbors_->pairs());
  needs_rebuild_ = false;
  ++plan_epoch_;  // the last window's plan is stale
  ++stats_.neighbor_builds;
}

void Model::clear_forces_for_pass() {
  ElementStore& e = win_.open ? win_.e : elements_;
  if (!forces_zeroed_) {
    e.clear_forces();
  } else if (win_.open) {  // the ghosts
    e.clear_forces(0, win_.own_lo);
    e.clear_forces(win_.own_hi, e.size());
  }
  forces_zeroed_ = false;
}

void Model::owned_pair_forces(double dt) {
  clear_forces_for_pass();
  win_.contact->add_forces_owned(win_.e, win_.pairs, win_.force_split, domain_, dt);
  win_.owned_forces_done = true;
}

void Model::compute_forces(double dt) {
  if (win_.open && win_.split) {
    if (!win_.owned_forces_done) owned_pair_forces(dt);
    win_.contact->add_forces_ghost(win_.e, win_.pairs, win_.force_split, domain_, dt);
    win_.owned_forces_done = false;
    return;
  }
  clear_forces_for_pass();
  if (win_.open) {
    win_.contact->add_forces(win_.e, win_.pairs, domain_, dt);
    return;
  }
  if (contact_) contact_->add_forces(elements_, neighbors_->pairs(), domain_, dt);
  if (!walls_.empty()) add_wall_forces(walls_, wall_params_, elements_);
}

void Model::run_dynamics(double dt_couple) {
  const std::size_t n = elements_.size();
  const double dt_stable = stable_substep();
  const int nsub = static_cast<int>(std::ceil(dt_couple / dt_stable * (1.0 - 1e-12)));
  const double dt = dt_couple / nsub;
  stats_.last_substeps = nsub;
  stats_.last_dt_stable = dt_stable;
  const bool drag = drag_kicks();
  // No wind, tilt or slope force anywhere (all +0.0, as in P1 and the lab scenes): the kicks
  // without drag skip reading the two arrays (the same bits). Fixed over the coupling step.
  const auto all_plus_zero = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(),
                       [](double f) { return std::bit_cast<std::uint64_t>(f) == 0; });
  };
  const bool no_external = !drag && all_plus_zero(fext_x_) && all_plus_zero(fext_y_);
  auto kick_arrays = [&]() {
    KickArrays k = win_.open
                       ? window_kick_arrays()
                       : kick_arrays_of(elements_, fext_x_, fext_y_, uw_, vw_, coriolis_, mobile_);
    if (no_external) k.fx_ext = k.fy_ext = nullptr;
    return k;
  };

  tau_ocean_x_.assign(n, 0.0);
  tau_ocean_y_.assign(n, 0.0);
  // Without drag and without a plastic pass nothing happens between the second half kick of
  // a sub-step and the first of the next: both then run with the next drift in one sweep
  // (kick_kick_drift, the same bits). kick_pending: the last sub-step's second kick is due.
  const bool fuse = !drag && !split_kicks() && !(contact_ && contact_->acts_after_substep());
  bool kick_pending = false;
  auto t = StageClock::now();
  if (windowed_ && !needs_rebuild_) open_window();  // else the first rebuild opens it
  lap(t, times_.neighbors);
  for (int s = 0; s < nsub; ++s) {
    double moved;
    if (win_.open) {
      // Decomposed: this rank's owned elements, then their ghosts from their owners.
      if (kick_pending) {
        moved =
            kick_kick_drift(kick_kind_, ocean_, kick_arrays(), win_.e, win_.own_lo, 0.5 * dt, dt);
        forces_zeroed_ = true;
      } else {
        half_kick(kick_kind_, ocean_, kick_arrays(), 0.5 * dt);
        moved = drift_range(win_.e, win_.own_lo, win_.own_hi, dt);
      }
      // Ghost positions and velocities, what the contact model deferred from the last
      // sub-step (ridged footprints), and the largest step of all ranks: one message.
      halo_post(win_.halo_fields, &moved);
      // While it travels, the forces between owned elements (force_split.hpp), when no step
      // that passes the guard below can make the pair list stale: the same decision on
      // every rank. (2x: the guard compares a rounded dt * max |v|.)
      if (win_.split && !needs_rebuild_ && neighbors_->keeps_list(2.0 * dt * max_speed_)) {
        lap(t, times_.integrate);
        owned_pair_forces(dt);
        lap(t, times_.forces);
      }
      halo_wait(win_.halo_fields, &moved);
      win_.contact->after_halo(win_.e, win_.pairs);
    } else {
      if (kick_pending) {
        moved = kick_kick_drift(kick_kind_, ocean_, kick_arrays(), elements_, 0, 0.5 * dt, dt);
        forces_zeroed_ = true;
      } else {
        kick_blocks(kick_arrays(), 0.5 * dt);
        gather_velocities();  // the drift and the forces read every element's velocity
        moved = drift(elements_, domain_, dt);
      }
      if (!walls_.empty()) move_walls(walls_, dt);
    }
    kick_pending = false;
    // Instability guard inside the step: drift returns dt · max |v| (a NaN speed makes it
    // NaN, which fails the test too). In a window every rank sees the same maximum.
    bool forces_done = false;
    if (!(moved <= dt * max_speed_)) {
      if (win_.open && win_.owned_forces_done) {
        // The window closes with the forces of the sub-step complete (the pair springs have
        // advanced); they stand for the full model's.
        compute_forces(dt);
        forces_done = true;
      }
      if (win_.open) close_window();
      check_state(time_ + (s + 1) * dt);
    }
    lap(t, times_.integrate);
    if (neighbors_) {
      bool rebuild = needs_rebuild_;
      if (!rebuild && win_.open) {
        rebuild = neighbors_->needs_rebuild(win_.e, domain_, moved, win_.element_full, win_.own_lo,
                                            win_.own_hi, [this](double v) { return comm_.max(v); });
      } else if (!rebuild) {
        rebuild = neighbors_->needs_rebuild(elements_, domain_, moved);
      }
      if (rebuild) {
        if (win_.owned_forces_done || forces_done)
          throw std::logic_error("Model: a neighbor rebuild after the owned-pair forces");
        if (win_.open) close_window();
        if (drag) gather_ocean_stress();  // before the reorder moves elements between blocks
        rebuild_neighbors();
        if (windowed_) open_window();
      }
    }
    lap(t, times_.neighbors);
    if (!forces_done) compute_forces(dt);
    lap(t, times_.forces);
    KickArrays second = kick_arrays();
    if (drag) {  // the time-mean ocean stress of the step, from the second half kick
      second.stress_x = win_.open ? win_.tau_ocean_x.data() + win_.own_lo : tau_ocean_x_.data();
      second.stress_y = win_.open ? win_.tau_ocean_y.data() + win_.own_lo : tau_ocean_y_.data();
      second.stress_weight = 1.0 / nsub;
    }
    if (fuse && s + 1 < nsub)
      kick_pending = true;  // with the next sub-step's first
    else if (win_.open)
      half_kick(kick_kind_, ocean_, second, 0.5 * dt);
    else
      kick_blocks(second, 0.5 * dt);
    lap(t, times_.integrate);
    if (win_.open)
      win_.contact->after_substep(win_.e, win_.pairs, domain_, dt);
    else if (contact_)
      contact_->after_substep(elements_, neighbors_->pairs(), domain_, dt);
    lap(t, times_.forces);
    if (win_.open) {
      ++win_.substeps;
      if (win_.substeps % kBalanceCheck == 0 && rebalance_pays(nsub - s - 1)) {
        if (kick_pending) {  // the state the close gathers is that of the end of the sub-step
          half_kick(kick_kind_, ocean_, second, 0.5 * dt);
          kick_pending = false;
        }
        close_window(/*for_rebalance=*/true);  // learns the ranks' speeds
        rebuild_perm_.assign(n, 0);  // same order: count the owner changes of the new blocks
        std::iota(rebuild_perm_.begin(), rebuild_perm_.end(), std::size_t{0});
        open_window();
        ++stats_.rebalances;
      }
      lap(t, times_.neighbors);
    }
  }
  if (win_.open) {
    close_window();
  } else {
    gather_velocities();  // of the last half kick
    if (drag) gather_ocean_stress();
  }
  lap(t, times_.neighbors);
  // Without a neighbor list nothing else wraps positions into a periodic domain.
  if (!neighbors_ && (domain_.periodic_x || domain_.periodic_y)) {
    for (std::size_t i = 0; i < elements_.size(); ++i) {
      domain_.wrap_position(elements_.x[i], elements_.y[i]);
    }
  }
  stats_.substeps += nsub;
  stats_.element_substeps += static_cast<double>(nsub) * static_cast<double>(n);
}

// ---- Decomposed dynamics. Between two neighbor rebuilds rank r owns the elements
// [off[r], off[r + 1]) of the full (Morton) order, blocks of equal work (elements plus their
// pairs and bonds). Its window holds those elements and their ghosts (every element that
// shares a pair or a bond with an owned one) in the full order, the full list's pairs that
// touch an owned element, and a local copy of the contact model (ContactModel::localize).
// Each sub-step: half kick and drift of the owned elements, ghost positions and velocities
// from their owners (Comm::exchange, one message per neighbouring rank), forces over the
// local pairs, half kick, plastic pass (its own halo for the ridged footprints). Since the
// local order is the full order restricted, every owned element adds its pair and bond
// forces in the serial order: the same bits on any number of ranks. At a rebuild (and at the
// end of the coupling step) the window closes: the owned blocks are gathered, the canonical
// per-pair and per-bond state goes back into the full contact model, and every rank holds
// the whole state again (thermodynamics, remap, output and restarts see the serial state).

KickArrays Model::window_kick_arrays() {
  Window& w = win_;
  return kick_arrays_of(w.e, w.fext_x, w.fext_y, w.uw, w.vw, w.coriolis, w.mobile)
      .slice(w.own_lo, w.own_hi - w.own_lo);
}

void Model::open_window() {
  const auto t_open = StageClock::now();
  Window& w = win_;
  const PairList& fp = neighbors_->pairs();
  const std::size_t n = elements_.size();
  const int nr = comm_.size(), me = comm_.rank();
  const BondTable* bonds = hopkins_ ? &hopkins_->bonds() : nullptr;
  // Blocks of equal work. Per element-step, in units of one element's kick and drift:
  // a listed pair kWorkPair (a distance test, a contact force when touching), an intact bond
  // kWorkBond (the bond mechanics); each shared half and half by its two elements. Counting
  // a pair like a bond overweighted coast elements (many pairs, no bonds) by ~2.5x.
  constexpr double kWorkPair = 0.5, kWorkBond = 3.0;
  // (work, owner and local: arrays kept in the window between openings, as are the others
  // below: fresh ones faulted in ~0.2 s of pages per opening at 1M elements)
  std::vector<double>& work = w.work;
  work.assign(n, 1.0);
  for (std::size_t k = 0; k < fp.size(); ++k) {
    work[fp.i[k]] += 0.5 * kWorkPair;
    work[fp.j[k]] += 0.5 * kWorkPair;
  }
  if (bonds)
    for (std::size_t b = 0; b < bonds->size(); ++b)
      if (bonds->intact[b])
        work[bonds->i[b]] += 0.5 * kWorkBond, work[bonds->j[b]] += 0.5 * kWorkBond;
  if (measured_balance_) {
    if (balance_.size() != n) balance_.assign(n, 1.0);  // elements came or went: start over
    for (std::size_t k = 0; k < n; ++k) work[k] *= balance_[k];
  }
  // Block r gets the share 1 / speed[r] of the work (1 for every rank until a speed is learnt).
  std::vector<double> share(static_cast<std::size_t>(nr), 1.0);
  if (static_cast<int>(rank_speed_.size()) == nr)
    for (int r = 0; r < nr; ++r) share[r] = 1.0 / rank_speed_[r];
  const std::vector<std::size_t> off = weighted_block_offsets(work, share);
  // The plan of the last window (blocks, ghosts, halo lists, local pairs and their force
  // split) still holds when no rebuild, rebalance or restart came since it was made: a window
  // that reopens at the next coupling step keeps it, unless the blocks it fixes carry more
  // than kReplanSlack over the mean of the current work (the same decision on every rank:
  // work and offsets are replicated). Planning again took ~0.05 s of a 0.075 s opening at 1M
  // elements on 2 ranks.
  const std::uint64_t bond_version = bonds ? bonds->version() : 0;
  const std::size_t nbonds = bonds ? bonds->size() : 0;
  bool keep = w.plan_epoch == plan_epoch_ && rebuild_perm_.empty() && w.owner.size() == n &&
              w.plan_pairs == fp.size() && w.plan_bonds == nbonds &&
              w.plan_bond_version == bond_version && w.offsets.size() == off.size();
  if (keep && off != w.offsets) {
    double most = 0, all = 0;
    for (int r = 0; r < nr; ++r) {  // each block's time: its work at its rank's speed
      double wr = 0;
      for (std::size_t k = w.offsets[r]; k < w.offsets[r + 1]; ++k) wr += work[k];
      wr /= share[r];
      most = std::max(most, wr);
      all += wr;
    }
    keep = most <= (1.0 + kReplanSlack) * all / nr;
  }
  if (keep) {
    reopen_window(t_open);
    w.keep_seconds = w.open_seconds;
    return;
  }
  std::vector<int>& owner = w.owner;
  owner.resize(n);
  for (int r = 0; r < nr; ++r)
    for (std::size_t k = off[r]; k < off[r + 1]; ++k) owner[k] = r;
  if (!rebuild_perm_.empty() && rebuild_perm_.size() == n && w.offsets.size() == off.size() &&
      w.offsets.back() == n) {
    for (std::size_t k = 0; k < n; ++k)  // the last blocks' owner of old index perm[k]
      stats_.owner_changes += owner[k] != block_of(w.offsets, rebuild_perm_[k]);
  }
  rebuild_perm_.clear();
  w.offsets = off;
  // Ghosts and the halo plan (full indices; every rank derives the same plan).
  std::vector<std::uint8_t>& local = w.local;
  local.assign(n, 0);
  for (std::size_t k = off[me]; k < off[me + 1]; ++k) local[k] = 1;
  std::vector<std::vector<std::uint32_t>> send(nr), recv(nr);
  std::vector<std::uint8_t> adjacent(static_cast<std::size_t>(nr) * nr, 0);  // rank graph
  auto link = [&](std::uint32_t a, std::uint32_t b) {
    const int oa = owner[a], ob = owner[b];
    if (oa == ob) return;
    adjacent[static_cast<std::size_t>(oa) * nr + ob] = 1;
    adjacent[static_cast<std::size_t>(ob) * nr + oa] = 1;
    if (oa == me) {
      local[b] = 1;
      send[ob].push_back(a);
      recv[ob].push_back(b);
    } else if (ob == me) {
      local[a] = 1;
      send[oa].push_back(b);
      recv[oa].push_back(a);
    }
  };
  for (std::size_t k = 0; k < fp.size(); ++k) link(fp.i[k], fp.j[k]);
  if (bonds)
    for (std::size_t b = 0; b < bonds->size(); ++b) link(bonds->i[b], bonds->j[b]);
  w.element_full.clear();
  window_pack::reserve_growing(w.element_full,
                               static_cast<std::size_t>(std::count(local.begin(), local.end(), 1)));
  std::vector<std::int64_t>& local_of = w.local_of;
  local_of.assign(n, -1);
  for (std::size_t k = 0; k < n; ++k) {
    if (!local[k]) continue;
    local_of[k] = static_cast<std::int64_t>(w.element_full.size());
    w.element_full.push_back(static_cast<std::uint32_t>(k));
  }
  for (int r = 0; r < nr; ++r) {
    for (auto* v : {&send[r], &recv[r]}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
      for (auto& x : *v) x = static_cast<std::uint32_t>(local_of[x]);
    }
  }
  w.send = std::move(send);
  w.recv = std::move(recv);
  w.complete = true;  // every rank a halo neighbour of every other (e.g. any 2-rank run)
  for (int a = 0; a < nr; ++a)
    for (int b = 0; b < nr; ++b) w.complete = w.complete && (a == b || adjacent[a * nr + b]);
  const std::size_t nl = w.element_full.size();
  w.own_lo = static_cast<std::size_t>(local_of[off[me]] < 0 ? 0 : local_of[off[me]]);
  w.own_hi = w.own_lo + (off[me + 1] - off[me]);
  window_pack::reserve_growing(w.owned, nl);
  w.owned.assign(nl, 0);
  for (std::size_t k = w.own_lo; k < w.own_hi; ++k) w.owned[k] = 1;
  // The full list's pairs with an owned element, in the full order (both parts).
  PairList& pl = w.pairs;
  pl.clear();
  w.pair_full.clear();
  const bool shifts = fp.has_shifts();
  {  // Room first for about this block's share of the pairs: a block that grew by a rebalance
     // reallocated these arrays as they filled, into fresh pages (docs/results/mpi.md).
    const std::size_t np =
        static_cast<std::size_t>(static_cast<double>(fp.size()) * (1.0 + 1.0 / 16) *
                                 static_cast<double>(off[me + 1] - off[me]) /
                                 static_cast<double>(std::max<std::size_t>(n, 1)));
    window_pack::reserve_growing(pl.i, np);
    window_pack::reserve_growing(pl.j, np);
    window_pack::reserve_growing(w.pair_full, np);
    if (shifts)
      for (auto* v : {&pl.shift_x, &pl.shift_y}) window_pack::reserve_growing(*v, np);
  }
  for (std::size_t k = 0; k < fp.size(); ++k) {
    if (k == fp.shifted_begin) pl.shifted_begin = pl.size();
    if (owner[fp.i[k]] != me && owner[fp.j[k]] != me) continue;
    pl.i.push_back(static_cast<std::uint32_t>(local_of[fp.i[k]]));
    pl.j.push_back(static_cast<std::uint32_t>(local_of[fp.j[k]]));
    if (shifts) {
      pl.shift_x.push_back(fp.shift_x[k]);
      pl.shift_y.push_back(fp.shift_y[k]);
    }
    w.pair_full.push_back(static_cast<std::uint32_t>(k));
  }
  if (fp.shifted_begin >= fp.size()) pl.shifted_begin = pl.size();
  w.split = contact_->splits_forces();
  if (w.split && contact_->needs_force_split())
    split_pairs(pl, w.pair_full, w.owned, w.force_split, w.split_scratch);
  else
    w.force_split = ForceSplit{};
  w.plan_epoch = plan_epoch_;
  w.plan_pairs = fp.size();
  w.plan_bonds = nbonds;
  w.plan_bond_version = bond_version;
  ++stats_.window_plans;
  reopen_window(t_open);
  w.first_plan = w.plan_seconds == 0;
  w.plan_seconds = w.open_seconds;
}

void Model::reopen_window(StageClock::time_point t_open) {
  Window& w = win_;
  forces_zeroed_ = false;
  const std::vector<double>& work = w.work;
  const PairList& fp = neighbors_->pairs();
  const int nr = comm_.size(), me = comm_.rank();
  const std::vector<std::size_t>& off = w.offsets;
  w.owned_forces_done = false;
  // The local store and per-element forcing, copied in the full order.
  ElementStore& e = w.e;
  e.clear();
  e.set_mass_params(elements_.mass_params());
  for (int f = 0; f < kFieldCount; ++f) {
    window_pack::gather(elements_.field(static_cast<Field>(f)), w.element_full,
                        e.field(static_cast<Field>(f)));
  }
  window_pack::gather(elements_.kind, w.element_full, e.kind);
  window_pack::gather(elements_.id, w.element_full, e.id);
  e.set_next_id(elements_.next_id());
  auto copy = [&w](const auto& src, auto& dst) { window_pack::gather(src, w.element_full, dst); };
  copy(uw_, w.uw);
  copy(vw_, w.vw);
  copy(fext_x_, w.fext_x);
  copy(fext_y_, w.fext_y);
  copy(coriolis_, w.coriolis);
  copy(mobile_, w.mobile);
  if (drag_kicks()) {  // else the sub-step ocean stress stays zero (and is not gathered back)
    copy(tau_ocean_x_, w.tau_ocean_x);
    copy(tau_ocean_y_, w.tau_ocean_y);
  }
  w.contact = contact_->localize(elements_, fp, w.e, w.pairs, w.view(), w.spare.get());
  w.spare.reset();
  if (!w.contact) throw std::logic_error("Model: the contact model has no decomposed form");
  w.deferred = w.contact->deferred_halo_fields(w.e);
  w.halo_fields = {&e.x, &e.y, &e.theta, &e.vx, &e.vy, &e.omega};
  w.halo_fields.insert(w.halo_fields.end(), w.deferred.begin(), w.deferred.end());
  for (auto& b : w.send_buf) b.resize(nr);
  w.recv_buf.resize(nr);
  w.work_owned = 0;
  for (std::size_t k = off[me]; k < off[me + 1]; ++k) w.work_owned += work[k];
  w.busy_open = busy_seconds();
  w.substeps = 0;
  w.slowest_last = -1;
  w.check_busy.assign(1, std::vector<double>(static_cast<std::size_t>(nr), 0.0));
  w.span_busy.clear();
  w.open_seconds = std::chrono::duration<double>(StageClock::now() - t_open).count();
  w.open = true;
  ++stats_.window_opens;
}

bool Model::rebalance_pays(int substeps_left) {
  if (!measured_balance_ && !rebalance_always_) return false;
  Window& w = win_;
  const double busy = busy_seconds();
  // Busy time since the window opened: the longer the window, the less the host's jitter
  // weighs against a real imbalance.
  // (A rebalance plans afresh: its cost is that of the last opening that planned. When that
  // was the window's first, it also faulted in the window's arrays, which a later planning
  // reuses: P1 1M on 2 ranks, 1.2-1.3 s against 0.06-0.08 s. A planning is then priced at
  // three openings that kept a plan, 0.027-0.035 s each there, when one was timed.)
  const double plan = w.first_plan && w.keep_seconds > 0
                          ? std::min(w.plan_seconds, 3.0 * w.keep_seconds)
                          : w.plan_seconds;
  const std::vector<double> mine = {busy - w.busy_open, plan, last_close_seconds_};
  const std::vector<double> t = comm_.allgatherv(mine);  // the same values on every rank
  std::vector<double> busy_all;
  double open = 0, close = t.size() > 2 ? t[2] : 0;
  for (std::size_t r = 0; r + 2 < t.size(); r += 3) {
    busy_all.push_back(t[r]);
    open = std::max(open, t[r + 1]);
    // A close starts with a collective: the ranks that came early wait there for the last
    // one, and would have waited as long at the next halo. The last one's time is the cost.
    close = std::min(close, t[r + 2]);
  }
  // The rule (parallel/decomposition.hpp) against closing and reopening the window, as
  // measured last time, on the busy seconds of the recent span.
  // (Checks come every kBalanceCheck sub-steps of the window: check c was at c times that.)
  w.check_busy.push_back(busy_all);
  const std::size_t c = balance_span_start(w.check_busy);
  w.span_busy = busy_all;
  for (std::size_t r = 0; r < busy_all.size(); ++r) w.span_busy[r] -= w.check_busy[c][r];
  const std::int64_t span_substeps = w.substeps - static_cast<std::int64_t>(c) * kBalanceCheck;
  const BalanceVerdict v =
      balance_verdict(w.span_busy, open + close, span_substeps, substeps_left, w.slowest_last);
  w.slowest_last = v.leader;
  const bool rebalance = rebalance_always_ || v.rebalance;
  if (record_checks_)
    checks_.push_back(
        {w.substeps, span_substeps, substeps_left, w.span_busy, open + close, v, rebalance});
  return rebalance;
}

void Model::halo_max(const std::vector<AlignedVector<double>*>& arrays, double* vmax) {
  halo_post(arrays, vmax);
  halo_wait(arrays, vmax);
}

void Model::halo_post(const std::vector<AlignedVector<double>*>& arrays, const double* vmax) {
  Window& w = win_;
  const std::size_t na = arrays.size();
  // The maximum rides on the halo messages when every rank sends to every other; otherwise
  // halo_wait takes an all-reduce of its own.
  const bool ride = vmax && w.complete;
  const int me = comm_.rank();
  auto t = StageClock::now();
  // The halo before the last one used the set of send buffers filled now: its sends complete
  // (a wait too, until the neighbours came to receive them). The last halo's may stay pending.
  comm_.exchange_wait_send_older();
  lap(t, times_.halo);
  w.send_set ^= 1;
  std::vector<std::vector<double>>& send_buf = w.send_buf[w.send_set];
  for (std::size_t r = 0; r < w.send.size(); ++r) {
    const std::size_t extra = ride && static_cast<int>(r) != me ? 1 : 0;
    std::vector<double>& sb = send_buf[r];
    sb.resize(na * w.send[r].size() + extra);
    std::size_t q = 0;
    for (const AlignedVector<double>* a : arrays)
      for (const std::uint32_t k : w.send[r]) sb[q++] = (*a)[k];
    if (extra) sb[q] = *vmax;
    w.recv_buf[r].resize(na * w.recv[r].size() + extra);
  }
  comm_.exchange_begin(send_buf, w.recv_buf);
}

void Model::halo_wait(const std::vector<AlignedVector<double>*>& arrays, double* vmax) {
  Window& w = win_;
  const bool ride = vmax && w.complete;
  const int me = comm_.rank();
  auto t = StageClock::now();
  comm_.exchange_wait_recv();
  lap(t, times_.halo);
  double m = vmax ? *vmax : 0.0;
  for (std::size_t r = 0; r < w.recv.size(); ++r) {
    const std::vector<double>& rb = w.recv_buf[r];
    std::size_t q = 0;
    for (AlignedVector<double>* a : arrays)
      for (const std::uint32_t k : w.recv[r]) (*a)[k] = rb[q++];
    if (ride && static_cast<int>(r) != me) {
      const double v = rb[q];
      m = (v > m || v != v) ? v : m;  // a NaN stays NaN: the guard sees it
    }
  }
  if (vmax) *vmax = ride ? m : comm_.max(*vmax);
}

void Model::close_window(bool for_rebalance) {
  Window& w = win_;
  if (!w.open) return;
  forces_zeroed_ = false;  // the owned forces are gathered as they are
  const auto t_close = StageClock::now();
  // 0. What the contact model deferred from the last sub-step reaches the ghosts (the
  // canonical state of a pair with a ghost may depend on it).
  if (!w.deferred.empty()) {
    halo_max(w.deferred, nullptr);
    w.contact->after_halo(w.e, w.pairs);
  }
  comm_.exchange_wait_send();
  // 1. The owned blocks of what the dynamics changes, then every block on every rank.
  const std::size_t lo = w.offsets[comm_.rank()];
  std::vector<double*> full;
  auto put = [&](const auto& src, auto& dst) {
    for (std::size_t k = w.own_lo; k < w.own_hi; ++k) dst[lo + (k - w.own_lo)] = src[k];
    full.push_back(dst.data());
  };
  for (Field f : {Field::X, Field::Y, Field::Vx, Field::Vy, Field::Theta, Field::Omega, Field::Fx,
                  Field::Fy, Field::Torque})
    put(w.e.field(f), elements_.field(f));
  if (w.contact->changes_footprints())
    for (Field f : {Field::Radius, Field::IceArea, Field::Mass, Field::Inertia})
      put(w.e.field(f), elements_.field(f));
  // The sub-step ocean stress: only drag kicks add to it (else it stays the zeros that
  // run_dynamics set, in the window and in the full arrays alike).
  if (drag_kicks()) {
    put(w.tau_ocean_x, tau_ocean_x_);
    put(w.tau_ocean_y, tau_ocean_y_);
  }
  comm_.allgather_blocks(full, w.offsets);
  // 2. The per-pair and per-bond state each rank is canonical for, into the full model.
  // (In buffers kept between windows and sized in the set-up: at 1M elements they hold tens
  // of MB, and filling fresh pages took 0.1 s of a close.)
  std::vector<char>& mine = w.pack_buf;
  mine.clear();
  w.contact->pack_window(w.e, w.pairs, w.view(), mine);
  std::vector<std::size_t> counts;
  comm_.allgatherv_into(mine.data(), mine.size(), w.gather_buf, counts);
  std::vector<std::span<const char>> packed(counts.size());
  std::size_t at = 0;
  for (std::size_t r = 0; r < counts.size(); ++r) {
    packed[r] = std::span<const char>(w.gather_buf.data() + at, counts[r]);
    at += counts[r];
  }
  contact_->unpack_window(elements_, neighbors_->pairs(), packed);
  w.spare = std::move(w.contact);  // its arrays' storage serves the next window
  last_close_seconds_ = std::chrono::duration<double>(StageClock::now() - t_close).count();
  // 3. Measured balance: each rank's busy seconds per unit of modelled work in this window
  // corrects the work of the elements it owned, for the next blocks. The decision uses the
  // gathered values, so every rank takes the same one.
  if (measured_balance_ && balance_.size() == elements_.size()) {
    std::vector<double> t =
        comm_.allgatherv(std::vector<double>{busy_seconds() - w.busy_open, w.work_owned});
    // A rebalance learns the speeds of the span its check measured (the same values on
    // every rank): a rank that slowed down within the window gets its present speed.
    if (for_rebalance && 2 * w.span_busy.size() == t.size())
      for (std::size_t r = 0; r < w.span_busy.size(); ++r) t[2 * r] = w.span_busy[r];
    // The time each rank was expected to take is its work at its speed (rank_speed_).
    const int nr = comm_.size();
    if (static_cast<int>(rank_speed_.size()) != nr) rank_speed_.assign(nr, 1.0);
    double busy = 0, work = 0, least = t.empty() ? 0 : t[0];
    for (std::size_t r = 0; r + 1 < t.size(); r += 2) {
      busy += t[r];
      work += t[r + 1] * rank_speed_[r / 2];
      least = std::min(least, t[r]);
    }
    // A window's times count in proportion to its length: a short window (a few busy
    // milliseconds between two rebuilds) moves the correction by a fraction of what it
    // measured, so the host's jitter averages out over many windows and a real imbalance
    // builds up (a damped geometric mean).
    const double weight =
        rebalance_always_ ? 1.0 : std::min(1.0, std::max(least, 0.0) / kLearnBusySeconds);
    // A window closed for a mid-window rebalance puts what it measured on the ranks (the
    // lead came within this window: the host's), any other on the elements it measured.
    if (t.size() > 1 && weight > 0 && busy > 0 && work > 0) {
      for (int r = 0; r < nr; ++r) {
        const double bt = t[2 * r], wk = t[2 * r + 1] * rank_speed_[r];
        if (!(wk > 0) || !(bt > 0)) continue;
        const double f = std::pow(std::clamp((bt / wk) / (busy / work), 0.5, 2.0), weight);
        if (for_rebalance) {
          rank_speed_[r] = std::clamp(rank_speed_[r] * f, 0.125, 8.0);
          continue;
        }
        for (std::size_t k = w.offsets[r]; k < w.offsets[r + 1]; ++k)
          balance_[k] = std::clamp(balance_[k] * f, 0.125, 8.0);
      }
      if (for_rebalance) {  // only their ratios count: kept about 1, away from the clamps
        double mean = 0;
        for (const double v : rank_speed_) mean += v / nr;
        for (double& v : rank_speed_) v /= mean;
      }
    }
  }
  w.open = false;
}

void Model::kick_blocks(const KickArrays& all, double tau) {
  if (!split_kicks()) {
    half_kick(kick_kind_, ocean_, all, tau);
    return;
  }
  // The half kick is a per-element solve: this rank solves its block of the current element
  // order, then every rank receives every block. Bit for bit the serial kick.
  const std::vector<std::size_t> off = block_offsets(all.n, comm_.size());
  const std::size_t lo = off[comm_.rank()];
  const KickArrays b = all.slice(lo, off[comm_.rank() + 1] - lo);
  half_kick(kick_kind_, ocean_, b, tau);
  // Other ranks' blocks are stale now: gather_velocities() before they are read. Between the
  // second half kick of a sub-step and the first of the next only the plastic pass runs, and
  // it reads positions only, so one gather per sub-step suffices.
}

void Model::gather_velocities() {
  if (!split_kicks()) return;
  const std::vector<std::size_t> off = block_offsets(elements_.size(), comm_.size());
  comm_.allgather_blocks({elements_.vx.data(), elements_.vy.data(), elements_.omega.data()}, off);
}

void Model::gather_ocean_stress() {
  // Each rank accumulated the sub-step ocean stress of its block only.
  if (!split_kicks() || tau_ocean_x_.size() != elements_.size()) return;
  const std::vector<std::size_t> off = block_offsets(elements_.size(), comm_.size());
  comm_.allgather_blocks({tau_ocean_x_.data(), tau_ocean_y_.data()}, off);
}

void Model::advance(double dt_couple) {
  if (!(dt_couple > 0)) throw Error("Model::advance: the coupling interval must be positive");
  auto t = StageClock::now();
  stages_.clear();
  stages_.push_back(Stage::Import);  // driver/coupler fields are already set on the grid
  lap(t, times_.import);
  stages_.push_back(Stage::SampleForcing);
  sample_forcing();  // also without dynamics: the air stress gives thermodynamics its wind
  lap(t, times_.forcing);
  stages_.push_back(Stage::Thermodynamics);
  if (thermo_->enabled() && !elements_.empty()) {
    ThermoInputs in;
    in.time = time_;
    in.dt = dt_couple;
    in.tau_air_x = &tau_air_x_;
    in.tau_air_y = &tau_air_y_;
    in.tau_ocean_x = &tau_ocean_x_;
    in.tau_ocean_y = &tau_ocean_y_;
    in.imports = coupled_ ? &imports_ : nullptr;
    if (thermo_->step(in, weights_, grid_ice_, elements_)) needs_rebuild_ = true;
    stats_.elements_created += static_cast<std::int64_t>(thermo_->budget().created);
    stats_.elements_removed += static_cast<std::int64_t>(thermo_->budget().removed_count);
    lap(t, times_.thermo);
    // Masses changed (tilt force) and elements may have come or gone: sample again.
    if (dynamics_on_) sample_forcing();
    lap(t, times_.forcing);
    if (tau_ocean_x_.size() != elements_.size()) {
      tau_ocean_x_.assign(elements_.size(), 0.0);
      tau_ocean_y_.assign(elements_.size(), 0.0);
    }
  }
  stages_.push_back(Stage::Dynamics);
  if (dynamics_on_ && !elements_.empty()) {
    if (hopkins_) hopkins_->set_time(time_);  // time stamps of bond failures
    run_dynamics(dt_couple);
    t = StageClock::now();
    check_state(time_ + dt_couple);
    lap(t, times_.integrate);
  }
  stages_.push_back(Stage::Remap);
  stages_.push_back(Stage::Export);
  last_dt_ = dt_couple;
  remap_and_export();
  ++stats_.coupling_steps;
  time_ += dt_couple;
}

double Model::kinetic_energy() const {
  return floes::kinetic_energy(elements_);
}

void Model::check_state(double t) const {
  for (std::size_t i = 0; i < elements_.size(); ++i) {
    const double v2 = elements_.vx[i] * elements_.vx[i] + elements_.vy[i] * elements_.vy[i];
    if (!std::isfinite(v2 + elements_.x[i] + elements_.y[i]) || v2 > max_speed_ * max_speed_) {
      std::ostringstream s;
      s << "instability by t = " << t << " s: element id " << elements_.id[i] << " at (x, y) = ("
        << elements_.x[i] << ", " << elements_.y[i] << ") m has speed " << std::sqrt(v2)
        << " m/s (limit dynamics.max_speed = " << max_speed_
        << " m/s); lower dynamics.cfl or check the forcing and the initial overlaps";
      throw InstabilityError(s.str());
    }
  }
}

}  // namespace floes
