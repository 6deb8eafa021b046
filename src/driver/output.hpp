#pragma once
// The driver's output schedule: gridded history (SIMIP names, time means) and element
// snapshots, written on the intervals of the output.* keys.
#include <memory>
#include <string>
#include <vector>

#include "core/calendar.hpp"
#include "core/state_bundle.hpp"

namespace floes {

class Schema;
class Config;
class Model;

void declare_output_config(Schema& schema);

class OutputSchedule {
 public:
  OutputSchedule(const Config& config, const Model& model, const std::string& out_dir,
                 const DateTime& start, Calendar calendar);
  ~OutputSchedule();
  void begin(const Model& model);
  /// After each coupling step of length dt (s).
  /// Non-const: drains the bond-failure events of the step into the break file.
  void after_step(Model& model, double dt);
  /// Close and publish all files (renamed from their temporary names). write_partial = false
  /// (the run stops for a restart): the history's partial interval is left to the next run.
  void finish(const Model& model, bool write_partial = true);
  /// The history writer's accumulation ("history.*" entries), for a restart file; restore it
  /// before the first after_step of a restarted run.
  void save_state(StateBundle& state) const;
  void restore_state(const StateBundle& state);
  /// Paths of the files written so far.
  const std::vector<std::string>& files() const { return files_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<std::string> files_;
};

}  // namespace floes
