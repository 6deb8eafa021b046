#pragma once
// Model: owns the physical state and its components and advances it by a given coupling
// interval (STYLE rule 1: the model is not the driver — no clock of its own beyond the
// elapsed model time, no files, no output schedule). Model::advance is the one place that
// owns the order of one coupling step (ARCHITECTURE "One coupling step", STYLE rule 6).
#include <chrono>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "contact/contact_model.hpp"
#include "contact/walls.hpp"
#include "core/config.hpp"
#include "core/domain.hpp"
#include "core/state_bundle.hpp"
#include "elements/element_store.hpp"
#include "elements/packing.hpp"
#include "forcing/external_forces.hpp"
#include "forcing/velocity_fields.hpp"
#include "grid/grid.hpp"
#include "model/thermo_stage.hpp"
#include "neighbors/neighbor_list.hpp"
#include "parallel/comm.hpp"
#include "parallel/decomposition.hpp"
#include "remap/remap.hpp"

namespace floes {

/// Counters of the work done, for the run summary and benchmarks.
struct ModelStats {
  std::int64_t coupling_steps = 0;
  std::int64_t substeps = 0;
  double element_substeps = 0;  // sum over sub-steps of the element count
  std::int64_t neighbor_builds = 0;
  // On several ranks: elements that changed owner (their block of the element order) at a
  // neighbor rebuild, summed over rebuilds (0 on one rank).
  std::int64_t owner_changes = 0;
  // Decomposed dynamics: windows closed and reopened inside a coupling step because the
  // ranks' measured busy times drifted apart (parallel.balance = measured).
  std::int64_t rebalances = 0;
  // Decomposed dynamics: windows opened, and those of them that planned their blocks, ghosts,
  // halo lists and local pairs afresh (the others kept the last window's plan: no rebuild,
  // rebalance or restart since, and its blocks still balanced; model.cpp open_window).
  std::int64_t window_opens = 0;
  std::int64_t window_plans = 0;
  std::int64_t elements_created = 0;  // by thermodynamics (frazil), summed over steps
  std::int64_t elements_removed = 0;
  int last_substeps = 0;        // sub-steps of the last coupling step
  double last_dt_stable = 0;    // s
};

/// Wall-clock seconds spent in each stage of Model::advance, summed over all coupling steps
/// (steady_clock, read a few times per sub-step; never per element). forces = contact and wall
/// forces with the plastic after-sub-step pass (bonds are part of the contact model);
/// neighbors = Verlet rebuilds with the reordering; integrate = half kicks and drift.
struct StageTimes {
  double import = 0, forcing = 0, thermo = 0, neighbors = 0, forces = 0, integrate = 0,
         remap = 0, export_ = 0;
  /// Inside integrate and forces (not in total()): the decomposed dynamics' halo messages,
  /// waits for slower ranks included.
  double halo = 0;
  double total() const {
    return import + forcing + thermo + neighbors + forces + integrate + remap + export_;
  }
};

/// One balance check of the decomposed dynamics (parallel/decomposition.hpp), as recorded
/// when Model::set_record_balance_checks is on: what every rank measured and what the rule
/// made of it. The same values on every rank.
struct BalanceCheck {
  std::int64_t substep = 0;  // sub-steps of the window run at the check
  std::int64_t span = 0;     // sub-steps the span measured covers
  int substeps_left = 0;     // sub-steps left in the coupling step
  std::vector<double> busy;  // s: each rank's busy seconds over the span
  double reopen = 0;         // s: the price of a close and a reopening the rule used
  BalanceVerdict verdict;
  bool rebalanced = false;  // the window closed and reopened here
};

/// The steps of Model::advance, in order; recorded so a test can hold the documented order
/// (ARCHITECTURE "One coupling step") to the code.
enum class Stage { Import, SampleForcing, Thermodynamics, Dynamics, Remap, Export };

class Model {
 public:
  /// Declare every key the model and its components read.
  static void declare_config(Schema& schema);
  /// The model's keys, declared once (for tests, tools and hosts that read scene YAML).
  static const Schema& schema();
  /// Build grid, elements, contacts, forcing and thermodynamics from a validated config.
  /// Incompatible choices fail here, before step 1, with the key path in the message.
  explicit Model(const Config& config);
  /// The same on the ranks of `comm` (ARCHITECTURE "Parallelism"): every rank builds the same
  /// state from the same config and holds it whole; each rank does the per-element work of
  /// its block of the elements (parallel/decomposition.hpp) and the blocks are gathered, so
  /// the answer is bit for bit the serial one on any number of ranks.
  Model(const Config& config, Comm comm);
  ~Model();
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  /// Advance the state by one coupling interval dt_couple (s): the coupling step of
  /// ARCHITECTURE.md, with n = ceil(dt_couple / dt_stable) dynamics sub-steps.
  void advance(double dt_couple);

