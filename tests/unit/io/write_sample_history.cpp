// Writes a small but complete history file and element snapshot file through the real path
// (grid -> remap weights -> SIMIP fields -> HistoryWriter) for the script checks
// (check_output.py, ncdump -h, cdo sinfo). Usage: write_sample_history OUTPUT_DIR
#include <cmath>
#include <cstdio>
#include <exception>

#include "core/constants.hpp"
#include "io/history_writer.hpp"
#include "remap/coast_elements.hpp"
#include "remap/remap.hpp"
#include "remap/simip_fields.hpp"

using namespace floes;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT_DIR\n", argv[0]);
    return 2;
  }
  try {
    // 40 x 36 cells of 25 km, north polar stereographic, pole 500 km off the grid's corner.
    ProjectionParams proj;
    proj.kind = Projection::NorthPolarStereographic;
    Grid grid = Grid::uniform(40, 36, 0.0, 0.0, 25e3, 25e3, proj);
    BasinIslandParams b;
    b.centre_x = 500e3;
    b.centre_y = 450e3;
    b.basin_radius = 430e3;
    b.island_x = 560e3;
    b.island_y = 420e3;
    b.island_radius = 90e3;
    grid.set_mask(make_basin_island_mask(grid, b));

    ElementStore st;
    for (const auto& e : make_coast_elements(grid, 6e3, 1)) st.add(e);
    const double r = 9e3, spacing = 18e3;
    for (double y = r; y < 900e3; y += spacing)
      for (double x = r; x < 1000e3; x += spacing) {
        const int i = grid.find_i(x), j = grid.find_j(y);
        if (i < 0 || j < 0 || i >= grid.nx() || j >= grid.ny() || !grid.is_ocean(i, j)) continue;
        if (std::hypot(x - b.centre_x, y - b.centre_y) > 380e3) continue;  // open water ring
        ElementInit e;
        e.x = x;
        e.y = y;
        e.radius = r;
        e.ice_area = spacing * spacing;  // packed: a square lattice cell each
        e.ice_volume = e.ice_area * (1.0 + 0.5 * std::sin(x / 1e5));
        e.snow_volume = 0.1 * e.ice_volume;
        // Solid-body gyre: u = -omega (y - yc), v = omega (x - xc).
        const double omega = 2e-7;  // s-1
        e.vx = -omega * (y - b.centre_y);
        e.vy = omega * (x - b.centre_x);
        st.add(e);
      }

    HistoryParams hp;
    hp.output_dir = argv[1];
    hp.prefix = "floes_history";
    hp.interval = 86400.0;
    hp.meta.title = "floes sample history (io test)";
    hp.meta.config_text = "grid:\n  nx: 40\n  ny: 36\n  dx: 25 km\n";
    hp.meta.reference_date = parse_datetime("2001-03-01");
    hp.meta.calendar = Calendar::NoLeap;
    HistoryWriter writer(grid, hp);
    ElementSnapshotParams ep;
    ep.path = std::string(argv[1]) + "/floes_elements.nc";
    ep.interval = 86400.0;
    ep.meta = hp.meta;
    ElementSnapshotWriter elements(ep);

    const double dt = 6 * 3600.0;
    double element_area = 0.0;
    for (int k = 1; k <= 12; ++k) {  // 3 days
      const double t = k * dt;
      // Thermodynamic-like growth so that time means differ from snapshots.
      for (std::size_t e = 0; e < st.size(); ++e)
        if (!st.is_fixed(e)) st.ice_volume[e] *= 1.0 + 1e-3;
      st.update_mass();
      RemapWeights w;
      w.build(grid, st);
      SimipElementInputs s;
      s.tau_air_x.assign(st.size(), 0.1);
      s.tau_air_y.assign(st.size(), -0.05);
      s.tau_ocean_x.assign(st.size(), -0.08);
      s.tau_ocean_y.assign(st.size(), 0.04);
      s.compressive_strength.assign(st.size(), 2.75e4);
      s.mass_rates["sidmassgrowthbot"].assign(st.size(), 0.0);
      for (std::size_t e = 0; e < st.size(); ++e)  // the volume growth above, as a mass rate
        if (!st.is_fixed(e))
          s.mass_rates["sidmassgrowthbot"][e] = 917.0 * st.ice_volume[e] * 1e-3 / 1.001 / dt;
      GriddedFields f = compute_simip_fields(grid, st, w, t, dt, &s);
      element_area = f.scalars["floes_element_area"];
      writer.add_step(f);
      elements.maybe_write(t - dt, st, nullptr);
    }
    writer.finalize();
    elements.finalize();
    std::printf("element_ice_area_m2 %.17g\n", element_area);
    for (const auto& p : writer.files_written()) std::printf("wrote %s\n", p.c_str());
    std::printf("wrote %s\n", elements.path().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
