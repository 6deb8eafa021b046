#pragma once
// The driver's restart schedule (issue 6 "Restart", docs/user-guide-restart.md): writes the
// whole state (Model::save_state plus the driver's own, e.g. the history writer's time-mean
// accumulation) to netCDF restart files every restart.interval and at the end, and starts a
// run from restart.file (or `floes run --restart FILE`).
//
// Files: <output dir>/<restart.prefix>.YYYY-MM-DD-SSSSS.nc, the date of the state in the
// run's calendar and SSSSS the seconds since midnight, each written as NAME.tmp and renamed
// when complete (io/restart.hpp).
//
// run.duration is the end of the run in model time (since run.start): a run restarted from a
// state at time T continues from T to run.duration, so the same scene file with restart.file
// set continues a stopped run to the same end.
#include <functional>
#include <string>
#include <vector>

#include "core/calendar.hpp"
#include "core/state_bundle.hpp"

namespace floes {

class Schema;
class Config;
class Model;

/// Keys restart.interval, restart.at_end, restart.file, restart.prefix.
void declare_restart_config(Schema& schema);

/// State saved and restored with the model by the driver (the output schedule's
/// accumulators). Either function may be empty.
struct RestartHook {
  std::function<void(StateBundle&)> save;
  std::function<void(const StateBundle&)> restore;
};

class RestartSchedule {
 public:
  /// Reads restart.* (and run.coupling_interval when the schema has it: restart.interval must
  /// be a whole number of coupling intervals). Files go to out_dir.
  RestartSchedule(const Config& config, const std::string& out_dir, const DateTime& start,
                  Calendar calendar);

  /// When restart.file is set: read it, restore the model and then the hook, and return
  /// true. Every error names the file. Otherwise returns false. The hook is kept for the
  /// files written later.
  bool begin(Model& model, RestartHook hook = {});
  /// The index of the first coupling step still to run: model.time() / dt, which must be a
  /// whole number not above nsteps (clear error naming the file otherwise).
  long first_step(const Model& model, double dt, long nsteps) const;

  /// After a coupling step that ended at `time` (s since run.start): writes a restart when
  /// time is a multiple of restart.interval (> 0).
  void after_step(const Model& model, double time);
  /// End of the run: writes a restart when restart.at_end and none was written at this time.
  void finish(const Model& model);
  /// True when the state of the last after_step/finish time is in a restart file (the
  /// history writer then leaves its partial interval to the next run).
  bool wrote_at_end() const { return wrote_last_; }

  /// Write a restart of the current state now; returns its path.
  std::string write(const Model& model);
  /// The file name of a state at `time` (s since run.start).
  std::string path_for(double time) const;
  /// Paths of the restart files written so far.
  const std::vector<std::string>& files() const { return files_; }
  /// The file this run started from (empty: a fresh start).
  const std::string& restart_file() const { return file_; }

 private:
  std::string out_dir_, prefix_, file_;
  double interval_ = 0.0;  // s, 0: only at the end
  bool at_end_ = true;
  DateTime start_;
  Calendar calendar_;
  RestartHook hook_;
  std::vector<std::string> files_;
  double last_written_ = -1.0;
  bool wrote_last_ = false;
};

}  // namespace floes