  double time() const { return time_; }  // s since the start of the run
  const ElementStore& elements() const { return elements_; }
  ElementStore& elements() { return elements_; }
  const Grid& grid() const { return grid_; }
  const Domain& domain() const { return domain_; }
  const ModelStats& stats() const { return stats_; }
  /// The ranks this model runs on (serial: rank 0 of 1).
  const Comm& comm() const { return comm_; }
  /// True when the ranks share the half kicks: on several ranks with the implicit ocean drag
  /// (a Newton solve per element). Explicit and Coriolis-only kicks cost a few flops per
  /// element, less than the gather they would need: every rank then does the whole sub-step
  /// and the ranks do not communicate during the dynamics at all.
  bool split_kicks() const { return comm_.parallel() && !windowed_ && drag_kicks(); }
  /// True when the half kicks solve the implicit ocean drag (and so add the sub-step ocean
  /// stress); explicit and Coriolis-only kicks leave that stress zero.
  bool drag_kicks() const {
    return kick_kind_ == KickKind::Drag || kick_kind_ == KickKind::DragCoriolis;
  }
  /// True when the dynamics runs decomposed (parallel.dynamics = decomposed on several ranks,
  /// with a hooke or hopkins contact model and no walls): between two neighbor rebuilds each
  /// rank advances only the elements it owns, with ghost copies of their neighbours refreshed
  /// point to point every sub-step (ARCHITECTURE "Parallelism").
  bool decomposed() const { return windowed_; }
  /// Decomposed dynamics, for tests: close and reopen the window at every balance check
  /// (every 50 sub-steps), whether or not it pays, and learn from every window's times however
  /// short (so blocks move mid-step).
  void set_rebalance_at_every_check(bool on) { rebalance_always_ = on; }
  /// Decomposed dynamics: keep a record of every balance check (for `floes run
  /// --trace-balance` and tests); the records pile up until clear_balance_checks().
  void set_record_balance_checks(bool on) { record_checks_ = on; }
  const std::vector<BalanceCheck>& balance_checks() const { return checks_; }
  void clear_balance_checks() { checks_.clear(); }
  /// Wall-clock time per stage since construction (or the last reset_stage_times()).
  const StageTimes& stage_times() const { return times_; }
  void reset_stage_times() { times_ = {}; }
  const std::vector<Stage>& last_stages() const { return stages_; }

  /// The whole prognostic state (elements, pair histories, bonds, thermodynamic and slab-ocean
  /// state, walls, clock, counters) for an exact restart; restore_state() continues
  /// bit-for-bit. Implemented in model_state.cpp.
  void save_state(StateBundle& state) const;
  void restore_state(const StateBundle& state);

  /// Stable sub-step estimate (PHYSICS §2): C_dt min sqrt(m_red / k) over the active pair
  /// stiffness, capped by dynamics.max_substep.
  double stable_substep() const;
  /// Total kinetic energy of the mobile elements, J.
  double kinetic_energy() const;

  /// An import field on the grid (PHYSICS §8 names, model/coupling_fields.hpp), for a host to
  /// set before advance(). Used when forcing.source = coupled. Throws Error for unknown names.
  std::vector<double>& import_field(const std::string& name);
  const std::vector<double>& import_field(const std::string& name) const;
  /// An export field on the grid, filled by the Export stage of the last advance().
  const std::vector<double>& export_field(const std::string& name) const;
  bool coupled_forcing() const { return coupled_; }
  /// The thermodynamics stage: budgets of the last step, slab-ocean state.
  const ThermoStage& thermo() const { return *thermo_; }
  /// The hopkins contact (bonds, failure events, ridged area), or nullptr for other models.
  const class HopkinsContact* hopkins() const { return hopkins_; }
  class HopkinsContact* hopkins() { return hopkins_; }
  /// The lab-scene walls with their current positions and last reactions.
  const std::vector<Wall>& walls() const { return walls_; }

  /// Element -> grid weights and the gridded ice state of the last Remap stage.
  const RemapWeights& remap_weights() const { return weights_; }
  const GridIceState& grid_ice() const { return grid_ice_; }
  /// Per-element stresses of the last coupling step, N m-2 per unit ice area, time means over
  /// its sub-steps: of the air on the ice and of the ocean on the ice.
  const std::vector<double>& air_stress_x() const { return tau_air_x_; }
  const std::vector<double>& air_stress_y() const { return tau_air_y_; }
  const std::vector<double>& ocean_stress_x() const { return tau_ocean_x_; }
  const std::vector<double>& ocean_stress_y() const { return tau_ocean_y_; }

 private:
  void initialize_elements(const Config& config);
  void sample_forcing();
  void run_dynamics(double dt_couple);
  void rebuild_neighbors();
  void compute_forces(double dt);
  void check_state(double t) const;
  void remap_and_export();
  bool slope_imported() const;

