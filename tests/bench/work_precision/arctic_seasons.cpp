// arctic_seasons: the seasonal cycle and the slab-ocean heat budget of a scene (issue 8,
// docs/results/arctic_seasons.md), month by month through Model::advance. Not a test: a
// command (minutes to hours).
//
//   arctic_seasons CONFIG [--set key=value ...] [--days DAYS]
//
// Prints CSV to stdout, one row per calendar month (noleap months from run.start, which must
// be a 1st of a month for the rows to be calendar months):
//   year, month (1-12), days,
//   area_mean (m2: ice area of the mobile elements), extent_mean (m2: ocean cells with
//   siconc >= 0.15), volume_mean (m3), thickness_mean (volume_mean / area_mean, m),
//   area_end, volume_end, elements_end (mobile), created, removed,
//   heat terms of the slab mixed layer as month means per m2 of ocean (W m-2, positive into
//   the mixed layer): q_open (open-water surface), q_ice (from the ice: penetrating shortwave,
//   minus the ocean-to-ice flux, minus the lateral melt heat, removed elements), q_deep,
//   q_frazil (latent heat of frazil), q_storage (heat content change; closes the others),
//   f_ocn (ocean-to-ice heat flux at the base, W m-2 per m2 of ice), sw_pen (shortwave
//   through the ice to the ocean, W m-2 per m2 of ice), sst_excess (ocean-cell mean SST - T_f,
//   K), open_fraction (ocean-area mean of 1 - siconc),
//   mass terms of the month in km3 of ice (kg / rho_i / 1e9): growth_bottom, growth_water
//   (frazil), snow_ice, melt_top, melt_bottom, melt_lateral, removed_ice,
//   worst_step_budget (relative residual), substeps, cpu_s (process CPU time so far).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "driver/run_loop.hpp"
#include "model/model.hpp"

using namespace floes;

