#include "driver/restart_schedule.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/config.hpp"
#include "core/error.hpp"
#include "io/restart.hpp"
#include "model/model.hpp"

namespace floes {

void declare_restart_config(Schema& s) {
  s.add_double("restart.interval", 0.0, "s", 0.0, {},
               "write a restart file every interval of model time (since run.start); 0: only "
               "at the end (restart.at_end)");
  s.add_bool("restart.at_end", true, "write a restart file at the end of the run");
  s.add_string("restart.file", "",
               "restart file to start from (empty: a fresh start from the initial state); "
               "the run continues from its time to run.duration");
  s.add_string("restart.prefix", "floes_restart",
               "restart file names: <io.output_dir>/<prefix>.YYYY-MM-DD-SSSSS.nc");
}

RestartSchedule::RestartSchedule(const Config& c, const std::string& out_dir, const DateTime& start,
                                 Calendar calendar)
    : out_dir_(out_dir), start_(start), calendar_(calendar) {
  interval_ = c.get_double("restart.interval");
  at_end_ = c.get_bool("restart.at_end");
  file_ = c.get_string("restart.file");
  prefix_ = c.get_string("restart.prefix");
  if (prefix_.empty() || prefix_.find('/') != std::string::npos) {
    c.fail("restart.prefix", "must be a non-empty file name prefix without '/'");
  }
  if (interval_ > 0 && c.schema().find("run.coupling_interval") != nullptr) {
    const double dt = c.get_double("run.coupling_interval");
    const double k = interval_ / dt;
    if (std::fabs(k - std::round(k)) > 1e-9 * std::max(1.0, k)) {
      c.fail("restart.interval", "must be a whole number of run.coupling_interval (" +
                                     std::to_string(dt) + " s), or 0 for the end only");
    }
  }
}

std::string RestartSchedule::path_for(double time) const {
  const DateTime d = add_seconds(start_, time, calendar_);
  const long sec = std::lround(d.hour * 3600.0 + d.minute * 60.0 + d.second);
  char name[64];
  std::snprintf(name, sizeof name, ".%04d-%02d-%02d-%05ld.nc", d.year, d.month, d.day, sec);
  return (std::filesystem::path(out_dir_) / (prefix_ + name)).string();
}

bool RestartSchedule::begin(Model& model, RestartHook hook) {
  hook_ = std::move(hook);
  if (file_.empty()) return false;
  const StateBundle state = read_restart(file_);  // errors name the file
  try {
    model.restore_state(state);
    if (hook_.restore) hook_.restore(state);
  } catch (const Error& e) {
    throw Error(file_ + ": cannot restart from this file: " + e.what());
  }
  return true;
}

long RestartSchedule::first_step(const Model& model, double dt, long nsteps) const {
  const double k = model.time() / dt;
  const long first = std::lround(k);
  if (std::fabs(k - first) > 1e-9 * std::max(1.0, k)) {
    throw Error(file_ + ": the restart time " + std::to_string(model.time()) +
                " s is not a whole number of run.coupling_interval (" + std::to_string(dt) +
                " s); use the coupling interval of the run that wrote it");
  }
  if (first > nsteps) {
    throw Error(file_ + ": the restart time " + std::to_string(model.time()) +
                " s is after the end of the run (run.duration = " + std::to_string(nsteps * dt) +
                " s, counted from run.start); set run.duration to the end time of the whole run");
  }
  return first;
}

std::string RestartSchedule::write(const Model& model) {
  StateBundle state;
  model.save_state(state);
  if (hook_.save) hook_.save(state);
  const std::string path = path_for(model.time());
  write_restart(path, state);
  files_.push_back(path);
  last_written_ = model.time();
  return path;
}

void RestartSchedule::after_step(const Model& model, double time) {
  wrote_last_ = false;
  if (!(interval_ > 0)) return;
  const double k = time / interval_;
  if (std::fabs(k - std::round(k)) > 1e-9 * std::max(1.0, k)) return;
  write(model);
  wrote_last_ = true;
}

void RestartSchedule::finish(const Model& model) {
  if (!at_end_) return;
  if (!(wrote_last_ && last_written_ == model.time())) write(model);
  wrote_last_ = true;
}

}  // namespace floes
