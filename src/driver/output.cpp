#include "driver/output.hpp"

#include <filesystem>

#include "core/config.hpp"
#include "io/history_writer.hpp"
#include "model/model.hpp"
#include "remap/simip_fields.hpp"

namespace floes {

struct OutputSchedule::Impl {
  std::unique_ptr<HistoryWriter> history;
  std::unique_ptr<ElementSnapshotWriter> snapshots;
  SimipElementInputs stresses;
};

void declare_output_config(Schema& s) { declare_io_config(s); }

OutputSchedule::OutputSchedule(const Config& cfg, const Model& model, const std::string& out_dir,
                               const DateTime&, Calendar)
    : impl_(std::make_unique<Impl>()) {
  HistoryParams hp = history_params_from_config(cfg);
  hp.output_dir = out_dir;
  hp.meta.title = cfg.get_string("run.name");
  if (hp.enabled) impl_->history = std::make_unique<HistoryWriter>(model.grid(), hp);
  bool snapshots = false;
  ElementSnapshotParams sp = element_snapshot_params_from_config(cfg, snapshots);
  sp.path = (std::filesystem::path(out_dir) / std::filesystem::path(sp.path).filename()).string();
  sp.meta.title = hp.meta.title;
  if (snapshots) impl_->snapshots = std::make_unique<ElementSnapshotWriter>(sp);
}

OutputSchedule::~OutputSchedule() = default;

void OutputSchedule::begin(const Model& model) {
  if (impl_->snapshots) impl_->snapshots->write(model.time(), model.elements(), nullptr);
}

void OutputSchedule::after_step(const Model& model, double dt) {
  if (impl_->history) {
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
    impl_->history->add_step(compute_simip_fields(model.grid(), model.elements(),
                                                  model.remap_weights(), model.time(), dt, &st));
  }
  if (impl_->snapshots) impl_->snapshots->maybe_write(model.time(), model.elements(), nullptr);
}

void OutputSchedule::finish(const Model&) {
  if (impl_->history) {
    impl_->history->finalize();
    for (const auto& f : impl_->history->files_written()) files_.push_back(f);
  }
  if (impl_->snapshots) {
    impl_->snapshots->finalize();
    files_.push_back(impl_->snapshots->path());
  }
}

}  // namespace floes
