#pragma once
// The Thermodynamics stage of a coupling step (ARCHITECTURE step 3): column physics of every
// element, lateral melt, removal of vanished elements, the open-water mixed layer with
// frazil, and new elements from frazil; with the ice+snow mass budget closed to round-off.
// Owned and called by Model::advance; the physics lives in src/thermo.
#include <iterator>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/calendar.hpp"
#include "elements/element_store.hpp"
#include "grid/grid.hpp"
#include "remap/remap.hpp"
#include "thermo/budget.hpp"
#include "thermo/semtner_fletcher.hpp"
#include "thermo/thermodynamics.hpp"

namespace floes {

class Schema;
class Config;

/// The ice and snow mass budget of one coupling step (PHYSICS §6, VERIFICATION T3): the
/// named terms (thermo::MassBudget, SIMIP names) and the store's mass before and after, kg.
/// The store is the ice and snow of mobile elements plus the frazil waiting in the cells.
struct StepBudget {
  thermo::MassBudget terms;
  double mass_before = 0, mass_after = 0;
  std::size_t created = 0;        // new elements from frazil
  std::size_t removed_count = 0;  // elements removed (below thermo.a_min or melted away)
  double accreted_volume = 0;     // m3 of frazil consolidated onto existing elements
  /// |Δmass − (sources − sinks)| / mass_before (0 for an empty ocean).
  double relative_error() const;
};

struct ThermoInputs {
  double time = 0;                                 // s since run.start, start of the step
  double dt = 0;                                   // s
  const std::vector<double>* tau_air_x = nullptr;  // per element, N m-2 (wind speed)
  const std::vector<double>* tau_air_y = nullptr;
  const std::vector<double>* tau_ocean_x = nullptr;  // per element, N m-2 (u*)
  const std::vector<double>* tau_ocean_y = nullptr;
  // Coupled imports on the grid (nullptr when forcing.source = analytic).
  const std::vector<std::vector<double>>* imports = nullptr;
};

class ThermoStage {
 public:
  static void declare_config(Schema& schema);
  ThermoStage(const Config& config, const Grid& grid, bool coupled);
  ~ThermoStage();

  /// False for thermo.model = none (the stage then costs nothing).
  bool enabled() const { return enabled_; }

  /// Run the stage over one coupling step. `weights` and `ice` are the remap of the current
  /// element positions. Returns true when elements were added or removed.
  bool step(const ThermoInputs& in, const RemapWeights& weights, const GridIceState& ice,
            ElementStore& elements);

  const StepBudget& budget() const { return budget_; }
  /// Mixed-layer temperature per cell (K) of the slab ocean or the fixed/imported SST.
  const std::vector<double>& sst() const { return sst_; }
  const std::vector<double>& frazil_volume() const { return frazil_; }

  /// Heat terms of the last step (J, summed over cells or elements), for heat-budget
  /// diagnostics of the slab ocean (docs/results/arctic_seasons.md): the slab totals (zeros
  /// unless thermo.ocean = slab), the column sums of the ice and the lateral melt bookings.
  struct HeatTerms {
    thermo::SlabOceanTotals slab;
    thermo::ColumnBudget columns;
    thermo::LateralMeltBooking lateral;
  };
  const HeatTerms& heat_terms() const { return heat_; }

  /// What the ice gave the ocean and the atmosphere over the last step (J or kg), for the
  /// Export stage: per element (extensive, in the store's current order: the Model permutes
  /// them with the elements) and, for elements removed in the step, per cell. Quantities,
  /// in kExportTotalNames order: melth (heat, without the penetrating shortwave), swpen,
  /// meltw, salt, lat, sen, lwup, swnet (J; evap in kg), and albedo_area (α A, m2).
  static constexpr const char* kExportTotalNames[] = {
      "melth", "swpen", "meltw", "salt", "lat", "sen", "lwup", "swnet", "evap", "albedo_area"};
  static constexpr std::size_t kExportTotals = std::size(kExportTotalNames);
  struct ExportTotals {
    std::vector<std::vector<double>> element;  // [k][element]
    std::vector<std::vector<double>> removed;  // [k][cell]
  };
  const ExportTotals& export_totals() const { return totals_; }
  /// Reorder the per-element totals with the elements (new k = old perm[k]).
  void permute_elements(const std::vector<std::size_t>& perm);

  /// The state a later step depends on (slab SST and frazil per cell) and the last step's
  /// export totals (read by the Export stage), for an exact restart.
  struct State {
    std::vector<double> sst, frazil;
    StepBudget budget;
    ExportTotals totals;
  };
  State state() const { return {sst_, frazil_, budget_, totals_}; }
  void restore(State s) {
    sst_ = std::move(s.sst);
    frazil_ = std::move(s.frazil);
    budget_ = s.budget;
    totals_ = std::move(s.totals);
  }
  /// The choices that fix the state's layout ("model/atmosphere/ocean"), for restart checks.
  std::string layout() const {
    return (kernel_ ? kernel_->name() : std::string("none")) + "/" + atmosphere_ + "/" + ocean_;
  }

 private:
  void element_forcing(const ThermoInputs& in, const RemapWeights& w, const ElementStore& e);
  void atmosphere_on_cells(const ThermoInputs& in, std::vector<thermo::OpenWaterForcing>& f) const;
  bool create_from_frazil(ElementStore& e, std::vector<char>& placed);
  bool accrete_frazil(ElementStore& e, const std::vector<double>& open,
                      const std::vector<char>& placed);
  void book_cell_totals(const RemapWeights& w, const ElementStore& e,
                        const std::vector<thermo::ColumnBudget>& per,
                        const std::vector<thermo::LateralMeltBooking>& lat,
                        const std::vector<char>& remove, const thermo::ZeroLayerParams& zp);
  void compact_totals(const std::vector<char>& keep);

  const Grid* grid_;
  bool enabled_ = false;
  bool coupled_ = false;
  std::unique_ptr<thermo::Thermodynamics> kernel_;
  thermo::ThermoOptions options_;
  thermo::LateralMeltParams lateral_;
  thermo::SlabOceanParams slab_params_;
  thermo::OpenWaterParams open_water_;
  std::string atmosphere_, ocean_;
  thermo::SemtnerFletcherParams semtner_;
  DateTime start_;
  Calendar calendar_ = Calendar::NoLeap;
  // constant atmosphere
  double sw_ = 0, lw_ = 0, t_air_ = 0, q_air_ = 0, snow_rate_ = 0, rain_rate_ = 0;
  double ocean_flux_ = 0, sss_ = 34.0;
  double new_radius_ = 0, new_eta_ = 0.9069;
  double collection_h_ = 0;  // m, thermo.frazil_collection_thickness (0: off)
  bool spill_ = false;       // thermo.slab_ocean.spill_capped_ice
  bool limit_flux_ = false;  // thermo.slab_ocean.limit_ocean_heat_flux

  // per cell
  std::vector<double> sst_, frazil_, removal_heat_c_;
  // per element forcing for the kernel
  std::vector<double> sw_e_, lw_e_, ta_e_, qa_e_, wind_e_, rho_e_, snow_e_, rain_e_, tw_e_, sal_e_,
      stress_e_, qocn_e_, sens_e_, lat_e_, alb_e_;
  ExportTotals totals_;
  StepBudget budget_;
  HeatTerms heat_;
};

}  // namespace floes
