// floes: command-line entry point.  floes run [CONFIG] [--set key=value ...] [--out DIR]
//                                    floes validate CONFIG | floes describe | floes --version
#include <chrono>
#include <thread>
#include <CLI/CLI.hpp>

#include <iostream>

#include "core/config.hpp"
#include "core/error.hpp"
#include "driver/run_loop.hpp"
#include "parallel/comm.hpp"

using namespace floes;

namespace {

Config load(const Schema& schema, const std::string& path, const std::vector<std::string>& sets) {
  Config cfg = path.empty() ? Config::from_yaml(schema, default_scene_yaml(), "<embedded default scene>")
                            : Config::from_file(schema, path);
  for (const auto& s : sets) cfg.set_override(s);
  return cfg;
}

void describe(const Schema& schema) {
  std::string section;
  for (const auto& [path, spec] : schema.keys()) {
    const std::string sec = path.substr(0, path.find('.'));
    if (sec != section) {
      std::cout << (section.empty() ? "" : "\n") << sec << ":\n";
      section = sec;
    }
    std::cout << "  " << path << "  (" << key_type_name(spec.type);
    if (!spec.units.empty() && spec.units != "1") std::cout << ", " << spec.units;
    std::cout << ")  default " << format_value(spec.default_value);
    if (spec.min || spec.max) {
      std::cout << "  range [" << (spec.min ? format_value(*spec.min) : "-inf") << ", "
                << (spec.max ? format_value(*spec.max) : "inf") << "]";
    }
    if (!spec.choices.empty()) {
      std::cout << "  one of:";
      for (const auto& c : spec.choices) std::cout << " " << c;
    }
    std::cout << "\n      " << spec.help << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Under mpirun every rank runs this same program (ARCHITECTURE "Parallelism"); rank 0
  // prints and writes. Without MPI (or without mpirun) this is a no-op.
  MpiSession mpi(&argc, &argv);
  const Comm world = Comm::world();
  // An error stops every rank: the others would wait in a collective forever.
  auto fail = [&world](int code) {
    if (world.parallel()) MpiSession::abort(code);
    return code;
  };
  CLI::App app{"floes: discrete-element sea ice for climate models"};
  app.set_version_flag("--version", std::string("floes ") + FLOES_VERSION);
  app.require_subcommand(1);

  std::string config_path, out_dir;
  std::vector<std::string> sets;
  bool quiet = false;
  auto* run = app.add_subcommand("run", "run a scene (the embedded default scene without CONFIG)");
  run->add_option("config", config_path, "scene file (YAML)");
  run->add_option("--set", sets, "override a key: --set run.duration='2 day'")->take_all();
  run->add_option("--out", out_dir, "output directory (default: output.dir of the scene)");
  run->add_flag("--quiet,-q", quiet, "no progress line and no summary");
  bool trace_balance = false;
  run->add_flag("--trace-balance", trace_balance,
                "on several MPI ranks: one line per balance check of the decomposed dynamics "
                "(every rank's busy time, the lead, the verdict)");
  std::string restart_file;
  run->add_option("--restart", restart_file, "start from a restart file (sets restart.file)");

  std::string validate_path;
  std::vector<std::string> vsets;
  auto* validate = app.add_subcommand("validate", "check a scene file without running it");
  validate->add_option("config", validate_path, "scene file (YAML)")->required();
  validate->add_option("--set", vsets, "override a key")->take_all();

  auto* desc = app.add_subcommand("describe", "list every configuration key");
  auto* show_default = app.add_subcommand("default-scene", "print the embedded default scene");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  try {
    const Schema schema = build_schema();
    if (*desc) {
      describe(schema);
      return 0;
    }
    if (*show_default) {
      std::cout << default_scene_yaml();
      return 0;
    }
    if (*validate) {
      Config cfg = load(schema, validate_path, vsets);
      (void)cfg;
      std::cout << validate_path << ": valid\n";
      return 0;
    }
    if (!restart_file.empty()) sets.push_back("restart.file=" + restart_file);
    Config cfg = load(schema, config_path, sets);
    RunOptions opt;
    opt.out_dir = out_dir;
    opt.quiet = quiet;
    opt.progress = !quiet;
    opt.trace_balance = trace_balance;
    return run_scene(cfg, opt);
  } catch (const Error& e) {
    // Every rank holds the same state, so an input error is thrown on every rank: rank 0
    // prints it and aborts the job. The other ranks wait before aborting, so that their abort
    // cannot kill rank 0 before its message is out; they speak only if rank 0 did not
    // (an error of theirs alone).
    if (world.root()) {
      std::cerr << "floes: error: " << e.what() << "\n" << std::flush;
    } else if (world.parallel()) {
      std::this_thread::sleep_for(std::chrono::seconds(3));
      std::cerr << "floes: error (rank " << world.rank() << "): " << e.what() << "\n"
                << std::flush;
    }
    return fail(2);
  } catch (const std::exception& e) {
    std::cerr << "floes: internal error (rank " << world.rank() << "): " << e.what() << "\n"
              << std::flush;
    return fail(3);
  }
}
