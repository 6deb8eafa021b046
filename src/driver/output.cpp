#include "driver/output.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <unordered_map>

#include "bonds/hopkins_contact.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "io/history_writer.hpp"
#include "model/model.hpp"
#include "remap/simip_fields.hpp"

namespace floes {

struct OutputSchedule::Impl {
  // Full bond breaks, one CSV line each, written under a temporary name until finish().
  std::string breaks_path;
  std::ofstream breaks;
  std::vector<int> bond_count;
  std::unique_ptr<HistoryWriter> history;
  std::unique_ptr<ElementSnapshotWriter> snapshots;
  SimipElementInputs stresses;
  bool history_on_any_rank = false;  // the gridded fields are computed by every rank
};

void declare_output_config(Schema& s) { declare_io_config(s); }

OutputSchedule::OutputSchedule(const Config& cfg, const Model& model, const std::string& out_dir,
                               const DateTime&, Calendar)
    : impl_(std::make_unique<Impl>()) {
  // One writer: on several ranks the state is the same everywhere (model/model.hpp), and
  // rank 0 writes every file. The gridded history fields are remapped by all ranks together
  // (each adds its own elements, RemapWeights); the other ranks also drain the bond-failure
  // events.
  HistoryParams hp = history_params_from_config(cfg);
  impl_->history_on_any_rank = hp.enabled;
  if (!model.comm().root()) return;
  hp.output_dir = out_dir;
  hp.meta.title = cfg.get_string("run.name");
  if (hp.enabled) impl_->history = std::make_unique<HistoryWriter>(model.grid(), hp);
  bool snapshots = false;
  ElementSnapshotParams sp = element_snapshot_params_from_config(cfg, snapshots);
  sp.path = (std::filesystem::path(out_dir) / std::filesystem::path(sp.path).filename()).string();
  sp.meta.title = hp.meta.title;
  if (snapshots) impl_->snapshots = std::make_unique<ElementSnapshotWriter>(sp);
  if (model.hopkins()) {
    impl_->breaks_path = (std::filesystem::path(out_dir) / "floes_bond_breaks.csv").string();
    impl_->breaks.open(impl_->breaks_path + ".tmp");
    if (!impl_->breaks) {
      throw Error(impl_->breaks_path + ".tmp: cannot write the bond-break file (check io.output_dir)");
    }
    impl_->breaks << "# floes bond breaks: time (s since run.start), place of the failing end "
                     "(m), mode, global ids of the two elements\n"
                     "time,x,y,mode,id_i,id_j\n";
    impl_->breaks.precision(17);
  }
}

namespace {
const char* mode_name(BondFailureMode m) {
  switch (m) {
    case BondFailureMode::Tension: return "tension";
    case BondFailureMode::Compression: return "compression";
    case BondFailureMode::Shear: return "shear";
    default: return "none";
  }
}

// Intact bonds per element, by global id (local indices may be stale after thermodynamics).
void count_bonds(const HopkinsContact& h, const ElementStore& e, std::vector<int>& count) {
  std::unordered_map<std::int64_t, std::size_t> index;
  index.reserve(e.size());
  for (std::size_t i = 0; i < e.size(); ++i) index[e.id[i]] = i;
  count.assign(e.size(), 0);
  const BondTable& b = h.bonds();
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (!b.intact[k]) continue;
    for (std::int64_t id : {b.id_i[k], b.id_j[k]}) {
      auto it = index.find(id);
      if (it != index.end()) ++count[it->second];
    }
  }
}
}  // namespace

OutputSchedule::~OutputSchedule() = default;

void OutputSchedule::begin(const Model& model) {
  if (impl_->snapshots) impl_->snapshots->write(model.time(), model.elements(), nullptr);
}