namespace {
constexpr int kDaysInMonth[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};

struct Month {
  double area = 0, extent = 0, volume = 0, open = 0, sst_excess = 0;      // sums over steps
  double q_open = 0, q_ice = 0, q_deep = 0, q_frazil = 0, q_storage = 0;  // J
  double f_ocn = 0, sw_pen = 0, ice_area_time = 0;                        // J, m2 s
  double g_bot = 0, g_wat = 0, snow_ice = 0, m_top = 0, m_bot = 0, m_lat = 0, removed_ice = 0;
  double worst = 0;
  std::size_t created = 0, removed = 0;
  int steps = 0;
};
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: arctic_seasons CONFIG [--set key=value ...] [--days DAYS]\n");
    return 2;
  }
  try {
    const Schema schema = build_schema();
    Config c = Config::from_file(schema, argv[1]);
    double days = -1;
    for (int i = 2; i + 1 < argc; i += 2) {
      const std::string a = argv[i];
      if (a == "--set")
        c.set_override(argv[i + 1]);
      else if (a == "--days")
        days = std::atof(argv[i + 1]);
      else
        throw Error("arctic_seasons: unknown option '" + a + "' (--set, --days)");
    }
    const double dt = c.get_double("run.coupling_interval");
    const double duration = days > 0 ? days * 86400.0 : c.get_double("run.duration");
    const std::string start = c.get_string("run.start");  // YYYY-MM-DD...
    int month = std::atoi(start.substr(5, 2).c_str()) - 1;
    int year = 1;
    Model m(c);
    const Grid& g = m.grid();
    const double rho_i = constants::kRhoIce;  // kg m-3
    double ocean_area = 0;
    for (std::size_t k = 0; k < g.size(); ++k)
      if (g.is_ocean(k)) ocean_area += g.cell_area(k);
    const double sal = c.get_double("thermo.ocean_salinity");
    const double t_f = 273.15 - 0.054 * sal;
    std::fprintf(stderr, "arctic_seasons: %s, %zu elements, ocean area %.4e m2, dt %g s\n", argv[1],
                 m.elements().size(), ocean_area, dt);
    std::printf(
        "year,month,days,area_mean,extent_mean,volume_mean,thickness_mean,area_end,volume_end,"
        "elements_end,created,removed,q_open,q_ice,q_deep,q_frazil,q_storage,f_ocn,sw_pen,"
        "sst_excess,open_fraction,growth_bottom,growth_water,snow_ice,melt_top,melt_bottom,"
        "melt_lateral,removed_ice,worst_step_budget,substeps,cpu_s\n");
    const long steps = std::lround(duration / dt);
    Month acc;
    double month_end = kDaysInMonth[month] * 86400.0, t = 0;
    double month_start = 0;
    const double km3 = 1.0 / (rho_i * 1e9);
    for (long k = 1; k <= steps; ++k) {
      m.advance(dt);
      t += dt;
      const ElementStore& e = m.elements();
      double area = 0, vol = 0;
      std::size_t mobile = 0;
      for (std::size_t i = 0; i < e.size(); ++i) {
        if (e.is_fixed(i)) continue;
        area += e.ice_area[i];
        vol += e.ice_volume[i];
        ++mobile;
      }
      const GridIceState& gi = m.grid_ice();
      double extent = 0, open = 0, sst_ex = 0;
      const std::vector<double>& sst = m.thermo().sst();
      for (std::size_t q = 0; q < g.size(); ++q) {
        if (!g.is_ocean(q)) continue;
        const double a = g.cell_area(q);
        const double conc = std::min(1.0, gi.ice_area[q] / a);
        if (conc >= 0.15) extent += a;
        open += (1.0 - conc) * a;
        sst_ex += (sst[q] - t_f) * a;
      }
      acc.area += area;
      acc.volume += vol;
      acc.extent += extent;
      acc.open += open / ocean_area;
      acc.sst_excess += sst_ex / ocean_area;
      if (m.thermo().enabled()) {
        const auto& h = m.thermo().heat_terms();
        acc.q_open += h.slab.heat_open_water;
        acc.q_ice += h.slab.heat_from_ice;
        acc.q_deep += h.slab.heat_deep;
        acc.q_frazil += h.slab.heat_frazil;
        acc.q_storage += h.slab.heat_content_change;
        acc.f_ocn += h.columns.heat_ocean_used;
        acc.sw_pen += h.columns.sw_penetrating;
        acc.ice_area_time += area * dt;
        const StepBudget& b = m.thermo().budget();
        acc.g_bot += b.terms.growth_bottom;
        acc.g_wat += b.terms.growth_water;
        acc.snow_ice += b.terms.snow_ice;
        acc.m_top += b.terms.melt_top;
        acc.m_bot += b.terms.melt_bottom;
        acc.m_lat += b.terms.melt_lateral;
        acc.removed_ice += b.terms.removed_ice;
        acc.worst = std::max(acc.worst, b.relative_error());
        acc.created += b.created;
        acc.removed += b.removed_count;
      }
      ++acc.steps;
      if (t >= month_end - 1e-6 || k == steps) {
        const double n = acc.steps, span = (t - month_start);
        const double w = 1.0 / (ocean_area * span);
        const double ia = acc.ice_area_time > 0 ? 1.0 / acc.ice_area_time : 0.0;
        std::printf(
            "%d,%d,%.3f,%.6e,%.6e,%.6e,%.4f,%.6e,%.6e,%zu,%zu,%zu,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,"
            "%.3f,%.5f,%.5f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.2e,%lld,%.1f\n",
            year, month + 1, span / 86400.0, acc.area / n, acc.extent / n, acc.volume / n,
            acc.area > 0 ? acc.volume / acc.area : 0.0, area, vol, mobile, acc.created, acc.removed,
            acc.q_open * w, acc.q_ice * w, acc.q_deep * w, acc.q_frazil * w, acc.q_storage * w,
            acc.f_ocn * ia, acc.sw_pen * ia, acc.sst_excess / n, acc.open / n, acc.g_bot * km3,
            acc.g_wat * km3, acc.snow_ice * km3, acc.m_top * km3, acc.m_bot * km3, acc.m_lat * km3,
            acc.removed_ice * km3, acc.worst, static_cast<long long>(m.stats().substeps),
            static_cast<double>(std::clock()) / CLOCKS_PER_SEC);
        std::fflush(stdout);
        acc = Month{};
        month_start = t;
        month = (month + 1) % 12;
        if (month == 0) ++year;
        month_end = t + kDaysInMonth[month] * 86400.0;
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "arctic_seasons: %s\n", e.what());
    return 1;
  }
  return 0;
}
