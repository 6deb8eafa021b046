// arctic_fields: the grid fields of one arctic_basin run, for the analysis of its grid
// error (docs/results/wp_README.md, arctic_basin; scripts/wp_arctic_analysis.py). Not a
// test: a command.
//
//   arctic_fields CONFIG --radius R [--days 4] [--set key=value ...] > run.txt
//
// Runs CONFIG through the Model with element radius R (m; coast elements of R/2 and new
// elements of min(R, 0.36 dx), the rules of wp_bench arctic_basin) and writes, for the
// ocean cells of the grid, text records of one line each:
//   cells N                 then N lines "i j area_m2" (the ocean cells, in grid order)
//   inst DAY conc... / area... / vol...   siconc (1, capped at 1), ice area per cell area
//                           (1, not capped) and ice volume per cell area (m) at the end of
//                           each day (DAY 0: the initial state after the set-up remap)
//   mean DAY conc... / vol...   the same, averaged over the day's coupling steps
//   cost wall_s cpu_s substeps elements
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/error.hpp"
#include "driver/run_loop.hpp"
#include "model/model.hpp"

using namespace floes;

namespace {
void write(const char* kind, int day, const char* what, const std::vector<double>& v) {
  std::printf("%s %d %s", kind, day, what);
  for (double x : v) std::printf(" %.9g", x);
  std::printf("\n");
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: arctic_fields CONFIG --radius R [--days 4] [--set key=value ...]\n");
    return 2;
  }
  try {
    const Schema schema = build_schema();
    Config c = Config::from_file(schema, argv[1]);
    double days = 4, r = -1;
    for (int i = 2; i + 1 < argc; i += 2) {
      const std::string a = argv[i];
      if (a == "--set")
        c.set_override(argv[i + 1]);
      else if (a == "--days")
        days = std::atof(argv[i + 1]);
      else if (a == "--radius")
        r = std::atof(argv[i + 1]);
      else
        throw Error("arctic_fields: unknown option '" + a + "' (--radius, --days, --set)");
    }
    if (r > 0) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "packing.radius=%.17g", r);
      c.set_override(buf);
      std::snprintf(buf, sizeof buf, "coast.radius=%.17g", 0.5 * r);
      c.set_override(buf);
      std::snprintf(buf, sizeof buf, "thermo.new_element_radius=%.17g",
                    std::min(r, 0.36 * c.get_double("grid.dx")));
      c.set_override(buf);
    }
    const double dt = c.get_double("run.coupling_interval");
    Model m(c);
    const Grid& g = m.grid();
    std::vector<std::size_t> cells;
    for (std::size_t k = 0; k < g.size(); ++k)
      if (g.is_ocean(k)) cells.push_back(k);
    std::printf("cells %zu\n", cells.size());
    for (std::size_t k : cells)
      std::printf("%zu %zu %.9g\n", k % g.nx(), k / g.nx(), g.cell_area(k));
    const std::size_t nc = cells.size();
    auto fields = [&](std::vector<double>& conc, std::vector<double>& area,
                      std::vector<double>& vol) {
      const GridIceState& gi = m.grid_ice();
      conc.resize(nc);
      area.resize(nc);
      vol.resize(nc);
      for (std::size_t q = 0; q < nc; ++q) {
        conc[q] = gi.concentration[cells[q]];
        area[q] = gi.ice_area[cells[q]] / g.cell_area(cells[q]);
        vol[q] = gi.ice_volume[cells[q]] / g.cell_area(cells[q]);
      }
    };
    std::vector<double> conc, area, vol;
    fields(conc, area, vol);
    write("inst", 0, "conc", conc);
    write("inst", 0, "area", area);
    write("inst", 0, "vol", vol);
    const long per_day = std::lround(86400.0 / dt);
    const std::clock_t c0 = std::clock();
    const auto t0 = std::chrono::steady_clock::now();
    for (int d = 1; d <= static_cast<int>(std::lround(days)); ++d) {
      std::vector<double> mc(nc, 0.0), ma(nc, 0.0), mv(nc, 0.0);
      for (long k = 0; k < per_day; ++k) {
        m.advance(dt);
        fields(conc, area, vol);
        for (std::size_t q = 0; q < nc; ++q) {
          mc[q] += conc[q] / per_day;
          ma[q] += area[q] / per_day;
          mv[q] += vol[q] / per_day;
        }
      }
      write("inst", d, "conc", conc);
      write("inst", d, "area", area);
      write("inst", d, "vol", vol);
      write("mean", d, "conc", mc);
      write("mean", d, "area", ma);
      write("mean", d, "vol", mv);
      std::fflush(stdout);
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("cost %.3f %.3f %lld %zu\n", wall,
                static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC,
                static_cast<long long>(m.stats().substeps), m.elements().size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "arctic_fields: %s\n", e.what());
    return 1;
  }
  return 0;
}