void OutputSchedule::after_step(Model& model, double dt) {
  if (HopkinsContact* h = model.hopkins(); h && !impl_->breaks.is_open()) {
    h->bonds().take_events();  // not rank 0: nothing to write, but the events must not pile up
  } else if (h) {
    for (const BondBreakEvent& ev : h->bonds().take_events()) {
      if (!ev.full) continue;  // partial failures only move an end of the intact span
      impl_->breaks << ev.time << "," << ev.x << "," << ev.y << "," << mode_name(ev.mode) << ","
                    << ev.id_i << "," << ev.id_j << "\n";
    }
  }
  if (impl_->history_on_any_rank) {
    SimipElementInputs& st = impl_->stresses;
    st.tau_air_x = model.air_stress_x();
    st.tau_air_y = model.air_stress_y();
    st.tau_ocean_x = model.ocean_stress_x();
    st.tau_ocean_y = model.ocean_stress_y();
    if (st.tau_air_x.size() != model.elements().size()) st = SimipElementInputs{};
    if (st.tau_ocean_x.size() != model.elements().size()) {
      st.tau_ocean_x.clear();
      st.tau_ocean_y.clear();
    }
    // sicompstren: the ridging strength P_r = c_r h of the hopkins contact (PHYSICS §5), the
    // largest normal force per unit length an unbonded contact carries (N m-1).
    st.compressive_strength.clear();
    if (const HopkinsContact* h = model.hopkins(); h && h->params().ridging) {
      const ElementStore& e = model.elements();
      st.compressive_strength.resize(e.size());
      for (std::size_t i = 0; i < e.size(); ++i) {
        st.compressive_strength[i] = h->params().c_r * e.thickness(i);
      }
    }
    GriddedFields g = compute_simip_fields(model.grid(), model.elements(), model.remap_weights(),
                                           model.time(), dt, &st, &model.grid_ice());  // collective
    if (impl_->history) impl_->history->add_step(std::move(g));
  }
  if (impl_->snapshots && impl_->snapshots->due(model.time())) {
    const std::vector<int>* counts = nullptr;
    if (const HopkinsContact* h = model.hopkins()) {
      count_bonds(*h, model.elements(), impl_->bond_count);
      counts = &impl_->bond_count;
    }
    impl_->snapshots->maybe_write(model.time(), model.elements(), counts);
  }
}

void OutputSchedule::finish(const Model&, bool write_partial) {
  if (impl_->history) {
    impl_->history->finalize(write_partial);
    for (const auto& f : impl_->history->files_written()) files_.push_back(f);
  }
  if (impl_->snapshots) {
    impl_->snapshots->finalize();
    files_.push_back(impl_->snapshots->path());
  }
  if (impl_->breaks.is_open()) {
    impl_->breaks.close();
    std::filesystem::rename(impl_->breaks_path + ".tmp", impl_->breaks_path);
    files_.push_back(impl_->breaks_path);
  }
}

void OutputSchedule::save_state(StateBundle& b) const {
  b.integers["history.enabled"] = {impl_->history ? 1 : 0};
  if (!impl_->history) return;
  const HistoryWriter::State st = impl_->history->state();
  b.integers["history.started"] = {st.started ? 1 : 0};
  b.reals["history.interval"] = {st.interval_start, st.interval_end, st.accumulated};
  b.reals["history.last_siconc"] = st.last_siconc;
  std::string names;
  for (std::size_t k = 0; k < st.names.size(); ++k) {
    names += (k ? "," : "") + st.names[k];
    b.reals["history.sum." + st.names[k]] = st.sum[k];
    b.reals["history.weight." + st.names[k]] = st.weight[k];
    b.reals["history.last." + st.names[k]] = st.last[k];
  }
  b.texts["history.names"] = names;
}

void OutputSchedule::restore_state(const StateBundle& b) {
  const auto en = b.integers.find("history.enabled");
  if (!impl_->history || en == b.integers.end() || en->second.empty() || en->second[0] == 0) {
    return;  // no accumulation saved (or none wanted now): the history starts afresh
  }
  auto reals = [&b](const std::string& name) -> const std::vector<double>& {
    const auto it = b.reals.find(name);
    if (it == b.reals.end()) throw Error("restart state has no entry '" + name + "'");
    return it->second;
  };
  HistoryWriter::State st;
  const auto started = b.integers.find("history.started");
  st.started = started != b.integers.end() && !started->second.empty() && started->second[0];
  const auto& iv = reals("history.interval");
  if (iv.size() != 3) throw Error("restart entry 'history.interval' must have 3 values");
  st.interval_start = iv[0];
  st.interval_end = iv[1];
  st.accumulated = iv[2];
  st.last_siconc = reals("history.last_siconc");
  const auto nt = b.texts.find("history.names");
  const std::string names = nt == b.texts.end() ? std::string() : nt->second;
  for (std::size_t p = 0; p < names.size();) {
    const std::size_t q = std::min(names.find(',', p), names.size());
    st.names.push_back(names.substr(p, q - p));
    p = q + 1;
  }
  for (const auto& n : st.names) {
    st.sum.push_back(reals("history.sum." + n));
    st.weight.push_back(reals("history.weight." + n));
    st.last.push_back(reals("history.last." + n));
  }
  impl_->history->restore(st);
}

}  // namespace floes
