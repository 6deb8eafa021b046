#pragma once
// floes::Bmi — floes as a component driven by a host (an ocean model, an atmosphere model or
// a coupler), following the CSDMS Basic Model Interface 2.0 function set
// (https://bmi.readthedocs.io, "BMI 2.0"). The host owns time: each update() advances floes
// by one coupling interval (run.coupling_interval, the thermodynamic step); the dynamics
// sub-steps inside it (ARCHITECTURE "One coupling step").
//
// Variables are the coupling fields of PHYSICS §8 with the names of CICE's NUOPC cap
// (model/coupling_fields.hpp): inputs So_t, So_u, Sa_u, Faxa_lwdn, ...; outputs Si_ifrac,
// Fioi_melth, Fioi_taux, ... . Every variable is a double per grid cell on grid 0.
//
// Grid 0 is floes' Eulerian grid seen as the BMI grid whose nodes are the cell centres:
// rank 2, shape {ny, nx} (BMI "ij" order: slowest index first), value index j * nx + i,
// location "node". A grid with constant dx and dy is "uniform_rectilinear" (spacing
// {dy, dx}, origin {y centre of row 0, x centre of column 0}, metres); otherwise
// "rectilinear" (get_grid_x: nx cell-centre x, get_grid_y: ny cell-centre y).
//
// Errors: every function throws a floes::Error subclass (ConfigError for the config file,
// InstabilityError when the state blows up, StateError, ArgumentError below) with a message that
// names the variable, grid or time at fault. The C API (floes.h) turns these into error codes.
#include <memory>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace floes {

/// A BMI call made in the wrong state: before initialize(), after finalize(), or
/// initialize() twice.
class StateError : public Error {
 public:
  using Error::Error;
};

/// A bad argument to a BMI call: an unknown variable name or grid, an index outside the
/// grid, a time that is not a whole number of coupling intervals ahead, setting an output.
class ArgumentError : public Error {
 public:
  using Error::Error;
};

class Config;
class Model;
class Schema;

class Bmi {
 public:
  Bmi();
  ~Bmi();
  Bmi(const Bmi&) = delete;
  Bmi& operator=(const Bmi&) = delete;

  // ---- Initialize, run, finalize ------------------------------------------------------
  /// Read and validate a floes YAML config (the same file `floes run` takes) and build the
  /// model. The config must have forcing.source: coupled (the host provides the forcing
  /// through the input variables).
  void initialize(const std::string& config_file);
  /// As initialize(), from YAML text; `source` names it in messages.
  void initialize_from_yaml(const std::string& yaml, const std::string& source);
  /// Advance by one coupling interval, get_time_step() seconds.
  void update();
  /// Advance to `time` (s, get_time_units()): a whole number of coupling intervals after
  /// the current time (zero intervals: nothing happens). Other times are errors.
  void update_until(double time);
  /// Release the model; only initialize() may follow.
  void finalize();
  bool initialized() const { return model_ != nullptr; }

  // ---- Model information --------------------------------------------------------------
  std::string get_component_name() const;  // "floes"
  int get_input_item_count() const;
  int get_output_item_count() const;
  std::vector<std::string> get_input_var_names() const;
  std::vector<std::string> get_output_var_names() const;

  // ---- Variable information -----------------------------------------------------------
  int get_var_grid(const std::string& name) const;              // 0
  std::string get_var_type(const std::string& name) const;      // "double"
  std::string get_var_units(const std::string& name) const;     // UDUNITS-2, e.g. "W m-2"
  int get_var_itemsize(const std::string& name) const;          // bytes per value, 8
  int get_var_nbytes(const std::string& name) const;            // itemsize * grid size
  std::string get_var_location(const std::string& name) const;  // "node"

  // ---- Time ---------------------------------------------------------------------------
  double get_current_time() const;     // s since run.start
  double get_start_time() const;       // 0
  double get_end_time() const;         // run.duration
  std::string get_time_units() const;  // "s"
  double get_time_step() const;        // run.coupling_interval

  // ---- Getters and setters ------------------------------------------------------------
  /// Copy all get_grid_size(0) values of a variable into dest.
  void get_value(const std::string& name, double* dest) const;
  /// The model's own storage of a variable (get_grid_size(0) doubles, index j * nx + i),
  /// valid until finalize(). An input variable's storage may be written: asking for it
  /// counts as setting it. An output variable's storage is read-only for the host and is
  /// overwritten by each update().
  double* get_value_ptr(const std::string& name);
  /// dest[k] = value[inds[k]] for k < count.
  void get_value_at_indices(const std::string& name, double* dest, const int* inds,
                            int count) const;
  /// Set an input variable from get_grid_size(0) values.
  void set_value(const std::string& name, const double* src);
  /// value[inds[k]] = src[k] for k < count (input variables only).
  void set_value_at_indices(const std::string& name, const int* inds, int count, const double* src);

  // ---- Grid ---------------------------------------------------------------------------
  int get_grid_rank(int grid) const;                       // 2
  int get_grid_size(int grid) const;                       // nx * ny
  std::string get_grid_type(int grid) const;               // "uniform_rectilinear" or "rectilinear"
  void get_grid_shape(int grid, int* shape) const;         // {ny, nx}
  void get_grid_spacing(int grid, double* spacing) const;  // {dy, dx}, m (uniform only)
  void get_grid_origin(int grid, double* origin) const;    // {yc(0), xc(0)}, m (uniform only)
  void get_grid_x(int grid, double* x) const;              // nx cell-centre x, m
  void get_grid_y(int grid, double* y) const;              // ny cell-centre y, m
  void get_grid_z(int grid, double* z) const;              // error: the grid has rank 2
  int get_grid_node_count(int grid) const;                 // nx * ny
  int get_grid_edge_count(int grid) const;                 // (nx - 1) ny + nx (ny - 1)
  int get_grid_face_count(int grid) const;                 // (nx - 1)(ny - 1)
  // Unstructured-grid connectivity: errors (the grid is structured).
  void get_grid_edge_nodes(int grid, int* edge_nodes) const;
  void get_grid_face_edges(int grid, int* face_edges) const;
  void get_grid_face_nodes(int grid, int* face_nodes) const;
  void get_grid_nodes_per_face(int grid, int* nodes_per_face) const;

  // ---- floes extensions (not in BMI 2.0) ----------------------------------------------
  /// Plane area of each cell, m2 (get_grid_size(0) values).
  void get_grid_cell_area(int grid, double* area) const;
  /// Land mask, 1 = ocean, 0 = land (get_grid_size(0) values).
  void get_grid_mask(int grid, int* mask) const;
  /// The model and its validated config (for hosts written in C++ that want diagnostics).
  const Model& model() const;
  Model& model();
  const Config& config() const;

 private:
  void start(std::unique_ptr<Config> config);
  const Model& checked_model(const char* function) const;
  void check_grid(int grid, const char* function) const;
  /// The storage of a variable by name; `input` tells which list it is in. Throws an Error
  /// naming the function and listing close names when the name is unknown.
  const std::vector<double>& find_var(const std::string& name, const char* function,
                                      bool* input) const;
  std::vector<double>& find_input(const std::string& name, const char* function);
  void check_indices(const std::string& name, const char* function, const int* inds,
                     int count) const;

  std::unique_ptr<Schema> schema_;
  std::unique_ptr<Config> config_;
  std::unique_ptr<Model> model_;
  double dt_ = 0;        // s, run.coupling_interval
  double end_time_ = 0;  // s, run.duration
  long steps_ = 0;       // coupling steps taken
};

}  // namespace floes