  void kick_blocks(const KickArrays& all, double tau);
  // Parallel dynamics windows (model.cpp "Decomposed dynamics").
  void open_window();
  /// The part of open_window that the last window's plan does not fix: the local store, the
  /// per-element forcing and the local contact model, copied from the full state.
  /// (The blocks' work is the window's `work`, as open_window computed it.)
  void reopen_window(std::chrono::steady_clock::time_point t_open);
  /// for_rebalance: the window closes for a mid-window rebalance, and what it measured is
  /// learnt as the ranks' speeds (rank_speed_) instead of on the elements (balance_).
  void close_window(bool for_rebalance = false);
  /// Refresh the ghost copies of the listed arrays of the window's store from their owners
  /// (collective); with vmax, also replace *vmax by its maximum over the ranks.
  void halo_max(const std::vector<AlignedVector<double>*>& arrays, double* vmax);
  /// halo_max in two halves (work may run between them): post the messages, then wait for
  /// the ghosts' values and the maximum.
  void halo_post(const std::vector<AlignedVector<double>*>& arrays, const double* vmax);
  void halo_wait(const std::vector<AlignedVector<double>*>& arrays, double* vmax);
  /// Those of the window's owned elements.
  KickArrays window_kick_arrays();
  /// The window's owned pass of the two-pass forces (clears the forces first).
  void owned_pair_forces(double dt);
  /// Zero the forces and torques before a force pass: of the window's store when it is open,
  /// else of every element; only those kick_kick_drift has not zeroed (forces_zeroed_).
  void clear_forces_for_pass();
  void gather_ocean_stress();
  void gather_velocities();

