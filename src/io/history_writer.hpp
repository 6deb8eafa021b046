#pragma once
// History output (PHYSICS §9, ARCHITECTURE "Interfaces users see"): CF-1.8 netCDF-4 files
// with CMIP6/SIMIP variable names, standard names and units, time means over the output
// interval (time_bnds, cell_methods "time: mean") or instantaneous snapshots, split into one
// file per month or year if asked. docs/user-guide-output.md describes the files.
//
// Model-agnostic: each coupling step the caller hands a GriddedFields (name -> field on the
// grid, the step length and its end time in seconds since run.start); the writer
// accumulates and writes a record at every interval end. Files are written under
// "<name>.tmp" and renamed to "<name>" when complete, so an interrupted run never leaves a
// file that looks whole.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/calendar.hpp"
#include "elements/element_store.hpp"
#include "grid/grid.hpp"
#include "grid/gridded_fields.hpp"

namespace floes {

class Schema;
class Config;

/// Metadata of one output variable.
struct VariableMeta {
  std::string name;           // SIMIP short name, e.g. "siconc"
  std::string standard_name;  // CF standard name (may be empty for floes diagnostics)
  std::string long_name;
  std::string units;  // as written (siconc "%", siarean "1e6 km2")
  /// Over-ice (intensive) field: cell_methods "area: time: mean where sea_ice" and the time
  /// mean is weighted by the ice fraction siconc/100 (SIMIP). Otherwise "area: mean where
  /// sea time: mean", a plain time mean.
  bool over_ice = false;
  bool scalar = false;  // a global time series (no x, y)
};

/// The built-in catalogue: the SIMIP fields of PHYSICS §9 that floes writes, the global series
/// siarean/siareas/sivoln/sivols/siextentn/siextents and the floes diagnostics
/// floes_element_area and floes_clipped_area (m2).
const std::vector<VariableMeta>& history_catalogue();
const VariableMeta* find_history_variable(const std::string& name);

/// Shared file metadata.
struct OutputMetadata {
  std::string title = "floes sea-ice run";
  std::string source;       // default: "floes <FLOES_VERSION> discrete-element sea ice"
  std::string config_text;  // YAML echo of the run's configuration
  DateTime reference_date;  // model time 0 (run.start)
  Calendar calendar = Calendar::Standard;  // run.calendar: the time axis's CF calendar
};

struct HistoryParams {
  bool enabled = true;  // io.history.enabled (the writer itself ignores it)
  std::string output_dir = "output";
  std::string prefix = "floes_history";
  double interval = 86400.0;   // s, > 0; interval ends fall on multiples since run.start
  bool snapshot = false;       // false: time means; true: instantaneous values at interval ends
  std::string split = "none";  // none | month | year (by the start of each record's interval)
  std::vector<std::string> fields;  // empty: every catalogue field handed in the first step
  std::vector<VariableMeta> extra_variables;  // metadata for fields outside the catalogue
  OutputMetadata meta;
};

/// Keys io.* (output folder, title, history and element snapshot schedules). The time axis
/// uses the model's run.start and run.calendar when the schema has them (else 2000-01-01,
/// standard calendar).
void declare_io_config(Schema& schema);
HistoryParams history_params_from_config(const Config& config);

class HistoryWriter {
 public:
  /// The grid must outlive the writer.
  HistoryWriter(const Grid& grid, HistoryParams params);
  /// Same as declare_io_config / history_params_from_config.
  static void declare_config(Schema& schema) { declare_io_config(schema); }
  static HistoryParams params_from_config(const Config& config) {
    return history_params_from_config(config);
  }
  ~HistoryWriter();  // closes an unfinished file but leaves it under its temporary name
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;

