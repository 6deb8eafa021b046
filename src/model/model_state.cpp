// Model::save_state / Model::restore_state: the whole prognostic state for an exact restart
// (issue 6 "Restart", VERIFICATION R1). A restarted run is constructed from the same
// configuration as the run that wrote the state (so parameters derived at start, e.g. the
// hooke damping from the initial mean mass, are the same) and then restore_state() replaces
// every value a later step reads: the element store in its current order, the pair list with
// its build positions and counters (so the next rebuild happens at the same sub-step and
// reorders the same way), the contact history aligned with it, the per-element forcing of
// the last step, the imports a host set, the walls, the thermodynamic and slab-ocean state,
// the clock and the counters.
#include <cstdio>
#include <sstream>

#include "bonds/hopkins_contact.hpp"
#include "contact/hertz.hpp"
#include "contact/hooke.hpp"
#include "core/error.hpp"
#include "model/coupling_fields.hpp"
#include "model/model.hpp"

namespace floes {

namespace {

/// Bump when the names or meaning of the saved entries change.
// 2: the glued element sets of walls; 3: the ridged area as an exact sum
constexpr std::int64_t kRestartFormat = 3;

std::string g17(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

template <class T, class A>
std::vector<std::int64_t> to_int64(const std::vector<T, A>& v) {
  return std::vector<std::int64_t>(v.begin(), v.end());
}

/// Reads entries of a bundle, every failure a floes::Error naming the entry.
class BundleReader {
 public:
  explicit BundleReader(const StateBundle& s) : s_(s) {}

  const std::vector<double>& reals(const std::string& name) const {
    const auto it = s_.reals.find(name);
    if (it == s_.reals.end()) missing(name);
    return it->second;
  }
  const std::vector<std::int64_t>& integers(const std::string& name) const {
    const auto it = s_.integers.find(name);
    if (it == s_.integers.end()) missing(name);
    return it->second;
  }
  bool has_reals(const std::string& name) const { return s_.reals.count(name) > 0; }
  /// An array that must have `n` entries.
  const std::vector<double>& reals(const std::string& name, std::size_t n) const {
    const auto& v = reals(name);
    if (v.size() != n) wrong_size(name, v.size(), n);
    return v;
  }
  const std::vector<std::int64_t>& integers(const std::string& name, std::size_t n) const {
    const auto& v = integers(name);
    if (v.size() != n) wrong_size(name, v.size(), n);
    return v;
  }
  /// An array of 0 entries (not in use) or n.
  const std::vector<double>& reals_0_or(const std::string& name, std::size_t n) const {
    const auto& v = reals(name);
    if (!v.empty() && v.size() != n) wrong_size(name, v.size(), n);
    return v;
  }
  double real(const std::string& name) const { return reals(name, 1)[0]; }
  std::int64_t integer(const std::string& name) const { return integers(name, 1)[0]; }
  const std::string& text(const std::string& name) const {
    const auto it = s_.texts.find(name);
    if (it == s_.texts.end()) missing(name);
    return it->second;
  }

 private:
  [[noreturn]] static void missing(const std::string& name) {
    throw Error("restart state has no entry '" + name +
                "'; it was not written by this version of floes for this configuration");
  }
  [[noreturn]] static void wrong_size(const std::string& name, std::size_t got, std::size_t want) {
    throw Error("restart entry '" + name + "' has " + std::to_string(got) + " values, expected " +
                std::to_string(want) + "; the state does not fit this configuration");
  }
  const StateBundle& s_;
};

}  // namespace

namespace {

/// The choices that fix the layout of the state; a restart must match them exactly.
std::string layout_fingerprint(const Grid& grid, const Domain& d, const ContactModel* contact,
                               bool neighbors, const ThermoStage& thermo, bool coupled,
                               bool dynamics, std::size_t walls) {
  std::ostringstream s;
  s << "grid=" << grid.nx() << "x" << grid.ny() << ";domain=" << g17(d.xmin) << "," << g17(d.xmax)
    << "," << g17(d.ymin) << "," << g17(d.ymax) << ";periodic=" << (d.periodic_x ? "x" : "")
    << (d.periodic_y ? "y" : "")
    << ";contact=" << (contact ? std::string(contact->name()) : std::string("none"))
    << ";neighbors=" << (neighbors ? 1 : 0) << ";thermo=" << thermo.layout()
    << ";forcing=" << (coupled ? "coupled" : "analytic") << ";dynamics=" << (dynamics ? 1 : 0)
    << ";walls=" << walls;
  return s.str();
}


/// The last step's mass budget, in a fixed order.
std::vector<double*> budget_terms(StepBudget& b) {
  thermo::MassBudget& m = b.terms;
  return {&m.growth_bottom, &m.growth_water, &m.snow_ice,         &m.melt_top,
          &m.melt_bottom,   &m.melt_lateral, &m.sublimation,      &m.removed_ice,
          &m.snowfall,      &m.snow_melt,    &m.snow_sublimation, &m.snow_condensation,
          &m.snow_lateral,  &m.removed_snow, &b.mass_before,      &b.mass_after};
}

void save_keys(StateBundle& s, const std::string& prefix, const std::vector<IdPair>& keys) {
  std::vector<std::int64_t> lo, hi;
  for (const IdPair& k : keys) lo.push_back(k.lo), hi.push_back(k.hi);
  s.integers[prefix + ".lo"] = lo;
  s.integers[prefix + ".hi"] = hi;
}

std::vector<IdPair> read_keys(const BundleReader& r, const std::string& prefix) {
  const auto& lo = r.integers(prefix + ".lo");
  const auto& hi = r.integers(prefix + ".hi", lo.size());
  std::vector<IdPair> keys(lo.size());
  for (std::size_t k = 0; k < lo.size(); ++k) keys[k].lo = lo[k], keys[k].hi = hi[k];
  return keys;
}

/// The bond table's arrays and bookkeeping ("bond.*").
void save_bonds(StateBundle& s, const BondTable& b) {
  s.integers["bond.id_i"] = b.id_i;
  s.integers["bond.id_j"] = b.id_j;
  s.integers["bond.i"] = to_int64(b.i);
  s.integers["bond.j"] = to_int64(b.j);
  s.integers["bond.intact"] = to_int64(b.intact);
  s.reals["bond.width"] = b.width;
  s.reals["bond.thickness"] = b.thickness;
  s.reals["bond.rest_length"] = b.rest_length;
  s.reals["bond.p1ix"] = b.p1ix;
  s.reals["bond.p1iy"] = b.p1iy;
  s.reals["bond.p2ix"] = b.p2ix;
  s.reals["bond.p2iy"] = b.p2iy;
  s.reals["bond.p1jx"] = b.p1jx;
  s.reals["bond.p1jy"] = b.p1jy;
  s.reals["bond.p2jx"] = b.p2jx;
  s.reals["bond.p2jy"] = b.p2jy;
  s.reals["bond.chi1"] = b.chi1;
  s.reals["bond.chi2"] = b.chi2;
  s.integers["bond.version"] = {static_cast<std::int64_t>(b.version())};
  const BondBreakCounts& c = b.counts();
  s.integers["bond.counts"] = {
      static_cast<std::int64_t>(c.full_tension), static_cast<std::int64_t>(c.full_compression),
      static_cast<std::int64_t>(c.full_shear), static_cast<std::int64_t>(c.partial)};
  std::vector<double> et, ex, ey;
  std::vector<std::int64_t> emode, ei, ej, efull;
  for (const BondBreakEvent& ev : b.events()) {
    et.push_back(ev.time);
    ex.push_back(ev.x);
    ey.push_back(ev.y);
    emode.push_back(static_cast<std::int64_t>(ev.mode));
    ei.push_back(ev.id_i);
    ej.push_back(ev.id_j);
    efull.push_back(ev.full ? 1 : 0);
  }
  s.reals["bond.event.time"] = et;
  s.reals["bond.event.x"] = ex;
  s.reals["bond.event.y"] = ey;
  s.integers["bond.event.mode"] = emode;
  s.integers["bond.event.id_i"] = ei;
  s.integers["bond.event.id_j"] = ej;
  s.integers["bond.event.full"] = efull;
}

void read_local_indices(const BundleReader& r, const char* name, std::size_t nb,
                        std::size_t n_elements, std::vector<std::uint32_t>& out) {
  for (std::int64_t v : r.integers(name, nb)) {
    if (v < 0 || static_cast<std::size_t>(v) >= n_elements) {
      throw Error(std::string("restart entry '") + name + "' refers to an element beyond the " +
                  std::to_string(n_elements) + " of 'element.id'");
    }
    out.push_back(static_cast<std::uint32_t>(v));
  }
}

void read_bonds(const BundleReader& r, std::size_t n_elements, BondTable& b) {
  b.clear();
  const std::size_t nb = r.integers("bond.id_i").size();
  b.id_i = r.integers("bond.id_i", nb);
  b.id_j = r.integers("bond.id_j", nb);
  read_local_indices(r, "bond.i", nb, n_elements, b.i);
  read_local_indices(r, "bond.j", nb, n_elements, b.j);
  for (std::int64_t v : r.integers("bond.intact", nb)) b.intact.push_back(v ? 1 : 0);
  b.width = r.reals("bond.width", nb);
  b.thickness = r.reals("bond.thickness", nb);
  b.rest_length = r.reals("bond.rest_length", nb);
  b.p1ix = r.reals("bond.p1ix", nb);
  b.p1iy = r.reals("bond.p1iy", nb);
  b.p2ix = r.reals("bond.p2ix", nb);
  b.p2iy = r.reals("bond.p2iy", nb);
  b.p1jx = r.reals("bond.p1jx", nb);
  b.p1jy = r.reals("bond.p1jy", nb);
  b.p2jx = r.reals("bond.p2jx", nb);
  b.p2jy = r.reals("bond.p2jy", nb);
  b.chi1 = r.reals("bond.chi1", nb);
  b.chi2 = r.reals("bond.chi2", nb);
  const auto& c = r.integers("bond.counts", 4);
  BondBreakCounts counts;
  counts.full_tension = static_cast<std::uint64_t>(c[0]);
  counts.full_compression = static_cast<std::uint64_t>(c[1]);
  counts.full_shear = static_cast<std::uint64_t>(c[2]);
  counts.partial = static_cast<std::uint64_t>(c[3]);
  const std::size_t ne = r.reals("bond.event.time").size();
  const auto& et = r.reals("bond.event.time", ne);
  const auto& ex = r.reals("bond.event.x", ne);
  const auto& ey = r.reals("bond.event.y", ne);
  const auto& emode = r.integers("bond.event.mode", ne);
  const auto& ei = r.integers("bond.event.id_i", ne);
  const auto& ej = r.integers("bond.event.id_j", ne);
  const auto& efull = r.integers("bond.event.full", ne);
  std::vector<BondBreakEvent> events(ne);
  for (std::size_t k = 0; k < ne; ++k) {
    if (emode[k] < 0 || emode[k] > static_cast<std::int64_t>(BondFailureMode::Shear)) {
      throw Error("restart entry 'bond.event.mode' holds " + std::to_string(emode[k]));
    }
    events[k].time = et[k];
    events[k].x = ex[k];
    events[k].y = ey[k];
    events[k].mode = static_cast<BondFailureMode>(emode[k]);
    events[k].id_i = ei[k];
    events[k].id_j = ej[k];
    events[k].full = efull[k] != 0;
  }
  b.restore_bookkeeping(static_cast<std::uint64_t>(r.integer("bond.version")), counts,
                        std::move(events));
}

template <class T>
std::vector<T> narrow(const std::vector<std::int64_t>& v) {
  return std::vector<T>(v.begin(), v.end());
}

}  // namespace

void Model::save_state(StateBundle& s) const {
  s.texts["floes_version"] = FLOES_VERSION;
  s.texts["layout"] = layout_fingerprint(grid_, domain_, contact_.get(), neighbors_ != nullptr,
                                         *thermo_, coupled_, dynamics_on_, walls_.size());
  s.integers["restart_format"] = {kRestartFormat};

  // Clock and counters.
  s.reals["model.time"] = {time_};
  s.integers["model.needs_rebuild"] = {needs_rebuild_ ? 1 : 0};
  s.integers["model.stats.coupling_steps"] = {stats_.coupling_steps};
  s.integers["model.stats.substeps"] = {stats_.substeps};
  s.integers["model.stats.neighbor_builds"] = {stats_.neighbor_builds};
  s.integers["model.stats.last_substeps"] = {stats_.last_substeps};
  s.reals["model.stats.element_substeps"] = {stats_.element_substeps};
  s.reals["model.stats.last_dt_stable"] = {stats_.last_dt_stable};
  std::vector<std::int64_t> stages;
  for (Stage st : stages_) stages.push_back(static_cast<std::int64_t>(st));
  s.integers["model.stages"] = stages;

  // Elements, every field in the store's current order.
  for (int f = 0; f < kFieldCount; ++f) {
    s.reals["element." + std::string(field_name(static_cast<Field>(f)))] =
        to_std_vector(elements_.field(static_cast<Field>(f)));
  }
  s.integers["element.kind"] = to_int64(elements_.kind);
  s.integers["element.id"] = elements_.id;
  s.integers["element.next_id"] = {elements_.next_id()};
  const MassParams& mp = elements_.mass_params();
  s.reals["element.mass_params"] = {mp.rho_ice, mp.rho_snow, mp.h_min};

  // Per-element forcing of the last coupling step.
  s.reals["forcing.uw"] = uw_;
  s.reals["forcing.vw"] = vw_;
  s.reals["forcing.coriolis"] = coriolis_;
  s.reals["forcing.fext_x"] = fext_x_;
  s.reals["forcing.fext_y"] = fext_y_;
  s.integers["forcing.mobile"] = to_int64(mobile_);
  s.reals["forcing.kick_fx"] = kick_fx_;
  s.reals["forcing.kick_fy"] = kick_fy_;
  s.reals["forcing.tau_air_x"] = tau_air_x_;
  s.reals["forcing.tau_air_y"] = tau_air_y_;
  s.reals["forcing.tau_ocean_x"] = tau_ocean_x_;
  s.reals["forcing.tau_ocean_y"] = tau_ocean_y_;

  // Coupling fields on the grid: a host need not set every import again.
  const auto& imp = import_field_info();
  for (std::size_t k = 0; k < imp.size(); ++k) s.reals["import." + imp[k].name] = imports_[k];
  s.integers["import.set"] = to_int64(imports_set_);
  const auto& exp = export_field_info();
  for (std::size_t k = 0; k < exp.size(); ++k) s.reals["export." + exp[k].name] = exports_[k];

  // Walls.
  std::vector<double> wp, wv, wfx, wfy;
  for (const Wall& w : walls_) {
    wp.push_back(w.position);
    wv.push_back(w.velocity);
    wfx.push_back(w.force_x);
    wfy.push_back(w.force_y);
  }
  s.reals["wall.position"] = wp;
  s.reals["wall.velocity"] = wv;
  s.reals["wall.force_x"] = wfx;
  s.reals["wall.force_y"] = wfy;
  // Glued walls: whether the glued set was taken, and the set (ids, last store indices,
  // rest distances) of each wall one after the other, wall.glued_count[k] entries for wall k.
  std::vector<std::int64_t> wready, wcount, wgid, wgat;
  std::vector<double> wgd0;
  for (const Wall& w : walls_) {
    wready.push_back(w.glue_ready ? 1 : 0);
    wcount.push_back(static_cast<std::int64_t>(w.glued_id.size()));
    wgid.insert(wgid.end(), w.glued_id.begin(), w.glued_id.end());
    wgat.insert(wgat.end(), w.glued_at.begin(), w.glued_at.end());
    wgd0.insert(wgd0.end(), w.glued_d0.begin(), w.glued_d0.end());
  }
  s.integers["wall.glue_ready"] = wready;
  s.integers["wall.glued_count"] = wcount;
  s.integers["wall.glued_id"] = wgid;
  s.integers["wall.glued_at"] = wgat;
  s.reals["wall.glued_d0"] = wgd0;

  // Neighbor list: pairs, build positions, bound and counters.
  if (neighbors_) {
    const NeighborList::State n = neighbors_->state();
    s.integers["neighbors.i"] = to_int64(n.pairs.i);
    s.integers["neighbors.j"] = to_int64(n.pairs.j);
    s.reals["neighbors.shift_x"] = to_std_vector(n.pairs.shift_x);
    s.reals["neighbors.shift_y"] = to_std_vector(n.pairs.shift_y);
    s.integers["neighbors.shifted_begin"] = {static_cast<std::int64_t>(n.pairs.shifted_begin)};
    s.reals["neighbors.x0"] = n.x0;
    s.reals["neighbors.y0"] = n.y0;
    s.integers["neighbors.perm"] = to_int64(n.perm);
    s.reals["neighbors.bound"] = {n.bound};
    s.integers["neighbors.builds"] = {static_cast<std::int64_t>(n.builds)};
    s.integers["neighbors.built"] = {n.built ? 1 : 0};
  }

  // Contact history.
  if (contact_) {
    if (const auto* h = dynamic_cast<const HookeContact*>(contact_.get())) {
      const HookeContact::State c = h->state();
      s.integers["contact.tracking"] = {c.tracking ? 1 : 0};
      s.reals["contact.spring_x"] = c.xi_x;
      s.reals["contact.spring_y"] = c.xi_y;
      s.reals["contact.m_eff"] = c.m_eff;
      std::vector<std::int64_t> lo, hi;
      for (const PairKey& k : c.history.keys) lo.push_back(k.lo), hi.push_back(k.hi);
      s.integers["contact.history.lo"] = lo;
      s.integers["contact.history.hi"] = hi;
      s.integers["contact.history.flipped"] = to_int64(c.history.flipped);
      s.integers["contact.history.sorted"] = to_int64(c.history.sorted);
      s.integers["contact.history.old_index"] = c.history.old_index;
      s.integers["contact.history.carried"] = {static_cast<std::int64_t>(c.history.carried)};
    } else if (const auto* hz = dynamic_cast<const HertzContact*>(contact_.get())) {
      const HertzContact::State c = hz->state();
      save_keys(s, "contact.keys", c.keys);
      s.reals["contact.spring"] = c.xi;
      s.reals["contact.max_k"] = {c.max_k};
    } else if (const auto* hp = dynamic_cast<const HopkinsContact*>(contact_.get())) {
      const HopkinsContact::State c = hp->state();
      save_bonds(s, c.bonds);
      s.reals["contact.bond_kn"] = c.kn;
      s.reals["contact.bond_ks"] = c.ks;
      s.reals["contact.bond_sigma_t"] = c.sig_t;
      s.reals["contact.bond_sigma_c"] = c.sig_c;
      s.reals["contact.bond_cn"] = c.cn;
      s.reals["contact.bond_cs"] = c.cs;
      s.integers["contact.bond_version"] = {static_cast<std::int64_t>(c.bond_version)};
      save_keys(s, "contact.keys", c.keys);
      std::vector<double> xx, xy, dp;
      for (const HopkinsContactHistory& ph : c.hist) {
        xx.push_back(ph.xi_x);
        xy.push_back(ph.xi_y);
        dp.push_back(ph.delta_p);
      }
      s.reals["contact.spring_x"] = xx;
      s.reals["contact.spring_y"] = xy;
      s.reals["contact.plastic_overlap"] = dp;
      s.integers["contact.pair_bond"] = to_int64(c.pair_bond);
      s.integers["contact.bond_pair"] = to_int64(c.bond_pair);
      s.integers["contact.free_pairs"] = to_int64(c.free_pairs);
      s.reals["contact.time"] = {c.time};
      s.reals["contact.ridged_area"] = {c.ridged_area.value()};  // for readers
      s.integers["contact.ridged_area_exact"] = c.ridged_area.to_integers();
    } else {
      throw Error("restart: contact model '" + std::string(contact_->name()) +
                  "' cannot save its state yet");
    }
  }

  // Thermodynamics and slab ocean.
  ThermoStage::State t = thermo_->state();
  s.reals["thermo.sst"] = t.sst;
  s.reals["thermo.frazil"] = t.frazil;
  // The last step's export totals (per element and for removed elements per cell) and the
  // totals still waiting for ice in their cell.
  for (std::size_t k = 0; k < t.totals.element.size(); ++k) {
    const std::string name = ThermoStage::kExportTotalNames[k];
    s.reals["thermo.export." + name] = t.totals.element[k];
    s.reals["thermo.export_removed." + name] = t.totals.removed[k];
  }
  for (std::size_t k = 0; k < pending_flux_.size(); ++k) {
    s.reals["model.pending_flux." + std::to_string(k)] = pending_flux_[k];
  }
  s.reals["model.last_dt"] = {last_dt_};
  std::vector<double> budget;
  for (double* v : budget_terms(t.budget)) budget.push_back(*v);
  s.reals["thermo.budget"] = budget;
  s.integers["thermo.budget.counts"] = {static_cast<std::int64_t>(t.budget.created),
                                        static_cast<std::int64_t>(t.budget.removed_count)};
}

void Model::restore_state(const StateBundle& s) {
  const BundleReader r(s);
  // Version and layout first: a clear error before anything is read.
  if (s.texts.count("floes_version") == 0 || s.integers.count("restart_format") == 0) {
    throw Error("the state is not a floes restart (no floes_version / restart_format)");
  }
  if (r.integer("restart_format") != kRestartFormat || r.text("floes_version") != FLOES_VERSION) {
    throw Error("restart written by floes " + r.text("floes_version") + " (restart format " +
                std::to_string(r.integer("restart_format")) + "), this is floes " + FLOES_VERSION +
                " (format " + std::to_string(kRestartFormat) +
                "): an exact restart needs the same version; start the run again from its "
                "initial state");
  }
  const std::string layout =
      layout_fingerprint(grid_, domain_, contact_.get(), neighbors_ != nullptr, *thermo_, coupled_,
                         dynamics_on_, walls_.size());
  if (r.text("layout") != layout) {
    throw Error("restart written for a different configuration: it has '" + r.text("layout") +
                "', this configuration gives '" + layout +
                "'; the grid (grid.*), domain.periodic_*, contact.model, thermo.model / "
                "thermo.atmosphere / thermo.ocean, forcing.source, dynamics.enabled and the "
                "walls must be those of the run that wrote it");
  }

  // Read everything into a fresh store first, so a bad entry leaves the model untouched.
  const std::size_t n = r.integers("element.id").size();
  const std::size_t nc = grid_.size();
  ElementStore e;
  for (int f = 0; f < kFieldCount; ++f) {
    const std::vector<double>& v =
        r.reals("element." + std::string(field_name(static_cast<Field>(f))), n);
    e.field(static_cast<Field>(f)).assign(v.begin(), v.end());
  }
  for (std::int64_t k : r.integers("element.kind", n)) {
    if (k != 0 && k != 1) throw Error("restart entry 'element.kind' holds " + std::to_string(k));
    e.kind.push_back(static_cast<std::uint8_t>(k));
  }
  e.id = r.integers("element.id", n);
  e.set_next_id(r.integer("element.next_id"));
  const auto& mpv = r.reals("element.mass_params", 3);
  MassParams mp;
  mp.rho_ice = mpv[0];
  mp.rho_snow = mpv[1];
  mp.h_min = mpv[2];
  e.set_mass_params(mp);

  const auto& imp = import_field_info();
  std::vector<std::vector<double>> imports(imp.size());
  for (std::size_t k = 0; k < imp.size(); ++k) imports[k] = r.reals("import." + imp[k].name, nc);
  const auto& set = r.integers("import.set", imp.size());
  const auto& exp = export_field_info();
  std::vector<std::vector<double>> exports(exp.size());
  for (std::size_t k = 0; k < exp.size(); ++k) exports[k] = r.reals("export." + exp[k].name, nc);

  const std::size_t nw = walls_.size();
  const auto& wp = r.reals("wall.position", nw);
  const auto& wv = r.reals("wall.velocity", nw);
  const auto& wfx = r.reals("wall.force_x", nw);
  const auto& wfy = r.reals("wall.force_y", nw);
  const auto& wready = r.integers("wall.glue_ready", nw);
  const auto& wcount = r.integers("wall.glued_count", nw);
  std::size_t nglued = 0;
  for (std::int64_t c : wcount) {
    if (c < 0) throw Error("restart entry 'wall.glued_count' holds " + std::to_string(c));
    nglued += static_cast<std::size_t>(c);
  }
  const auto& wgid = r.integers("wall.glued_id", nglued);
  const auto& wgat = r.integers("wall.glued_at", nglued);
  const auto& wgd0 = r.reals("wall.glued_d0", nglued);
  for (std::int64_t v : wgat) {
    if (v < 0) throw Error("restart entry 'wall.glued_at' holds " + std::to_string(v));
  }

  NeighborList::State ns;
  if (neighbors_) {
    const auto& pi = r.integers("neighbors.i");
    const auto& pj = r.integers("neighbors.j", pi.size());
    for (std::size_t k = 0; k < pi.size(); ++k) {
      if (pi[k] < 0 || pj[k] < 0 || static_cast<std::size_t>(pi[k]) >= n ||
          static_cast<std::size_t>(pj[k]) >= n) {
        throw Error("restart entry 'neighbors.i/j' refers to an element beyond the " +
                    std::to_string(n) + " of 'element.id'");
      }
    }
    ns.pairs.i.assign(pi.begin(), pi.end());
    ns.pairs.j.assign(pj.begin(), pj.end());
    const std::vector<double>& sx = r.reals_0_or("neighbors.shift_x", pi.size());
    ns.pairs.shift_x.assign(sx.begin(), sx.end());
    const std::vector<double>& sy = r.reals("neighbors.shift_y", sx.size());
    ns.pairs.shift_y.assign(sy.begin(), sy.end());
    ns.pairs.shifted_begin = static_cast<std::size_t>(r.integer("neighbors.shifted_begin"));
    ns.x0 = r.reals("neighbors.x0");
    ns.y0 = r.reals("neighbors.y0", ns.x0.size());
    const auto& perm = r.integers("neighbors.perm");
    ns.perm.assign(perm.begin(), perm.end());
    ns.bound = r.real("neighbors.bound");
    ns.builds = static_cast<std::size_t>(r.integer("neighbors.builds"));
    ns.built = r.integer("neighbors.built") != 0;
  }

  HookeContact::State hs;
  HertzContact::State hzs;
  HopkinsContact::State hps;
  auto* hooke = dynamic_cast<HookeContact*>(contact_.get());
  auto* hertz = dynamic_cast<HertzContact*>(contact_.get());
  auto* hopkins = dynamic_cast<HopkinsContact*>(contact_.get());
  if (contact_ && !hooke && !hertz && !hopkins) {
    throw Error("restart: contact model '" + std::string(contact_->name()) +
                "' cannot restore its state yet");
  }
  if (hertz) {
    hzs.keys = read_keys(r, "contact.keys");
    hzs.xi = r.reals("contact.spring", hzs.keys.size());
    hzs.max_k = r.real("contact.max_k");
  }
  if (hopkins) {
    read_bonds(r, n, hps.bonds);
    const std::size_t nb = hps.bonds.size();
    hps.kn = r.reals("contact.bond_kn");  // as of the last refresh (any size)
    hps.ks = r.reals("contact.bond_ks", hps.kn.size());
    hps.sig_t = r.reals("contact.bond_sigma_t", hps.kn.size());
    hps.sig_c = r.reals("contact.bond_sigma_c", hps.kn.size());
    hps.cn = r.reals("contact.bond_cn", hps.kn.size());
    hps.cs = r.reals("contact.bond_cs", hps.kn.size());
    hps.bond_version = static_cast<std::uint64_t>(r.integer("contact.bond_version"));
    hps.keys = read_keys(r, "contact.keys");
    const std::size_t np = hps.keys.size();
    const auto& xx = r.reals("contact.spring_x", np);
    const auto& xy = r.reals("contact.spring_y", np);
    const auto& dp = r.reals("contact.plastic_overlap", np);
    hps.hist.resize(np);
    for (std::size_t k = 0; k < np; ++k) hps.hist[k] = {xx[k], xy[k], dp[k]};
    hps.pair_bond = narrow<std::int32_t>(r.integers("contact.pair_bond", np));
    hps.bond_pair = narrow<std::int32_t>(r.integers("contact.bond_pair"));
    hps.free_pairs = narrow<std::uint32_t>(r.integers("contact.free_pairs"));
    for (std::int32_t v : hps.pair_bond) {
      if (v >= static_cast<std::int64_t>(nb)) {
        throw Error("restart entry 'contact.pair_bond' is out of range");
      }
    }
    for (std::uint32_t v : hps.free_pairs) {
      if (v >= np) throw Error("restart entry 'contact.free_pairs' is out of range");
    }
    hps.time = r.real("contact.time");
    hps.ridged_area =
        ExactSum::from_integers(r.integers("contact.ridged_area_exact", ExactSum::kIntegers));
  }
  if (hooke) {
    const std::size_t np = ns.pairs.size();
    hs.tracking = r.integer("contact.tracking") != 0;
    hs.xi_x = r.reals_0_or("contact.spring_x", np);
    hs.xi_y = r.reals("contact.spring_y", hs.xi_x.size());
    hs.m_eff = r.reals_0_or("contact.m_eff", np);
    const auto& lo = r.integers("contact.history.lo");
    const auto& hi = r.integers("contact.history.hi", lo.size());
    for (std::size_t k = 0; k < lo.size(); ++k) hs.history.keys.push_back(PairKey{lo[k], hi[k]});
    const auto& fl = r.integers("contact.history.flipped", lo.size());
    hs.history.flipped.assign(fl.begin(), fl.end());
    const auto& so = r.integers("contact.history.sorted", lo.size());
    for (std::int64_t k : so) {
      if (k < 0 || static_cast<std::size_t>(k) >= lo.size()) {
        throw Error("restart entry 'contact.history.sorted' is out of range");
      }
      hs.history.sorted.push_back(static_cast<std::uint32_t>(k));
    }
    hs.history.old_index = r.integers("contact.history.old_index");
    hs.history.carried = static_cast<std::size_t>(r.integer("contact.history.carried"));
  }

  ThermoStage::State ts;
  ts.sst = r.reals("thermo.sst", nc);
  ts.frazil = r.reals("thermo.frazil", nc);
  {
    if (r.has_reals(std::string("thermo.export.") + ThermoStage::kExportTotalNames[0])) {
      ts.totals.element.resize(ThermoStage::kExportTotals);
      ts.totals.removed.resize(ThermoStage::kExportTotals);
      for (std::size_t k = 0; k < ThermoStage::kExportTotals; ++k) {
        const std::string name = ThermoStage::kExportTotalNames[k];
        ts.totals.element[k] = r.reals("thermo.export." + name);
        ts.totals.removed[k] = r.reals("thermo.export_removed." + name, nc);
      }
    }
    pending_flux_.clear();
    for (std::size_t k = 0; r.has_reals("model.pending_flux." + std::to_string(k)); ++k) {
      pending_flux_.push_back(r.reals("model.pending_flux." + std::to_string(k), nc));
    }
    last_dt_ = r.real("model.last_dt");
    const auto terms = budget_terms(ts.budget);
    const auto& bv = r.reals("thermo.budget", terms.size());
    for (std::size_t k = 0; k < terms.size(); ++k) *terms[k] = bv[k];
    const auto& bc = r.integers("thermo.budget.counts", 2);
    ts.budget.created = static_cast<std::size_t>(bc[0]);
    ts.budget.removed_count = static_cast<std::size_t>(bc[1]);
  }

  std::vector<std::uint8_t> mobile;
  for (std::int64_t v : r.integers("forcing.mobile"))
    mobile.push_back(static_cast<std::uint8_t>(v));
  std::vector<Stage> stages;
  for (std::int64_t v : r.integers("model.stages")) {
    if (v < 0 || v > static_cast<std::int64_t>(Stage::Export)) {
      throw Error("restart entry 'model.stages' holds " + std::to_string(v));
    }
    stages.push_back(static_cast<Stage>(v));
  }
  ModelStats st;
  st.coupling_steps = r.integer("model.stats.coupling_steps");
  st.substeps = r.integer("model.stats.substeps");
  st.neighbor_builds = r.integer("model.stats.neighbor_builds");
  st.last_substeps = static_cast<int>(r.integer("model.stats.last_substeps"));
  st.element_substeps = r.real("model.stats.element_substeps");
  st.last_dt_stable = r.real("model.stats.last_dt_stable");

  // Everything read and checked: replace the state. The per-element forcing and flux arrays
  // are put back as saved, whatever their size: they belong to the element set of the step
  // that filled them (the element fluxes, e.g., to the elements before frazil creation).
  uw_ = r.reals("forcing.uw");
  vw_ = r.reals("forcing.vw");
  coriolis_ = r.reals("forcing.coriolis");
  fext_x_ = r.reals("forcing.fext_x");
  fext_y_ = r.reals("forcing.fext_y");
  kick_fx_ = r.reals("forcing.kick_fx");
  kick_fy_ = r.reals("forcing.kick_fy");
  tau_air_x_ = r.reals("forcing.tau_air_x");
  tau_air_y_ = r.reals("forcing.tau_air_y");
  tau_ocean_x_ = r.reals("forcing.tau_ocean_x");
  tau_ocean_y_ = r.reals("forcing.tau_ocean_y");
  mobile_ = std::move(mobile);
  elements_ = std::move(e);
  imports_ = std::move(imports);
  imports_set_.assign(set.begin(), set.end());
  for (std::size_t k = 0; k < nw; ++k) {
    walls_[k].position = wp[k];
    walls_[k].velocity = wv[k];
    walls_[k].force_x = wfx[k];
    walls_[k].force_y = wfy[k];
  }
  for (std::size_t k = 0, at = 0; k < nw; ++k) {
    Wall& w = walls_[k];
    const std::size_t c = static_cast<std::size_t>(wcount[k]);
    w.glue_ready = wready[k] != 0;
    w.glued_id.assign(wgid.begin() + at, wgid.begin() + at + c);
    w.glued_at.assign(wgat.begin() + at, wgat.begin() + at + c);
    w.glued_d0.assign(wgd0.begin() + at, wgd0.begin() + at + c);
    at += c;
  }
  if (neighbors_) neighbors_->restore(std::move(ns));
  if (hooke) hooke->restore(std::move(hs));
  if (hertz) hertz->restore(std::move(hzs));
  if (hopkins) hopkins->restore(std::move(hps));
  thermo_->restore(std::move(ts));
  time_ = r.real("model.time");
  needs_rebuild_ = r.integer("model.needs_rebuild") != 0;
  ++plan_epoch_;  // a window plan made before the restart is stale
  stats_ = st;
  stages_ = std::move(stages);
  // Remap weights and the gridded ice state are functions of the elements: rebuild them as
  // the last Remap stage did, then put back the exports exactly as saved.
  remap_and_export();
  exports_ = std::move(exports);
}

}  // namespace floes
