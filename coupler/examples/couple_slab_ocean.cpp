// Coupling example in C++: a host with a slab mixed-layer ocean and data winds drives floes
// through floes::Bmi, one coupling interval per update (docs/user-guide-coupling.md).
//
//   floes_couple_cxx CONFIG.yaml [RESULT.txt]
//
// Each interval: the host hands floes the ocean state (So_t, So_s, So_u, So_v) and the data
// winds (Sa_u, Sa_v) at the interval's start, floes advances, and the host steps its ocean
// with the fluxes floes returns (Fioi_melth, Fioi_swpen, Fioi_meltw, Fioi_taux, Fioi_tauy,
// per unit ice area, weighted by Si_ifrac). RESULT gets the final exports and ocean state as
// exact bit patterns; couple_slab_ocean.f90 writes the same file from Fortran.
#include <cmath>
#include <cstdio>
#include <exception>
#include <vector>

#include "floes/bmi.hpp"
#include "slab_ocean.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s CONFIG.yaml [RESULT.txt]\n", argv[0]);
    return 2;
  }
  namespace ex = floes::examples;
  try {
    floes::Bmi ice;
    ice.initialize(argv[1]);

    // The grid: cell centres, areas and land mask (grid 0 holds every variable).
    int shape[2];
    ice.get_grid_shape(0, shape);
    const int ny = shape[0], nx = shape[1];
    std::vector<double> xc(nx), yc(ny), area(static_cast<std::size_t>(nx) * ny);
    std::vector<int> mask(area.size());
    ice.get_grid_x(0, xc.data());
    ice.get_grid_y(0, yc.data());
    ice.get_grid_cell_area(0, area.data());
    ice.get_grid_mask(0, mask.data());

    const ex::SlabOceanParams params;
    ex::SlabOcean ocean = ex::make_slab_ocean(params, nx, ny, xc, yc, mask, area);

    // floes' exports are read through pointers into its own storage (refreshed by update).
    const double* ifrac = ice.get_value_ptr("Si_ifrac");
    const ex::IceToOcean fluxes{ifrac,
                                ice.get_value_ptr("Fioi_melth"),
                                ice.get_value_ptr("Fioi_swpen"),
                                ice.get_value_ptr("Fioi_meltw"),
                                ice.get_value_ptr("Fioi_taux"),
                                ice.get_value_ptr("Fioi_tauy")};

    const double dt = ice.get_time_step();
    const long nsteps = std::lround((ice.get_end_time() - ice.get_start_time()) / dt);
    for (long step = 0; step < nsteps; ++step) {
      ex::set_winds(params, ocean, ice.get_current_time());
      ice.set_value("So_t", ocean.sst.data());
      ice.set_value("So_s", ocean.sss.data());
      ice.set_value("So_u", ocean.u.data());
      ice.set_value("So_v", ocean.v.data());
      ice.set_value("Sa_u", ocean.sa_u.data());
      ice.set_value("Sa_v", ocean.sa_v.data());
      ice.update();
      ex::step_slab_ocean(params, ocean, fluxes, dt);
    }

    double ice_area = 0;
    for (std::size_t c = 0; c < area.size(); ++c) ice_area += ifrac[c] * area[c];
    std::printf(
        "floes_couple_cxx: %ld coupling steps of %g s to t = %g s; ice area %.6g km2, "
        "heat from ice %.6g J, fresh water from ice %.6g kg\n",
        nsteps, dt, ice.get_current_time(), ice_area * 1e-6, ocean.heat_from_ice,
        ocean.water_from_ice);

    if (argc > 2) {
      std::FILE* out = std::fopen(argv[2], "w");
      if (!out) {
        std::fprintf(stderr, "floes_couple_cxx: cannot write %s\n", argv[2]);
        return 1;
      }
      std::vector<double> v(area.size());
      for (const auto& name : ex::compared_exports()) {
        ice.get_value(name, v.data());
        ex::write_bits(out, name.c_str(), v.data(), v.size());
      }
      ex::write_ocean(out, ocean);
      std::fclose(out);
    }
    ice.finalize();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "floes_couple_cxx: %s\n", e.what());
    return 1;
  }
  return 0;
}
