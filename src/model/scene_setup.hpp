#pragma once
// Building a scene's initial elements from the config: fixed coast elements along the land
// mask, then the packing of mobile elements in the open ocean with their power-diagram areas.
#include <vector>

#include "core/domain.hpp"
#include "elements/element_store.hpp"
#include "elements/packing.hpp"
#include "grid/grid.hpp"

namespace floes {

class Schema;
class Config;

/// Keys packing.*, ice.thickness, ice.snow_depth and coast.*.
void declare_scene_config(Schema& schema);

struct SceneElements {
  std::size_t coast = 0;        // fixed coast elements (stored first)
  InitialElements initial;      // the packing's mobile elements and their shared edges
};

/// Fill `store` (empty on entry) with the scene's elements.
SceneElements build_scene_elements(const Config& config, const Grid& grid, const Domain& domain,
                                   ElementStore& store);

}  // namespace floes