  // kick_kick_drift zeroed the forces of the owned elements of the open window (of every
  // element when none is open) since the last force pass; an opening or close resets it.
  bool forces_zeroed_ = false;
  Comm comm_;
  // A rank's part of the dynamics between two neighbor rebuilds (decomposed runs only).
  struct Window {
    bool open = false;
    std::vector<std::size_t> offsets;  // full element order: rank r owns [off[r], off[r+1])
    ElementStore e;                    // owned and ghost elements, full order
    PairList pairs;                    // full pairs with an owned element
    std::vector<std::uint32_t> element_full, pair_full;
    std::vector<std::int64_t> local_of;  // full element index -> local, -1: not local
    std::vector<std::uint8_t> owned;
    std::size_t own_lo = 0, own_hi = 0;  // owned elements in the local order
    std::unique_ptr<ContactModel> contact;
    std::unique_ptr<ContactModel> spare;  // the last window's, for its arrays' storage
    // Two-pass forces (force_split.hpp, when the contact model splits_forces()): the pairs
    // were reordered by split_pairs when the model needs_force_split() (else force_split is
    // empty); owned_forces_done: this sub-step's owned pass has run.
    bool split = false, owned_forces_done = false;
    ForceSplit force_split;
    SplitScratch split_scratch;
    std::vector<double> work;  // open_window's scratch (full order)
    std::vector<int> owner;
    std::vector<std::uint8_t> local;
    // Arrays of e (and of contact) in each sub-step's halo: positions, angles, velocities
    // and the contact model's deferred_halo_fields() (also sent once at the close).
    std::vector<AlignedVector<double>*> halo_fields, deferred;
    std::vector<double> uw, vw, fext_x, fext_y, coriolis, tau_ocean_x, tau_ocean_y;
    std::vector<std::uint8_t> mobile;
    std::vector<std::vector<std::uint32_t>> send, recv;  // halo plan: local indices per rank
    // two sets of send buffers, used in turn: an exchange's sends may complete one later
    std::vector<std::vector<double>> send_buf[2], recv_buf;
    int send_set = 0;
    // the close's packed pair state, this rank's and all (comm.hpp allgatherv_into: the
    // gather's on huge pages)
    std::vector<char> pack_buf;
    AlignedVector<char> gather_buf;
    bool complete = false;  // every rank exchanges ghosts with every other
    // Measured balance (this rank's clocks; decisions use values gathered from every rank).
    double work_owned = 0;      // modelled work of the owned block
    double busy_open = 0;       // busy_seconds() when the window opened
    double open_seconds = 0;    // what opening this window took
    double plan_seconds = 0;    // what the last opening that planned afresh took
    // what the last opening that kept the plan took, and whether the planning timed in
    // plan_seconds is the window's first (its arrays then faulted in fresh pages)
    double keep_seconds = 0;
    bool first_plan = true;
    // What the plan was made for (open_window keeps it while these match).
    std::uint64_t plan_epoch = 0, plan_bond_version = 0;
    std::size_t plan_pairs = 0, plan_bonds = 0;
    std::int64_t substeps = 0;  // sub-steps run in this window
    int slowest_last = -1;      // the rank that led at the last balance check, -1: none
    // Every rank's busy seconds since the opening at each balance check (the opening's zeros
    // first), and over the span of the last check (balance_span_start), from which a
    // rebalance learns the ranks' speeds.
    std::vector<std::vector<double>> check_busy;
    std::vector<double> span_busy;
    LocalView view() const { return {&element_full, &pair_full, &owned, &local_of}; }
  };
  Window win_;
  bool windowed_ = false;
  // Advanced by every neighbor rebuild and restart: a window plan of an older epoch is stale.
  std::uint64_t plan_epoch_ = 1;
  bool measured_balance_ = true;  // parallel.balance
  bool rebalance_always_ = false;
  bool record_checks_ = false;
  std::vector<BalanceCheck> checks_;
  double last_close_seconds_ = 0;  // what closing the last window took (this rank)
  // Per element (aligned with elements_): the correction of its modelled work learnt from the
  // ranks' measured busy time per unit of work (1 = the cost model as it stands).
  std::vector<double> balance_;
  // Per rank: its time per unit of corrected work against the ranks' mean, learnt from the
  // lead that set off a mid-window rebalance (empty: 1 for every rank). A lead inside one
  // window is the host's (a slower core), not the elements': put on the elements, as
  // balance_ is, the elements handed to the faster rank kept the slow rank's factor and the
  // new blocks fell short of equal times (docs/results/mpi.md, "Rebalances that land").
  std::vector<double> rank_speed_;
  /// Seconds of this rank's dynamics outside halo messages and waits (forces + integrate).
  double busy_seconds() const { return times_.forces + times_.integrate - times_.halo; }
  /// In a window every kBalanceCheck sub-steps (collective): whether to close and reopen it,
  /// i.e. whether the slowest rank's measured lead would cost more, over the rest of the
  /// coupling step, than kRebalanceGain times closing and reopening (the same rank leading
  /// at two checks in a row) or kRebalanceAtOnce times (at one check).
  bool rebalance_pays(int substeps_left);
  std::vector<std::size_t> rebuild_perm_;  // of the last rebuild, for the owner-change count
  // Configuration resolved once (STYLE rule 2: kernels chosen at initialization).
  Grid grid_;
  Domain domain_;
  ElementStore elements_;
  std::unique_ptr<NeighborList> neighbors_;  // null when there is no contact model
  std::unique_ptr<ContactModel> contact_;    // null for contact.model = none
  class HopkinsContact* hopkins_ = nullptr;  // contact_ when it is the hopkins model
  std::vector<BondEdge> scene_edges_;        // shared power-diagram edges, until bonded
  std::unique_ptr<VelocityField> wind_, current_;
  std::unique_ptr<ThermoStage> thermo_;
  std::vector<Wall> walls_;                  // lab-scene walls (empty: none)
  WallParams wall_params_;
  AirDragParams air_;
  OceanDragParams ocean_;
  KickKind kick_kind_ = KickKind::Explicit;
  bool dynamics_on_ = true;
  bool geostrophic_tilt_ = false;
  bool coriolis_from_grid_ = false;
  double f_plane_ = 0.0;       // s-1
  double cfl_ = 0.15;          // C_dt
  double max_substep_ = 3600;  // s
  double max_speed_ = 10.0;    // m s-1, instability guard

  // Per-element forcing for the current coupling step (aligned with elements_).
  std::vector<double> uw_, vw_, coriolis_, fext_x_, fext_y_;
  std::vector<std::uint8_t> mobile_;
  std::vector<double> kick_fx_, kick_fy_;  // contact + external forces of the last pass

  // Coupling: imports and exports on the grid; grid -> element sampling of imports.
  bool coupled_ = false;
  std::vector<std::vector<double>> imports_, exports_;
  std::vector<char> imports_set_;
  // Unit vector of the local east direction in grid (x, y) coordinates per cell; north is
  // k × east (the projections are conformal). Imported and exported vectors are east/north.
  std::vector<double> east_x_, east_y_;
  // Thermodynamic export totals per cell (J, kg) not yet handed over (cells without ice).
  std::vector<std::vector<double>> pending_flux_;
  // Export scratch: A_e q_e of the remap's own elements for each over-ice field.
  std::vector<std::vector<double>> over_ice_products_;
  double last_dt_ = 1.0;  // s, the last coupling interval
  GridSampler sampler_;
  RemapWeights weights_;
  GridIceState grid_ice_;
  std::vector<double> tau_air_x_, tau_air_y_, tau_ocean_x_, tau_ocean_y_;

  double time_ = 0.0;
  bool needs_rebuild_ = true;
  ModelStats stats_;
  StageTimes times_;
  std::vector<Stage> stages_;
};

}  // namespace floes
