// The coupling examples' scene run with `floes run` semantics, without the coupling API: the
// same config validated against the driver's schema, a Model, run.duration /
// run.coupling_interval calls of Model::advance, and the same slab ocean and data winds
// (coupler/examples/slab_ocean.hpp) set into the import fields directly. Writes the same
// result file as floes_couple_cxx and floes_couple_f90, which must match it bit for bit.
//
//   floes_coupler_reference CONFIG.yaml RESULT.txt
#include <cmath>
#include <cstdio>
#include <exception>
#include <vector>

#include "core/config.hpp"
#include "driver/run_loop.hpp"
#include "model/model.hpp"
#include "slab_ocean.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s CONFIG.yaml RESULT.txt\n", argv[0]);
    return 2;
  }
  namespace ex = floes::examples;
  try {
    const floes::Schema schema = floes::build_schema();
    const floes::Config config = floes::Config::from_file(schema, argv[1]);
    floes::Model model(config);
    const floes::Grid& g = model.grid();
    std::vector<double> xc(g.nx()), yc(g.ny());
    for (int i = 0; i < g.nx(); ++i) xc[i] = g.xc(i);
    for (int j = 0; j < g.ny(); ++j) yc[j] = g.yc(j);
    std::vector<int> mask(g.mask().begin(), g.mask().end());
    const ex::SlabOceanParams params;
    ex::SlabOcean ocean = ex::make_slab_ocean(params, g.nx(), g.ny(), xc, yc, mask, g.cell_areas());

    const double dt = config.get_double("run.coupling_interval");
    const long nsteps = std::lround(config.get_double("run.duration") / dt);
    for (long step = 0; step < nsteps; ++step) {
      ex::set_winds(params, ocean, static_cast<double>(step) * dt);
      model.import_field("So_t") = ocean.sst;
      model.import_field("So_s") = ocean.sss;
      model.import_field("So_u") = ocean.u;
      model.import_field("So_v") = ocean.v;
      model.import_field("Sa_u") = ocean.sa_u;
      model.import_field("Sa_v") = ocean.sa_v;
      model.advance(dt);
      const ex::IceToOcean f{
          model.export_field("Si_ifrac").data(),   model.export_field("Fioi_melth").data(),
          model.export_field("Fioi_swpen").data(), model.export_field("Fioi_meltw").data(),
          model.export_field("Fioi_taux").data(),  model.export_field("Fioi_tauy").data()};
      ex::step_slab_ocean(params, ocean, f, dt);
    }

    std::FILE* out = std::fopen(argv[2], "w");
    if (!out) {
      std::fprintf(stderr, "floes_coupler_reference: cannot write %s\n", argv[2]);
      return 1;
    }
    for (const auto& name : ex::compared_exports()) {
      const auto& v = model.export_field(name);
      ex::write_bits(out, name.c_str(), v.data(), v.size());
    }
    ex::write_ocean(out, ocean);
    std::fclose(out);

    // The scene must exercise the coupling: ice moved by the winds and heat exchanged.
    double stress = 0;
    for (double t : model.export_field("Fioi_taux")) stress += std::fabs(t);
    std::printf(
        "floes_coupler_reference: %ld steps, %zu elements, sum |Fioi_taux| %.6g N m-2, "
        "heat from ice %.6g J, fresh water from ice %.6g kg\n",
        nsteps, model.elements().size(), stress, ocean.heat_from_ice, ocean.water_from_ice);
    if (!(stress > 0) || ocean.heat_from_ice == 0 || ocean.water_from_ice == 0) {
      std::fprintf(stderr,
                   "floes_coupler_reference: the scene exchanged no stress, heat or "
                   "water with the ocean; the comparison would be empty\n");
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "floes_coupler_reference: %s\n", e.what());
    return 1;
  }
  return 0;
}
