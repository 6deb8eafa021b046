#pragma once
// The standalone driver: owns time, the run schedule, output and stopping (STYLE rule 1).
#include <string>
#include <vector>

namespace floes {

class Schema;
class Config;

/// Every key `floes` reads: the model's and the driver's (run.*, output.*).
Schema build_schema();
/// The embedded default scene (configs/default.yaml compiled in).
const std::string& default_scene_yaml();

struct RunOptions {
  std::string out_dir;      // --out; empty: output.dir from the config
  bool progress = true;     // a progress line on a terminal
  bool quiet = false;
  // --trace-balance: one line per balance check of the decomposed dynamics (rank 0)
  bool trace_balance = false;
};

/// Run a validated config to its end; returns the process exit code.
int run_scene(const Config& config, const RunOptions& options);

}  // namespace floes
