#pragma once
// Gridded SIMIP fields of one coupling step, from the elements and the remap weights
// (PHYSICS §7, §9), ready for the history writer (io/history_writer.hpp).
#include <map>
#include <string>
#include <vector>

#include "elements/element_store.hpp"
#include "grid/grid.hpp"
#include "grid/gridded_fields.hpp"
#include "remap/remap.hpp"

namespace floes {

/// Optional per-element inputs; an empty vector means "not available" and the matching SIMIP
/// field is left out.
struct SimipElementInputs {
  std::vector<double> tau_air_x, tau_air_y;      // N m-2: stress of the atmosphere on the ice top
  std::vector<double> tau_ocean_x, tau_ocean_y;  // N m-2: stress of the ocean on the ice base
  std::vector<double> compressive_strength;      // N m-1
  /// Mass budget terms, SIMIP name -> per-element rate in kg s-1 over the step (growth > 0,
  /// melt < 0, as SIMIP): sidmassgrowthbot, sidmassgrowthwat, sidmassmelttop,
  /// sidmassmeltbot, sidmasslat, sidmasssi. Gridded as sum_e w_ec q_e / area_c (kg m-2 s-1).
  std::map<std::string, std::vector<double>> mass_rates;
};

/// Fields written (units as in the file; NaN on land, and NaN for over-ice fields where a
/// cell holds no ice):
///   siconc    = 100 min(a_c / area_c, 1)                         %
///   sivol     = V_c / area_c                                     m
///   simass    = rho_ice V_c / area_c                             kg m-2 (ice only, no snow)
///   sithick   = V_c / a_c                                        m (over ice)
///   sisnthick = V_snow,c / a_c                                   m (over ice)
///   siu, siv  = (sum w m v) / (sum w m)                          m s-1 (over ice)
///   sispeed   = sqrt(siu^2 + siv^2)                              m s-1 (over ice)
///   sidivvel  = velocity_divergence(siu, siv)                    s-1 (over ice)
///   sitemptop = sum_e w_ec A_e T_s,e / a_c                        K (over ice)
///   sistrxdtop, sistrydtop, sistrxubot, sistryubot, sicompstren: the ice-area-weighted cell
///             mean sum_e w_ec A_e q_e / a_c of the element inputs (over ice)
///   sidmass*  = sum_e w_ec q_e / area_c                            kg m-2 s-1
/// and the scalars floes_element_area (m2, ice area of the mapped elements) and
/// floes_clipped_area (m2, the area removed by the cap at 100 %), so that
/// sum_c siconc/100 area_c = floes_element_area - floes_clipped_area.
/// `ice`, when given, is remap_ice_state(grid, store, weights) already computed (the model's).
GriddedFields compute_simip_fields(const Grid& grid, const ElementStore& store,
                                   const RemapWeights& weights, double time, double dt,
                                   const SimipElementInputs* inputs = nullptr,
                                   const GridIceState* ice = nullptr);

/// Divergence du/dx + dv/dy (s-1) of a cell-centred velocity by centred differences:
///   du/dx ~ (u[i+1] - u[i-1]) / (xc[i+1] - xc[i-1])
/// where a neighbour is ocean with a defined (finite) velocity. A land neighbour counts as
/// velocity 0 at its centre (the coast is at rest). A neighbour that is ocean without ice
/// (NaN) or beyond the grid edge is replaced by the cell itself (one-sided difference); with
/// neither neighbour usable the term is 0. NaN where the cell's own velocity is NaN or on land.
std::vector<double> velocity_divergence(const Grid& grid, const std::vector<double>& u,
                                        const std::vector<double>& v);

}  // namespace floes
