#pragma once
// The driver's data atmosphere and data ocean (docs/user-guide-forcing.md): in a standalone
// run they play the coupler's part, reading forcing from netCDF files (io/forcing_reader.hpp)
// and setting the Model's import fields (model/coupling_fields.hpp) before each coupling
// step. Keys under forcing.files.* choose the files and map the file's variable names:
//
//   atmosphere (JRA55-do names)            ocean (CMIP names)
//   uas  -> Sa_u       (m s-1)             uo  -> So_u   (m s-1)
//   vas  -> Sa_v       (m s-1)             vo  -> So_v   (m s-1)
//   tas  -> Sa_tbot    (K)                 tos -> So_t   (K)
//   huss -> Sa_shum    (kg kg-1)           sos -> So_s   (1e-3)
//   rsds -> Faxa_swdn  (W m-2)             zos -> So_dhdx, So_dhdy (1), centred differences
//   rlds -> Faxa_lwdn  (W m-2)
//   prsn -> Faxa_snow  (kg m-2 s-1)
//   prra -> Faxa_rain  (kg m-2 s-1)
//   psl  -> Sa_pbot    (Pa)
//   Sa_dens = Sa_pbot / (R_d Sa_tbot (1 + 0.608 Sa_shum)), the density of moist air
//   (virtual temperature, Wallace & Hobbs 2006 eq. 3.16), whenever tas is read.
//
// A variable mapped to "" is not read and its import keeps its value (the default of
// import_field_info() unless a host sets it).
#include <memory>
#include <string>
#include <vector>

#include "core/calendar.hpp"

namespace floes {

class Schema;
class Config;
class Grid;
class Model;

class DataModels {
 public:
  /// Keys forcing.files.{atmosphere,ocean}.{file,cyclic,vars.*}.
  static void declare_config(Schema& schema);

  /// Open the configured files and check their variables (names, dimensions, units) and,
  /// when the schema has run.duration, that their time axes cover [0, run.duration] (unless
  /// cyclic). `start` and `calendar` are run.start and run.calendar: model time t is
  /// seconds since `start` in `calendar`. Throws ConfigError / InputError.
  DataModels(const Config& config, const Grid& grid, const DateTime& start, Calendar calendar);
  ~DataModels();
  DataModels(const DataModels&) = delete;
  DataModels& operator=(const DataModels&) = delete;

  /// True when an atmosphere or ocean file is configured.
  bool active() const;
  /// Names of the import fields these data models set (empty when none is configured).
  const std::vector<std::string>& field_names() const;

  /// Evaluate every field at model time t (s since start): linear in time between records.
  void evaluate(double t);
  /// A field of the last evaluate(), on the grid (index j * nx + i), in the import's units.
  const std::vector<double>& field(const std::string& import_name) const;

  /// Fill the model's import fields with the forcing at model time t: evaluate(t), then copy
  /// each field into model.import_field(name). The run loop calls it once per coupling step
  /// with the mid-point of the step, t = model.time() + 0.5 * dt: for forcing linear in time
  /// between records that value is the exact mean over the step.
  void set_imports(Model& model, double t);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace floes