  /// Accumulate one step's fields, valid over (time - dt, time]; writes a record (and opens,
  /// closes or renames files) at every interval end the step reaches. A step that crosses an
  /// interval end is split there: its values count on both sides in proportion.
  void add_step(const GriddedFields& step);
  /// Write the last, partial interval (its time_bnds say how long it was), close and rename.
  /// With write_partial = false (a run that stops for a restart) the partial interval is
  /// not written; save state() in the restart and restore() it in the next run, which then
  /// writes that interval complete, as an uninterrupted run would.
  void finalize(bool write_partial = true);

  /// The accumulation in progress, as plain data for a restart file.
  struct State {
    bool started = false;
    double interval_start = 0.0, interval_end = 0.0, accumulated = 0.0;  // s
    std::vector<std::string> names;           // written variables, in file order
    std::vector<std::vector<double>> sum;     // per name: sum(w q) (grid size, or 1 for scalars)
    std::vector<std::vector<double>> weight;  // per name: sum(w) (empty for scalars)
    std::vector<std::vector<double>> last;    // per name: the latest step's values
    std::vector<double> last_siconc;          // latest siconc (%), for snapshots
  };
  State state() const;
  /// Continue from a saved State (before the first add_step). Throws floes::Error when it
  /// does not fit this grid or names a variable without metadata.
  void restore(const State& state);

  /// Final paths of the files completed so far.
  const std::vector<std::string>& files_written() const { return written_; }
  /// Path the current (open or next) file will have once complete.
  std::string current_path() const;

 private:
  struct Accumulator;
  void accumulate(const GriddedFields& step, double weight);
  void write_record(double t0, double t1);
  void open_file(const std::string& path);
  void close_file();
  std::string path_for(double t) const;
  void check_fields(const GriddedFields& step);

  const Grid& grid_;
  HistoryParams p_;
  std::vector<VariableMeta> vars_;  // written fields (2D) and scalars, in file order
  std::unique_ptr<Accumulator> acc_;
  bool started_ = false;
  double cur_start_ = 0.0, cur_end_ = 0.0;
  int ncid_ = -1;
  std::string open_path_;
  std::size_t record_ = 0;
  std::map<std::string, int> varid_;
  int time_id_ = -1, bnds_id_ = -1;
  std::vector<std::string> written_;
  bool has_north_ = false, has_south_ = false;
};

/// Per-element snapshots at a chosen interval, one file for the run.
/// Layout (CF contiguous ragged array): dimensions snapshot (unlimited) and element
/// (unlimited); time(snapshot); element_count(snapshot) with sample_dimension = "element"
/// holds how many elements each snapshot has; the elements of snapshot k are the
/// element_count[k] entries after those of snapshots 0..k-1, in each of id, x, y, r,
/// thickness, u, v, bond_count, fixed (all dimension element).
struct ElementSnapshotParams {
  std::string path = "output/floes_elements.nc";
  double interval = 86400.0;  // s
  OutputMetadata meta;
};

class ElementSnapshotWriter {
 public:
  explicit ElementSnapshotWriter(ElementSnapshotParams params);
  ~ElementSnapshotWriter();
  ElementSnapshotWriter(const ElementSnapshotWriter&) = delete;
  ElementSnapshotWriter& operator=(const ElementSnapshotWriter&) = delete;

  /// True when `time` (s since the reference date) reached the next multiple of the interval.
  bool due(double time) const;
  /// Write a snapshot when due; bond_count (one per element) may be null (written as 0).
  void maybe_write(double time, const ElementStore& store, const std::vector<int>* bond_count);
  /// Write a snapshot now.
  void write(double time, const ElementStore& store, const std::vector<int>* bond_count);
  void finalize();
  const std::string& path() const { return p_.path; }

 private:
  void open();
  ElementSnapshotParams p_;
  int ncid_ = -1;
  std::size_t snaps_ = 0, total_ = 0;
  double next_ = 0.0;
  bool have_next_ = false;
  std::map<std::string, int> v_;
};

/// Element snapshot parameters from io.elements.* (nullopt-like: enabled flag returned).
ElementSnapshotParams element_snapshot_params_from_config(const Config& config, bool& enabled);

}  // namespace floes
