#include "driver/run_loop.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "core/calendar.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "driver/data_models.hpp"
#include "driver/default_scene.hpp"
#include "driver/output.hpp"
#include "driver/restart_schedule.hpp"
#include "model/model.hpp"

namespace floes {

Schema build_schema() {
  Schema s;
  s.add_string("run.name", "floes scene", "title of the scene, written to the output files");
  s.add_double("run.duration", 5 * 86400.0, "s", 0.0, {}, "simulated time, e.g. '5 day'");
  s.add_double("run.coupling_interval", 3600.0, "s", 1e-9, {},
               "coupling interval: the thermodynamic step; dynamics sub-steps inside it");
  Model::declare_config(s);
  DataModels::declare_config(s);
  declare_output_config(s);
  declare_restart_config(s);
  return s;
}

const std::string& default_scene_yaml() {
  static const std::string text = kDefaultSceneYaml;
  return text;
}

namespace {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--:--";
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

// --trace-balance: one line per balance check of the coupling step just run.
void print_balance_checks(const std::vector<BalanceCheck>& checks, long step) {
  for (const BalanceCheck& c : checks) {
    std::string busy;
    for (const double b : c.busy) {
      char v[32];
      std::snprintf(v, sizeof v, "%s%.3g", busy.empty() ? "" : " ", b);
      busy += v;
    }
    const BalanceVerdict& v = c.verdict;
    // The words name the rule's own thresholds (parallel/decomposition.hpp): a lead is priced
    // only above kLeadFraction, and once every rank was busy kMinBusySeconds in the span.
    char what[96];
    if (c.rebalanced)
      std::snprintf(what, sizeof what, "rebalance");
    else if (v.leader < 0)
      std::snprintf(what, sizeof what, "balanced (lead under %g %%)", 100.0 * kLeadFraction);
    else if (c.substeps_left == 0)
      std::snprintf(what, sizeof what, "kept (the coupling step ends here)");
    else if (!(v.loss > 0))
      std::snprintf(what, sizeof what, "kept (a rank was busy under %g s in the span)",
                    kMinBusySeconds);
    else
      std::snprintf(what, sizeof what, "kept (the loss does not pay for a reopening)");
    std::printf(
        "floes: balance check, step %ld, sub-step %lld of the window (%d left): busy %s s over "
        "%lld sub-steps; rank %d %+.1f %%, loss %.3g s against a reopening of %.3g s: %s\n",
        step, static_cast<long long>(c.substep), c.substeps_left, busy.c_str(),
        static_cast<long long>(c.span), v.slowest, 100.0 * v.lead, v.loss, c.reopen, what);
  }
}

}  // namespace

int run_scene(const Config& cfg, const RunOptions& opt) {
  using Clock = std::chrono::steady_clock;
  const Calendar calendar = parse_calendar(cfg.get_string("run.calendar"));
  DateTime start;
  try {
    start = parse_datetime(cfg.get_string("run.start"));
  } catch (const Error& e) {
    cfg.fail("run.start", e.what());
  }
  const double duration = cfg.get_double("run.duration");
  const double dt = cfg.get_double("run.coupling_interval");
  const double nsteps_real = duration / dt;
  const long nsteps = std::lround(nsteps_real);
  if (std::fabs(nsteps_real - nsteps) > 1e-9 * std::max(1.0, nsteps_real)) {
    cfg.fail("run.duration", "must be a whole number of run.coupling_interval (" +
                                 std::to_string(dt) + " s)");
  }
  const std::string out_dir = opt.out_dir.empty() ? cfg.get_string("io.output_dir") : opt.out_dir;

  const auto t_setup = Clock::now();
  Model model(cfg, Comm::world());  // serial unless started under mpirun
  const bool root = model.comm().root();
  DataModels data(cfg, model.grid(), start, calendar);  // the driver's data atmosphere/ocean
  std::filesystem::create_directories(out_dir);
  OutputSchedule output(cfg, model, out_dir, start, calendar);
  // One writer: on several ranks the state is the same everywhere and rank 0 writes the
  // restart files; the other ranks read a restart file (restart.file) but write none.
  Config restart_cfg = cfg;
  if (!root) {
    restart_cfg.set_override("restart.at_end=false");
    restart_cfg.set_override("restart.interval=0");
  }
  RestartSchedule restart(restart_cfg, out_dir, start, calendar);
  restart.begin(model, {[&](StateBundle& b) { output.save_state(b); },
                        [&](const StateBundle& b) { output.restore_state(b); }});
  const long first_step = restart.first_step(model, dt, nsteps);
  output.begin(model);

  const bool tty = root && opt.progress && isatty(STDERR_FILENO);
  // The ranks finish their set-up at different times: start the clock when all have, so the
  // wall time is the run's (the set-up time printed is rank 0's).
  model.comm().barrier();
  // The stage times and the ranks' spread printed at the end describe the run, as the wall
  // time does: the set-up's remap (0.2-0.4 s at P1 1M) no longer counts in them. (No window
  // is open between coupling steps, so the decomposition's busy times start afresh too.)
  model.reset_stage_times();
  if (opt.trace_balance) {
    if (model.decomposed())
      model.set_record_balance_checks(true);
    else if (root)
      std::fprintf(stderr,
                   "floes: --trace-balance: this run has no balance checks (the dynamics is "
                   "decomposed only on several MPI ranks, with parallel.dynamics = decomposed, "
                   "a hooke or hopkins contact model and no walls)\n");
  }
  const auto t0 = Clock::now();
  auto last_print = t0;
  for (long step = first_step; step < nsteps; ++step) {
    if (data.active()) data.set_imports(model, model.time() + 0.5 * dt);  // mid-step values
    model.advance(dt);
    if (root) print_balance_checks(model.balance_checks(), step + 1);
    model.clear_balance_checks();
    output.after_step(model, dt);
    restart.after_step(model, model.time());
    const auto now = Clock::now();
    if (tty && (now - last_print > std::chrono::milliseconds(250) || step + 1 == nsteps)) {
      last_print = now;
      const double wall = std::chrono::duration<double>(now - t0).count();
      const double done = static_cast<double>(step + 1) / nsteps;
      const double sypd = model.time() / seconds_per_year(calendar) / (wall / 86400.0);
      std::fprintf(stderr, "\r%s  %5.1f %%  %8.2f SYPD  ETA %s   ",
                   format_datetime(add_seconds(start, model.time(), calendar)).c_str(),
                   100.0 * done, sypd, format_duration(wall / done - wall).c_str());
    }
  }
  if (tty) std::fprintf(stderr, "\n");
  restart.finish(model);
  output.finish(model, !restart.wrote_at_end());
  const auto t1 = Clock::now();
  const double wall = std::chrono::duration<double>(t1 - t0).count();
  // The ranks' spread of the dynamics stages (collective: every rank takes part): a wide
  // spread of forces is load imbalance, halo time is messages plus waits for slower ranks.
  std::string spread;
  if (model.comm().parallel()) {
    const StageTimes& tm = model.stage_times();
    const std::vector<double> t = model.comm().allgatherv(
        std::vector<double>{tm.forces, tm.integrate, tm.halo, tm.neighbors});
    // The least and the most of stage k over the ranks, with the rank that took each: a core
    // that is slower than the others shows as the same rank leading in every run.
    auto mm = [&t](std::size_t k) {
      std::size_t lo = k, hi = k;
      for (std::size_t q = k; q < t.size(); q += 4) {
        if (t[q] < t[lo]) lo = q;
        if (t[q] > t[hi]) hi = q;
      }
      char b[96];
      std::snprintf(b, sizeof b, "%.2f s (rank %zu) - %.2f s (rank %zu)", t[lo], lo / 4, t[hi],
                    hi / 4);
      return std::string(b);
    };
    char buf[480];
    std::snprintf(buf, sizeof buf,
                  "floes: per rank (least - most): forces %s, integrate %s (halo messages and "
                  "waits %s), neighbors %s\n",
                  mm(0).c_str(), mm(1).c_str(), mm(2).c_str(), mm(3).c_str());
    spread = buf;
  }
  if (!opt.quiet && root) {
    const ModelStats& st = model.stats();
    const double sypd = wall > 0 ? model.time() / seconds_per_year(calendar) / (wall / 86400.0) : 0;
    std::printf("floes: %s: %ld coupling steps, %lld sub-steps, %zu elements at the end\n",
                cfg.get_string("run.name").c_str(), nsteps,
                static_cast<long long>(st.substeps), model.elements().size());
    if (st.elements_created + st.elements_removed > 0) {
      std::printf("floes: %lld elements created, %lld removed by thermodynamics\n",
                  static_cast<long long>(st.elements_created),
                  static_cast<long long>(st.elements_removed));
    }
    if (model.comm().parallel()) {
      if (model.decomposed()) {
        std::printf(
            "floes: %d MPI ranks (decomposed dynamics: owned elements and ghosts between "
            "rebuilds), %lld owner changes at %lld neighbor rebuilds and %lld rebalances; "
            "%lld windows opened, %lld of them planned afresh\n",
            model.comm().size(), static_cast<long long>(st.owner_changes),
            static_cast<long long>(st.neighbor_builds), static_cast<long long>(st.rebalances),
            static_cast<long long>(st.window_opens), static_cast<long long>(st.window_plans));
      } else if (model.split_kicks()) {
        std::printf("floes: %d MPI ranks (replicated state, implicit half kicks in blocks), %lld "
                    "owner changes at %lld neighbor rebuilds\n",
                    model.comm().size(), static_cast<long long>(st.owner_changes),
                    static_cast<long long>(st.neighbor_builds));
      } else {
        std::printf("floes: %d MPI ranks (replicated state; explicit kicks: every rank runs the "
                    "whole sub-step)\n",
                    model.comm().size());
      }
    }
    std::printf("floes: wall time %.2f s (set-up %.2f s), %.3g SYPD, %.3g element-steps/s\n", wall,
                std::chrono::duration<double>(t0 - t_setup).count(), sypd,
                wall > 0 ? st.element_substeps / wall : 0.0);
    const StageTimes& tm = model.stage_times();
    const double tt = tm.total();
    if (tt > 0) {
      auto pc = [tt](double v) { return 100.0 * v / tt; };
      std::printf("floes: model time %.2f s: import %.1f %%, forcing %.1f %%, thermodynamics %.1f %%, "
                  "neighbors %.1f %%, forces %.1f %%, integrate %.1f %%, remap %.1f %%, "
                  "export %.1f %%\n",
                  tt, pc(tm.import), pc(tm.forcing), pc(tm.thermo), pc(tm.neighbors),
                  pc(tm.forces), pc(tm.integrate), pc(tm.remap), pc(tm.export_));
    }
    if (!spread.empty()) std::printf("%s", spread.c_str());
    for (const auto& f : output.files()) std::printf("floes: wrote %s\n", f.c_str());
    for (const auto& f : restart.files()) std::printf("floes: wrote %s\n", f.c_str());
  }
  return 0;
}

}  // namespace floes
