#pragma once
// Forcing from netCDF files (docs/user-guide-forcing.md): one ForcingReader per file gives
// the values of its variables on floes' grid at a model time, interpolated linearly in time
// between the file's records and, for files on a regular lat/lon grid, bilinearly in
// (lat, lon) to floes' cell centres.
//
// Time: the file's CF time axis ("<unit> since <date>", calendar attribute standard /
// gregorian / proleptic_gregorian, noleap / 365_day, 360_day) is related to model time through
// dates: model time t (s since the model start, in the model calendar) is the model date
// D = start + t. When both calendars agree, D is placed on the file's axis directly; when they
// differ, D keeps its fraction of the calendar year (D.year in the model calendar) in the
// file's calendar. A cyclic file (a climatology, e.g. a normal year) holds at most one year
// from its first record t0: period P = one year of the file's calendar from the date of t0;
// D is moved by whole years into [t0, t0 + P) and the record after the last one is the first
// one again, P later.
//
// Values: each variable's units attribute is converted with UDUNITS-2 to the units asked for
// (after unpacking scale_factor / add_offset). A rate of water depth (e.g. "mm/day") asked for
// in "kg m-2 s-1" is taken as a water-equivalent rate, multiplied by the density of fresh
// water kRhoFreshWater. Salinity in "psu" is read as "1e-3". _FillValue, missing_value (the
// netCDF default fill when neither is given) and NaN are missing: an error over an ocean cell
// of floes' grid, replaced by the caller's land value over land. Nothing is extrapolated:
// times outside the axis (non-cyclic) and ocean cells outside a regional lat/lon grid are
// errors naming the file, the variable and the date. (The one exception: cells poleward of
// the last row of a global grid whose last row lies within 1.5 spacings of the pole take
// that row's values, interpolated in longitude.)
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/calendar.hpp"

namespace floes {

class Grid;

/// Density of fresh water for water-equivalent precipitation rates, kg m-3.
inline constexpr double kRhoFreshWater = 1000.0;

/// A CF time axis: value v in the file is `scale * v` seconds after `reference`.
struct CfTimeUnits {
  double scale = 1.0;  // s per unit of the axis
  DateTime reference;
};
/// Parse "<seconds|minutes|hours|days> since YYYY-M-D[( |T)h:m[:s]][Z| UTC|+00:00]"; throws
/// floes::Error naming `context` when the text does not have that form.
CfTimeUnits parse_cf_time_units(const std::string& units, const std::string& context);

struct ForcingReaderOptions {
  DateTime model_start;  // the date of model time 0
  Calendar model_calendar = Calendar::NoLeap;
  bool cyclic = false;     // a climatology repeated every year
  std::string cyclic_key;  // config key named in coverage errors
};

class ForcingReader {
 public:
  /// Open `path` and read its time axis. Throws InputError when the file is missing or not
  /// netCDF, has no CF time axis, or (cyclic) spans more than one year.
  ForcingReader(const std::string& path, const Grid& grid, const ForcingReaderOptions& options);
  ~ForcingReader();
  ForcingReader(const ForcingReader&) = delete;
  ForcingReader& operator=(const ForcingReader&) = delete;

  /// Register variable `name`, converted to `units`; over land cells where the file has no
  /// value, `land_value` (in `units`) is used. Returns the handle for values(). Throws
  /// InputError for a missing variable, wrong dimensions, a missing units attribute or
  /// units that do not convert (the message names file and variable).
  int add_variable(const std::string& name, const std::string& units, double land_value);

  /// Values of variable `var` on floes' grid (index j * nx + i) at model time `t` (s since
  /// options.model_start). Throws InputError when t is not covered or a record it needs has
  /// missing values over an ocean cell.
  void values(int var, double t, std::vector<double>& out);

  /// Throw InputError unless every model time in [t0, t1] is covered (always true for a
  /// cyclic file). Names the first variable registered, or the file alone when none is.
  void check_coverage(double t0, double t1) const;

  /// Position of model time t on the file's time axis (s after the axis reference date,
  /// file calendar), before the cyclic wrap.
  double file_time(double t) const;
  const std::string& path() const;
  Calendar file_calendar() const;
  std::size_t record_count() const;
  /// True when variable `var` is on a lat/lon grid regridded to floes' grid.
  bool regridded(int var) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace floes
