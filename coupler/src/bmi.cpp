#include "floes/bmi.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/config.hpp"
#include "core/error.hpp"
#include "driver/run_loop.hpp"
#include "model/coupling_fields.hpp"
#include "model/model.hpp"

namespace floes {

namespace {

constexpr const char* kComponentName = "floes";

std::string format_seconds(double t) {
  std::ostringstream s;
  s.precision(17);
  s << t << " s";
  return s.str();
}

std::string name_list(const std::vector<CouplingFieldInfo>& info) {
  std::string s;
  for (const auto& f : info) s += (s.empty() ? "" : ", ") + f.name;
  return s;
}

[[noreturn]] void unknown_variable(const std::string& name, const char* function) {
  std::string best;
  std::size_t best_d = 4;  // suggest only names within 3 edits
  for (const auto* list : {&import_field_info(), &export_field_info()}) {
    for (const auto& f : *list) {
      const std::size_t d = edit_distance(name, f.name);
      if (d < best_d) best_d = d, best = f.name;
    }
  }
  std::string msg =
      std::string("floes BMI ") + function + ": '" + name + "' is not a floes variable";
  if (!best.empty()) msg += " (did you mean '" + best + "'?)";
  msg += "; input variables: " + name_list(import_field_info()) +
         "; output variables: " + name_list(export_field_info());
  throw ArgumentError(msg);
}

const CouplingFieldInfo& find_info(const std::string& name, const char* function) {
  if (const auto* f = find_import_field(name)) return *f;
  if (const auto* f = find_export_field(name)) return *f;
  unknown_variable(name, function);
}

}  // namespace

Bmi::Bmi() = default;
Bmi::~Bmi() = default;

// ---- Initialize, run, finalize ----------------------------------------------------------

void Bmi::initialize(const std::string& config_file) {
  if (model_) {
    throw StateError("floes BMI initialize('" + config_file +
                     "'): already initialized; call finalize() first");
  }
  auto schema = std::make_unique<Schema>(build_schema());
  auto config = std::make_unique<Config>(Config::from_file(*schema, config_file));
  schema_ = std::move(schema);
  start(std::move(config));
}

void Bmi::initialize_from_yaml(const std::string& yaml, const std::string& source) {
  if (model_) {
    throw StateError("floes BMI initialize(" + source +
                     "): already initialized; call finalize() first");
  }
  auto schema = std::make_unique<Schema>(build_schema());
  auto config = std::make_unique<Config>(Config::from_yaml(*schema, yaml, source));
  schema_ = std::move(schema);
  start(std::move(config));
}

void Bmi::start(std::unique_ptr<Config> config) {
  if (config->get_string("forcing.source") != "coupled") {
    config->fail("forcing.source",
                 "must be 'coupled' when floes is driven through the coupling API (the host "
                 "sets So_u, Sa_u, ... with set_value); add 'forcing: {source: coupled}' and "
                 "remove forcing.wind / forcing.ocean");
  }
  dt_ = config->get_double("run.coupling_interval");
  end_time_ = config->get_double("run.duration");
  model_ = std::make_unique<Model>(*config);
  config_ = std::move(config);
  steps_ = 0;
}

void Bmi::update() {
  Model& m = const_cast<Model&>(checked_model("update"));
  m.advance(dt_);
  ++steps_;
}

void Bmi::update_until(double time) {
  checked_model("update_until");
  const double now = get_current_time();
  const double n_real = (time - now) / dt_;
  const double n = std::round(n_real);
  const double tol = 1e-9 * std::max(1.0, std::fabs(n_real));
  if (!std::isfinite(time)) {
    throw ArgumentError("floes BMI update_until(" + format_seconds(time) +
                        "): the time must be a finite number of seconds");
  }
  if (n_real < -tol) {
    throw ArgumentError(
        "floes BMI update_until(" + format_seconds(time) +
        "): the time is before the current time " + format_seconds(now) +
        "; floes only steps forward, by whole coupling intervals (run.coupling_interval"
        " = " +
        format_seconds(dt_) + ")");
  }
  if (std::fabs(n_real - n) > tol) {
    const double below = now + std::floor(n_real) * dt_, above = now + std::ceil(n_real) * dt_;
    throw ArgumentError(
        "floes BMI update_until(" + format_seconds(time) +
        "): the time must be a whole number of coupling intervals (run.coupling_interval"
        " = " +
        format_seconds(dt_) + ") after the current time " + format_seconds(now) +
        "; the nearest such times are " + format_seconds(below) + " and " + format_seconds(above));
  }
  if (n > 1e15) {
    throw ArgumentError("floes BMI update_until(" + format_seconds(time) +
                        "): " + format_seconds(time - now) +
                        " ahead is more coupling intervals than a "
                        "run can take; ask for a nearer time");
  }
  for (long k = 0; k < static_cast<long>(n); ++k) update();
}

void Bmi::finalize() {
  checked_model("finalize");
  model_.reset();
  config_.reset();
  schema_.reset();
  steps_ = 0;
}

const Model& Bmi::checked_model(const char* function) const {
  if (!model_) {
    throw StateError(std::string("floes BMI ") + function +
                     ": the model is not initialized; call initialize(config_file) first");
  }
  return *model_;
}

const Model& Bmi::model() const {
  return checked_model("model");
}
Model& Bmi::model() {
  return const_cast<Model&>(checked_model("model"));
}
const Config& Bmi::config() const {
  checked_model("config");
  return *config_;
}

// ---- Model and variable information -----------------------------------------------------

std::string Bmi::get_component_name() const {
  return kComponentName;
}
int Bmi::get_input_item_count() const {
  return static_cast<int>(import_field_info().size());
}
int Bmi::get_output_item_count() const {
  return static_cast<int>(export_field_info().size());
}

std::vector<std::string> Bmi::get_input_var_names() const {
  std::vector<std::string> v;
  for (const auto& f : import_field_info()) v.push_back(f.name);
  return v;
}
std::vector<std::string> Bmi::get_output_var_names() const {
  std::vector<std::string> v;
  for (const auto& f : export_field_info()) v.push_back(f.name);
  return v;
}

int Bmi::get_var_grid(const std::string& name) const {
  find_info(name, "get_var_grid");
  return 0;
}
std::string Bmi::get_var_type(const std::string& name) const {
  find_info(name, "get_var_type");
  return "double";
}
std::string Bmi::get_var_units(const std::string& name) const {
  return find_info(name, "get_var_units").units;
}
int Bmi::get_var_itemsize(const std::string& name) const {
  find_info(name, "get_var_itemsize");
  return static_cast<int>(sizeof(double));
}
int Bmi::get_var_nbytes(const std::string& name) const {
  find_info(name, "get_var_nbytes");
  return static_cast<int>(sizeof(double)) * get_grid_size(0);
}
std::string Bmi::get_var_location(const std::string& name) const {
  find_info(name, "get_var_location");
  return "node";
}

// ---- Time -------------------------------------------------------------------------------

// Time counts whole coupling steps (steps * dt), so it never drifts from the multiples of
// the coupling interval that update_until accepts.
double Bmi::get_current_time() const {
  checked_model("get_current_time");
  return static_cast<double>(steps_) * dt_;
}
double Bmi::get_start_time() const {
  checked_model("get_start_time");
  return 0.0;
}
double Bmi::get_end_time() const {
  checked_model("get_end_time");
  return end_time_;
}
std::string Bmi::get_time_units() const {
  return "s";
}
double Bmi::get_time_step() const {
  checked_model("get_time_step");
  return dt_;
}

// ---- Getters and setters ----------------------------------------------------------------

const std::vector<double>& Bmi::find_var(const std::string& name, const char* function,
                                         bool* input) const {
  const Model& m = checked_model(function);
  if (find_import_field(name)) {
    if (input) *input = true;
    return m.import_field(name);  // const overload: does not mark the field as set
  }
  if (find_export_field(name)) {
    if (input) *input = false;
    return m.export_field(name);
  }
  unknown_variable(name, function);
}

std::vector<double>& Bmi::find_input(const std::string& name, const char* function) {
  Model& m = const_cast<Model&>(checked_model(function));
  if (find_import_field(name)) return m.import_field(name);
  if (find_export_field(name)) {
    throw ArgumentError(std::string("floes BMI ") + function + ": '" + name +
                        "' is an output variable of floes and cannot be set; input variables: " +
                        name_list(import_field_info()));
  }
  unknown_variable(name, function);
}

void Bmi::check_indices(const std::string& name, const char* function, const int* inds,
                        int count) const {
  if (count < 0) {
    throw ArgumentError(std::string("floes BMI ") + function + "('" + name + "'): negative count " +
                        std::to_string(count));
  }
  if (count > 0 && !inds) {
    throw ArgumentError(std::string("floes BMI ") + function + "('" + name +
                        "'): null index array");
  }
  const int n = get_grid_size(0);
  for (int k = 0; k < count; ++k) {
    if (inds[k] < 0 || inds[k] >= n) {
      throw ArgumentError(std::string("floes BMI ") + function + "('" + name + "'): index " +
                          std::to_string(inds[k]) + " (entry " + std::to_string(k) +
                          ") is outside the grid, 0 .. " + std::to_string(n - 1) +
                          " (index j * nx + i)");
    }
  }
}

void Bmi::get_value(const std::string& name, double* dest) const {
  const auto& v = find_var(name, "get_value", nullptr);
  std::copy(v.begin(), v.end(), dest);
}

double* Bmi::get_value_ptr(const std::string& name) {
  bool input = false;
  const auto& v = find_var(name, "get_value_ptr", &input);
  if (input) return find_input(name, "get_value_ptr").data();
  return const_cast<double*>(v.data());
}

void Bmi::get_value_at_indices(const std::string& name, double* dest, const int* inds,
                               int count) const {
  const auto& v = find_var(name, "get_value_at_indices", nullptr);
  check_indices(name, "get_value_at_indices", inds, count);
  for (int k = 0; k < count; ++k) dest[k] = v[static_cast<std::size_t>(inds[k])];
}

void Bmi::set_value(const std::string& name, const double* src) {
  auto& v = find_input(name, "set_value");
  std::copy(src, src + v.size(), v.begin());
}

void Bmi::set_value_at_indices(const std::string& name, const int* inds, int count,
                               const double* src) {
  find_input(name, "set_value_at_indices");  // name and state checks first
  check_indices(name, "set_value_at_indices", inds, count);
  auto& v = find_input(name, "set_value_at_indices");
  for (int k = 0; k < count; ++k) v[static_cast<std::size_t>(inds[k])] = src[k];
}

// ---- Grid -------------------------------------------------------------------------------

void Bmi::check_grid(int grid, const char* function) const {
  checked_model(function);
  if (grid != 0) {
    throw ArgumentError(std::string("floes BMI ") + function + ": grid " + std::to_string(grid) +
                        " does not exist; floes has one grid, 0 (every variable is on it)");
  }
}

int Bmi::get_grid_rank(int grid) const {
  check_grid(grid, "get_grid_rank");
  return 2;
}
int Bmi::get_grid_size(int grid) const {
  check_grid(grid, "get_grid_size");
  return static_cast<int>(model_->grid().size());
}
std::string Bmi::get_grid_type(int grid) const {
  check_grid(grid, "get_grid_type");
  return model_->grid().is_uniform() ? "uniform_rectilinear" : "rectilinear";
}
void Bmi::get_grid_shape(int grid, int* shape) const {
  check_grid(grid, "get_grid_shape");
  shape[0] = model_->grid().ny();
  shape[1] = model_->grid().nx();
}
void Bmi::get_grid_spacing(int grid, double* spacing) const {
  check_grid(grid, "get_grid_spacing");
  const Grid& g = model_->grid();
  if (!g.is_uniform()) {
    throw ArgumentError(
        "floes BMI get_grid_spacing: the grid is 'rectilinear' (cell sizes vary); use "
        "get_grid_x and get_grid_y for the cell-centre coordinates");
  }
  spacing[0] = g.dy(0);
  spacing[1] = g.dx(0);
}
void Bmi::get_grid_origin(int grid, double* origin) const {
  check_grid(grid, "get_grid_origin");
  const Grid& g = model_->grid();
  if (!g.is_uniform()) {
    throw ArgumentError(
        "floes BMI get_grid_origin: the grid is 'rectilinear' (cell sizes vary); use "
        "get_grid_x and get_grid_y for the cell-centre coordinates");
  }
  origin[0] = g.yc(0);
  origin[1] = g.xc(0);
}
void Bmi::get_grid_x(int grid, double* x) const {
  check_grid(grid, "get_grid_x");
  const Grid& g = model_->grid();
  for (int i = 0; i < g.nx(); ++i) x[i] = g.xc(i);
}
void Bmi::get_grid_y(int grid, double* y) const {
  check_grid(grid, "get_grid_y");
  const Grid& g = model_->grid();
  for (int j = 0; j < g.ny(); ++j) y[j] = g.yc(j);
}
void Bmi::get_grid_z(int grid, double*) const {
  check_grid(grid, "get_grid_z");
  throw ArgumentError("floes BMI get_grid_z: the grid has rank 2 (x and y only)");
}
int Bmi::get_grid_node_count(int grid) const {
  check_grid(grid, "get_grid_node_count");
  return get_grid_size(grid);
}
int Bmi::get_grid_edge_count(int grid) const {
  check_grid(grid, "get_grid_edge_count");
  const int nx = model_->grid().nx(), ny = model_->grid().ny();
  return (nx - 1) * ny + nx * (ny - 1);
}
int Bmi::get_grid_face_count(int grid) const {
  check_grid(grid, "get_grid_face_count");
  const int nx = model_->grid().nx(), ny = model_->grid().ny();
  return (nx - 1) * (ny - 1);
}

namespace {
[[noreturn]] void structured_only(const char* function) {
  throw ArgumentError(
      std::string("floes BMI ") + function +
      ": connectivity is given only for unstructured grids; floes' grid is structured "
      "(use get_grid_shape and get_grid_x / get_grid_y)");
}
}  // namespace

void Bmi::get_grid_edge_nodes(int grid, int*) const {
  check_grid(grid, "get_grid_edge_nodes");
  structured_only("get_grid_edge_nodes");
}
void Bmi::get_grid_face_edges(int grid, int*) const {
  check_grid(grid, "get_grid_face_edges");
  structured_only("get_grid_face_edges");
}
void Bmi::get_grid_face_nodes(int grid, int*) const {
  check_grid(grid, "get_grid_face_nodes");
  structured_only("get_grid_face_nodes");
}
void Bmi::get_grid_nodes_per_face(int grid, int*) const {
  check_grid(grid, "get_grid_nodes_per_face");
  structured_only("get_grid_nodes_per_face");
}

void Bmi::get_grid_cell_area(int grid, double* area) const {
  check_grid(grid, "get_grid_cell_area");
  const auto& a = model_->grid().cell_areas();
  std::copy(a.begin(), a.end(), area);
}
void Bmi::get_grid_mask(int grid, int* mask) const {
  check_grid(grid, "get_grid_mask");
  const auto& m = model_->grid().mask();
  for (std::size_t c = 0; c < m.size(); ++c) mask[c] = m[c];
}

}  // namespace floes
