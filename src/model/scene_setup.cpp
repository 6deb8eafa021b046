#include "model/scene_setup.hpp"

#include "core/config.hpp"
#include "core/error.hpp"
#include "remap/coast_elements.hpp"

namespace floes {

void declare_scene_config(Schema& s) {
  declare_packing_config(s);
  s.add_bool("coast.enabled", true,
             "fixed coast elements along the land mask (when the grid has land)");
  s.add_double("coast.radius", 0.0, "m", 0.0, {},
               "radius of coast elements; 0: half the grid spacing");
  s.add_int("coast.layers", 2, 1, 10, "layers of land cells next to the ocean that get elements");
  s.add_double("coast.thickness", 10.0, "m", 0.0, {},
               "nominal thickness of coast elements (mass only; they never move)");
}

SceneElements build_scene_elements(const Config& cfg, const Grid& grid, const Domain& domain,
                                   ElementStore& store) {
  SceneElements out;
  const std::vector<Rect> land = land_rects_from_mask(grid.x_edges(), grid.y_edges(), grid.mask());
  if (cfg.get_bool("coast.enabled") && !land.empty()) {
    double r = cfg.get_double("coast.radius");
    if (r <= 0) r = 0.5 * std::min(grid.dx(0), grid.dy(0));
    const double h = cfg.get_double("coast.thickness");
    for (ElementInit e : make_coast_elements(grid, r, static_cast<int>(cfg.get_int("coast.layers")))) {
      e.kind = ElementKind::Fixed;
      if (e.ice_area <= 0) e.ice_area = 3.14159265358979323846 * e.radius * e.radius;
      e.ice_volume = h * e.ice_area;
      store.add(e);
      ++out.coast;
    }
  }
  out.initial = build_initial_elements(cfg, domain, land, store);
  return out;
}

}  // namespace floes
