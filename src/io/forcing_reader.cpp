#include "io/forcing_reader.hpp"

#include <netcdf.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "core/units.hpp"
#include "grid/grid.hpp"

namespace floes {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\n\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\n\r");
  return s.substr(b, e - b + 1);
}

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string text_att(int ncid, int varid, const char* name) {
  nc_type t;
  size_t len = 0;
  if (nc_inq_att(ncid, varid, name, &t, &len) != NC_NOERR || t != NC_CHAR) return "";
  std::string s(len, '\0');
  if (nc_get_att_text(ncid, varid, name, s.data()) != NC_NOERR) return "";
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return trim(s);
}

bool double_att(int ncid, int varid, const char* name, std::vector<double>& out) {
  nc_type t;
  size_t len = 0;
  if (nc_inq_att(ncid, varid, name, &t, &len) != NC_NOERR || len == 0 || t == NC_CHAR ||
      t == NC_STRING)
    return false;
  out.resize(len);
  return nc_get_att_double(ncid, varid, name, out.data()) == NC_NOERR;
}

std::string dim_name(int ncid, int dimid) {
  char name[NC_MAX_NAME + 1] = {0};
  nc_inq_dimname(ncid, dimid, name);
  return name;
}

size_t dim_len(int ncid, int dimid) {
  size_t n = 0;
  nc_inq_dimlen(ncid, dimid, &n);
  return n;
}

/// The 1D coordinate variable of a dimension (same name, one dimension), or -1.
int coordinate_var(int ncid, int dimid) {
  int varid = -1;
  if (nc_inq_varid(ncid, dim_name(ncid, dimid).c_str(), &varid) != NC_NOERR) return -1;
  int nd = 0;
  nc_inq_varndims(ncid, varid, &nd);
  if (nd != 1) return -1;
  int d = -1;
  nc_inq_vardimid(ncid, varid, &d);
  return d == dimid ? varid : -1;
}

bool is_longitude(int ncid, int varid, const std::string& name) {
  const std::string u = lower(text_att(ncid, varid, "units"));
  const std::string sn = lower(text_att(ncid, varid, "standard_name"));
  const std::string n = lower(name);
  return sn == "longitude" || u == "degrees_east" || u == "degree_east" || u == "degrees_e" ||
         u == "degree_e" || n == "lon" || n == "longitude";
}

bool is_latitude(int ncid, int varid, const std::string& name) {
  const std::string u = lower(text_att(ncid, varid, "units"));
  const std::string sn = lower(text_att(ncid, varid, "standard_name"));
  const std::string n = lower(name);
  return sn == "latitude" || u == "degrees_north" || u == "degree_north" || u == "degrees_n" ||
         u == "degree_n" || n == "lat" || n == "latitude";
}

std::vector<double> read_1d(int ncid, int varid, size_t n, const std::string& path,
                            const std::string& what) {
  std::vector<double> v(n);
  const int st = nc_get_var_double(ncid, varid, v.data());
  if (st != NC_NOERR) throw InputError(path + ": cannot read " + what + ": " + nc_strerror(st));
  return v;
}

/// x in an ascending array c: interval k with c[k] <= x <= c[k+1] and the weight of c[k+1];
/// false when x lies outside [c.front(), c.back()].
bool find_interval(const std::vector<double>& c, double x, std::size_t& k, double& w) {
  if (c.size() < 2 || x < c.front() || x > c.back()) return false;
  auto it = std::upper_bound(c.begin(), c.end(), x);
  k = static_cast<std::size_t>(it - c.begin());
  k = k == 0 ? 0 : k - 1;
  if (k >= c.size() - 1) k = c.size() - 2;
  w = (x - c[k]) / (c[k + 1] - c[k]);
  return true;
}

int year_days(int y, Calendar c) {
  int n = 0;
  for (int m = 1; m <= 12; ++m) n += days_in_month(y, m, c);
  return n;
}

std::string date_text(const DateTime& ref, double seconds, Calendar c) {
  return format_datetime(add_seconds(ref, seconds, c));
}

}  // namespace

CfTimeUnits parse_cf_time_units(const std::string& units, const std::string& context) {
  const auto bad = [&](const std::string& why) {
    return InputError(context + ": time units '" + units + "' " + why +
                      "; CF time units look like 'days since 2000-01-01 00:00:00'");
  };
  const std::string u = lower(trim(units));
  const auto pos = u.find(" since ");
  if (pos == std::string::npos) throw bad("have no ' since '");
  const std::string unit = trim(u.substr(0, pos));
  CfTimeUnits r;
  if (unit == "seconds" || unit == "second" || unit == "secs" || unit == "sec" || unit == "s")
    r.scale = 1.0;
  else if (unit == "minutes" || unit == "minute" || unit == "mins" || unit == "min")
    r.scale = 60.0;
  else if (unit == "hours" || unit == "hour" || unit == "hrs" || unit == "hr" || unit == "h")
    r.scale = 3600.0;
  else if (unit == "days" || unit == "day" || unit == "d")
    r.scale = 86400.0;
  else
    throw bad("use the unit '" + unit + "' (use seconds, minutes, hours or days)");
  std::string date = trim(u.substr(pos + 7));
  DateTime d;
  int consumed = 0;
  if (std::sscanf(date.c_str(), "%d-%d-%d%n", &d.year, &d.month, &d.day, &consumed) != 3)
    throw bad("have no reference date YYYY-MM-DD");
  std::string rest = trim(date.substr(consumed));
  if (!rest.empty() && (rest[0] == 't')) rest = rest.substr(1);
  d.hour = d.minute = 0;
  d.second = 0;
  if (!rest.empty() && std::isdigit(static_cast<unsigned char>(rest[0]))) {
    int n2 = 0;
    double sec = 0;
    const int got = std::sscanf(rest.c_str(), "%d:%d%n", &d.hour, &d.minute, &n2);
    if (got != 2) throw bad("have a reference time that is not hh:mm[:ss]");
    rest = rest.substr(n2);
    if (!rest.empty() && rest[0] == ':') {
      int n3 = 0;
      if (std::sscanf(rest.c_str(), ":%lf%n", &sec, &n3) != 1)
        throw bad("have a reference time that is not hh:mm[:ss]");
      rest = rest.substr(n3);
      d.second = sec;
    }
    rest = trim(rest);
  }
  // Time zone: only UTC is accepted.
  if (!(rest.empty() || rest == "z" || rest == "utc" || rest == "+00:00" || rest == "+0000" ||
        rest == "0" || rest == "+0" || rest == "00:00" || rest == "-00:00"))
    throw bad("have a time zone '" + rest + "' (only UTC is supported)");
  if (d.month < 1 || d.month > 12 || d.day < 1 || d.day > 31 || d.hour < 0 || d.hour > 23 ||
      d.minute < 0 || d.minute > 59 || d.second < 0 || d.second >= 61)
    throw bad("have an invalid reference date");
  r.reference = d;
  return r;
}

struct ForcingReader::Impl {
  struct Slot {
    long record = -1;
    std::vector<double> data;  // on floes' grid, converted; NaN never over ocean
  };
  struct Variable {
    std::string name;
    int varid = -1;
    bool latlon = false;
    std::size_t src_ny = 0, src_nx = 0;
    // Regridding: four source points and weights per target cell (latlon only).
    std::vector<std::array<std::size_t, 4>> src;
    std::vector<std::array<double, 4>> w;
    std::vector<char> outside;  // target cell outside a regional source grid
    std::string src_extent;     // for messages
    double pack_scale = 1.0, pack_offset = 0.0;
    std::vector<double> fills;  // raw values that mean "missing"
    UnitConversion conv;
    std::string units_from, units_to;
    double land_value = 0.0;
    Slot slots[2];
    int next_slot = 0;
  };

  std::string path;
  int ncid = -1;
  const Grid* grid = nullptr;
  ForcingReaderOptions opt;
  Calendar cal = Calendar::Standard;
  CfTimeUnits tu;
  int time_dimid = -1;
  std::string time_name;
  std::vector<double> times;  // s after tu.reference
  double period = 0.0;        // cyclic: s
  DateTime first_date;
  std::vector<Variable> vars;
  std::vector<double> buffer;

  std::string var_context(const Variable& v) const { return path + ": variable '" + v.name + "'"; }
  std::string axis_text() const {
    return date_text(tu.reference, times.front(), cal) + " to " +
           date_text(tu.reference, times.back(), cal) + " (" + calendar_name(cal) + " calendar, " +
           std::to_string(times.size()) + " records)";
  }

  /// File time of model date d moved into year y (file calendar).
  double place(const DateTime& d, int y) const {
    const Calendar mc = opt.model_calendar;
    if (mc == cal && d.day <= days_in_month(y, d.month, cal)) {
      DateTime e = d;
      e.year = y;
      return seconds_between(tu.reference, e, cal);
    }
    // Keep the fraction of the calendar year.
    const DateTime jan{d.year, 1, 1, 0, 0, 0.0};
    const double f = seconds_between(jan, d, mc) / (year_days(d.year, mc) * 86400.0);
    const DateTime jan_y{y, 1, 1, 0, 0, 0.0};
    return seconds_between(tu.reference, jan_y, cal) + f * year_days(y, cal) * 86400.0;
  }

  double file_time(double t) const {
    const DateTime d = add_seconds(opt.model_start, t, opt.model_calendar);
    return place(d, d.year);
  }

  /// Time on the axis used for interpolation: cyclic files are wrapped into [t0, t0 + P).
  double axis_time(double t) const {
    if (!opt.cyclic) return file_time(t);
    const DateTime d = add_seconds(opt.model_start, t, opt.model_calendar);
    const double t0 = times.front();
    for (int y : {first_date.year, first_date.year + 1, first_date.year - 1}) {
      const double tc = place(d, y);
      if (tc >= t0 && tc < t0 + period) return tc;
    }
    double r = std::fmod(place(d, first_date.year) - t0, period);
    if (r < 0) r += period;
    return t0 + r;
  }

  [[noreturn]] void not_covered(const std::string& who, double t) const {
    const DateTime d = add_seconds(opt.model_start, t, opt.model_calendar);
    std::string fix = "give a file whose time axis covers the run";
    if (!opt.cyclic_key.empty()) fix += ", or set " + opt.cyclic_key + ": true for a climatology";
    throw InputError(who + ": no data for " + format_datetime(d) + " (model time " + fmt(t) +
                     " s, " + calendar_name(opt.model_calendar) + " calendar): the time axis '" +
                     time_name + "' covers " + axis_text() + "; " + fix);
  }

  /// Records k0, k1 and the weight of k1 for model time t.
  void bracket(const std::string& who, double t, long& k0, long& k1, double& w) const {
    const double tc = axis_time(t);
    const long n = static_cast<long>(times.size());
    if (n == 1) {
      if (!opt.cyclic && tc != times[0]) not_covered(who, t);
      k0 = k1 = 0;
      w = 0;
      return;
    }
    if (!opt.cyclic && (tc < times.front() || tc > times.back())) not_covered(who, t);
    long k =
        static_cast<long>(std::upper_bound(times.begin(), times.end(), tc) - times.begin()) - 1;
    if (k < 0) k = 0;  // cyclic: tc >= t0 by construction
    if (k < n - 1) {
      k0 = k;
      k1 = k + 1;
      w = (tc - times[k]) / (times[k + 1] - times[k]);
    } else if (opt.cyclic) {
      k0 = n - 1;
      k1 = 0;
      w = (tc - times.back()) / (times.front() + period - times.back());
    } else {
      k0 = n - 2;
      k1 = n - 1;
      w = 1.0;
    }
  }

  /// Record k of v on floes' grid, from the two-record cache or read; never evicts record
  /// `keep` (the other record of the interpolation in progress).
  const std::vector<double>& record(Variable& v, long k, long keep);
};

const std::vector<double>& ForcingReader::Impl::record(Variable& v, long k, long keep) {
  for (auto& s : v.slots)
    if (s.record == k) return s.data;
  if (v.slots[v.next_slot].record == keep && keep >= 0) v.next_slot = 1 - v.next_slot;
  Slot& s = v.slots[v.next_slot];
  v.next_slot = 1 - v.next_slot;
  const Grid& g = *grid;
  const std::size_t nsrc = v.src_ny * v.src_nx;
  buffer.resize(nsrc);
  const size_t start[3] = {static_cast<size_t>(k), 0, 0};
  const size_t count[3] = {1, v.src_ny, v.src_nx};
  const std::string when = date_text(tu.reference, times[k], cal);
  const int st = nc_get_vara_double(ncid, v.varid, start, count, buffer.data());
  if (st != NC_NOERR)
    throw InputError(var_context(v) + ": cannot read the record at " + when + ": " +
                     nc_strerror(st));
  for (double& x : buffer) {
    bool missing = std::isnan(x);
    for (double f : v.fills) missing = missing || x == f;
    x = missing ? std::numeric_limits<double>::quiet_NaN()
                : v.conv(v.pack_scale * x + v.pack_offset);
  }
  s.data.assign(g.size(), 0.0);
  for (int j = 0; j < g.ny(); ++j) {
    for (int i = 0; i < g.nx(); ++i) {
      const std::size_t c = g.index(i, j);
      double val = 0.0;
      if (!v.latlon) {
        val = buffer[c];
      } else if (v.outside[c]) {
        val = std::numeric_limits<double>::quiet_NaN();
      } else {
        for (int q = 0; q < 4; ++q)
          if (v.w[c][q] != 0.0) val += v.w[c][q] * buffer[v.src[c][q]];
      }
      if (std::isnan(val)) {
        if (g.is_ocean(c)) {
          throw InputError(var_context(v) + " at " + when + " (record " + std::to_string(k) +
                           " of '" + time_name +
                           "'): missing value (_FillValue, missing_value "
                           "or NaN) over the ocean cell (i, j) = (" +
                           std::to_string(i) + ", " + std::to_string(j) + ") at lat " +
                           fmt(g.lat()[c]) + ", lon " + fmt(g.lon()[c]) +
                           (v.latlon ? " (from the lat/lon points around it)" : "") +
                           "; the forcing must have a value over every ocean cell of the grid "
                           "(no fill is applied)");
        }
        val = v.land_value;
      }
      s.data[c] = val;
    }
  }
  s.record = k;
  return s.data;
}

ForcingReader::ForcingReader(const std::string& path, const Grid& grid,
                             const ForcingReaderOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  m.grid = &grid;
  m.opt = options;
  if (!std::filesystem::exists(path))
    throw InputError(path +
                     ": forcing file not found; check the path in the config (relative "
                     "paths are relative to the working directory)");
  int st = nc_open(path.c_str(), NC_NOWRITE, &m.ncid);
  if (st != NC_NOERR)
    throw InputError(path + ": cannot open as netCDF: " + std::string(nc_strerror(st)));

  // The time axis: the unlimited dimension, else a dimension named "time", else the first
  // 1D coordinate variable whose units are "<unit> since <date>".
  int nunlim = 0;
  int unlim[NC_MAX_DIMS];
  nc_inq_unlimdims(m.ncid, &nunlim, unlim);
  std::vector<int> candidates(unlim, unlim + nunlim);
  int tdim = -1;
  if (nc_inq_dimid(m.ncid, "time", &tdim) == NC_NOERR) candidates.push_back(tdim);
  int ndims = 0;
  nc_inq_ndims(m.ncid, &ndims);
  for (int d = 0; d < ndims; ++d) candidates.push_back(d);
  int time_var = -1;
  for (int d : candidates) {
    const int cv = coordinate_var(m.ncid, d);
    if (cv >= 0 && text_att(m.ncid, cv, "units").find(" since ") != std::string::npos) {
      m.time_dimid = d;
      time_var = cv;
      break;
    }
  }
  if (time_var < 0)
    throw InputError(path +
                     ": no CF time axis (a coordinate variable with units '<unit> since "
                     "<date>', e.g. time(time) with units 'days since 2000-01-01')");
  m.time_name = dim_name(m.ncid, m.time_dimid);
  const std::string ctx = path + ": variable '" + m.time_name + "'";
  m.tu = parse_cf_time_units(text_att(m.ncid, time_var, "units"), ctx);
  const std::string cal_text = lower(text_att(m.ncid, time_var, "calendar"));
  try {
    m.cal = parse_calendar(cal_text.empty() ? "standard" : cal_text);
  } catch (const Error&) {
    throw InputError(ctx + ": calendar '" + cal_text +
                     "' is not supported; use standard, gregorian, proleptic_gregorian, "
                     "noleap, 365_day or 360_day");
  }
  const size_t nt = dim_len(m.ncid, m.time_dimid);
  if (nt == 0) throw InputError(ctx + ": the time axis has no records");
  m.times = read_1d(m.ncid, time_var, nt, path, "the time axis '" + m.time_name + "'");
  for (size_t k = 0; k < nt; ++k) {
    if (!std::isfinite(m.times[k]))
      throw InputError(ctx + ": time record " + std::to_string(k) + " is not a number");
    m.times[k] *= m.tu.scale;
    if (k > 0 && !(m.times[k] > m.times[k - 1]))
      throw InputError(ctx + ": times must increase; record " + std::to_string(k) + " (" +
                       date_text(m.tu.reference, m.times[k], m.cal) + ") is not after record " +
                       std::to_string(k - 1));
  }
  m.first_date = add_seconds(m.tu.reference, m.times.front(), m.cal);
  if (m.opt.cyclic) {
    DateTime next = m.first_date;
    next.year += 1;
    if (next.day > days_in_month(next.year, next.month, m.cal))
      next.day = days_in_month(next.year, next.month, m.cal);
    m.period = seconds_between(m.first_date, next, m.cal);
    if (m.times.back() - m.times.front() >= m.period)
      throw InputError(ctx + ": a cyclic file holds at most one year (" + fmt(m.period / 86400.0) +
                       " days in the " + calendar_name(m.cal) +
                       " calendar) from its first record, but it covers " + m.axis_text() +
                       "; cut it to one year or set " +
                       (m.opt.cyclic_key.empty() ? std::string("cyclic") : m.opt.cyclic_key) +
                       ": false");
  }
}

ForcingReader::~ForcingReader() {
  if (impl_ && impl_->ncid >= 0) nc_close(impl_->ncid);
}

int ForcingReader::add_variable(const std::string& name, const std::string& units,
                                double land_value) {
  Impl& m = *impl_;
  const Grid& g = *m.grid;
  Impl::Variable v;
  v.name = name;
  v.land_value = land_value;
  v.units_to = units;
  const std::string ctx = m.path + ": variable '" + name + "'";
  if (nc_inq_varid(m.ncid, name.c_str(), &v.varid) != NC_NOERR) {
    std::string have;
    int nvars = 0;
    nc_inq_nvars(m.ncid, &nvars);
    for (int k = 0; k < nvars; ++k) {
      char n[NC_MAX_NAME + 1] = {0};
      nc_inq_varname(m.ncid, k, n);
      have += (have.empty() ? "" : ", ") + std::string(n);
    }
    throw InputError(ctx + " not found (the file has: " + have +
                     "); map the variable name in the config or fix the file");
  }
  int nd = 0;
  nc_inq_varndims(m.ncid, v.varid, &nd);
  std::vector<int> dims(std::max(nd, 1));
  nc_inq_vardimid(m.ncid, v.varid, dims.data());
  std::string shape = "(";
  for (int k = 0; k < nd; ++k)
    shape += (k ? ", " : "") + dim_name(m.ncid, dims[k]) + "=" +
             std::to_string(dim_len(m.ncid, dims[k]));
  shape += ")";
  const std::string expected = "; expected (" + m.time_name +
                               ", y, x) on floes' grid with (y, x) = (" + std::to_string(g.ny()) +
                               ", " + std::to_string(g.nx()) + "), or (" + m.time_name +
                               ", lat, lon) with 1D latitude and longitude coordinates";
  if (nd != 3 || dims[0] != m.time_dimid)
    throw InputError(ctx + " has the wrong dimensions " + shape + expected);
  v.src_ny = dim_len(m.ncid, dims[1]);
  v.src_nx = dim_len(m.ncid, dims[2]);
  const int cy = coordinate_var(m.ncid, dims[1]);
  const int cx = coordinate_var(m.ncid, dims[2]);
  const std::string ny_name = dim_name(m.ncid, dims[1]), nx_name = dim_name(m.ncid, dims[2]);
  v.latlon =
      cy >= 0 && cx >= 0 && is_latitude(m.ncid, cy, ny_name) && is_longitude(m.ncid, cx, nx_name);
  if (!v.latlon &&
      (v.src_ny != static_cast<size_t>(g.ny()) || v.src_nx != static_cast<size_t>(g.nx())))
    throw InputError(ctx + " has the wrong dimensions " + shape + expected);

  if (v.latlon) {
    // Bilinear weights in (lat, lon) at floes' cell centres.
    std::vector<double> lat = read_1d(m.ncid, cy, v.src_ny, m.path, "latitude '" + ny_name + "'");
    std::vector<double> lon = read_1d(m.ncid, cx, v.src_nx, m.path, "longitude '" + nx_name + "'");
    const auto ascending = [&](std::vector<double>& c, std::vector<std::size_t>& idx,
                               const std::string& what) {
      idx.resize(c.size());
      for (std::size_t k = 0; k < c.size(); ++k) idx[k] = k;
      if (c.size() >= 2 && c.front() > c.back()) {
        std::reverse(c.begin(), c.end());
        std::reverse(idx.begin(), idx.end());
      }
      for (std::size_t k = 1; k < c.size(); ++k)
        if (!(c[k] > c[k - 1]))
          throw InputError(m.path + ": coordinate '" + what + "' of variable '" + name +
                           "' is not strictly monotonic");
      if (c.size() < 2)
        throw InputError(m.path + ": coordinate '" + what + "' of variable '" + name +
                         "' needs at least two points for bilinear interpolation");
    };
    std::vector<std::size_t> ilat, ilon;
    ascending(lat, ilat, ny_name);
    ascending(lon, ilon, nx_name);
    const double span = lon.back() - lon.front();
    if (span >= 360.0 + 1e-9)
      throw InputError(m.path + ": longitude '" + nx_name + "' spans more than 360 degrees");
    const double gap = lon.front() + 360.0 - lon.back();
    const double mean_step = span / static_cast<double>(lon.size() - 1);
    const bool global = gap > 0 && gap <= 1.5 * mean_step + 1e-9;
    v.src_extent = "lat " + fmt(lat.front()) + " to " + fmt(lat.back()) + ", lon " +
                   fmt(lon.front()) + " to " + fmt(lon.back()) + (global ? " (global)" : "");
    v.src.resize(g.size());
    v.w.resize(g.size());
    v.outside.assign(g.size(), 0);
    for (std::size_t c = 0; c < g.size(); ++c) {
      std::size_t kj = 0, ki0 = 0, ki1 = 0;
      double wj = 0, wi = 0;
      bool ok = find_interval(lat, g.lat()[c], kj, wj);
      // Polar caps of a global grid: a cell poleward of the last latitude row, when that row
      // lies within 1.5 spacings of the pole (Gaussian grids such as JRA55-do's have no row
      // at the pole), takes the values of the last row, interpolated in longitude.
      if (!ok && global) {
        const double lt = g.lat()[c];
        const std::size_t n = lat.size();
        if (lt > lat.back() && 90.0 - lat.back() <= 1.5 * (lat[n - 1] - lat[n - 2]) + 1e-9) {
          ok = true;
          kj = n - 2;
          wj = 1.0;
        } else if (lt < lat.front() && lat.front() + 90.0 <= 1.5 * (lat[1] - lat[0]) + 1e-9) {
          ok = true;
          kj = 0;
          wj = 0.0;
        }
      }
      // Longitude of the cell moved into [lon.front(), lon.front() + 360).
      double x = std::fmod(g.lon()[c] - lon.front(), 360.0);
      if (x < 0) x += 360.0;
      x += lon.front();
      std::size_t ki = 0;
      if (ok && find_interval(lon, x, ki, wi)) {
        ki0 = ki;
        ki1 = ki + 1;
      } else if (ok && global && x > lon.back()) {  // across the wrap: last -> first + 360
        ki0 = lon.size() - 1;
        ki1 = 0;
        wi = (x - lon.back()) / gap;
      } else {
        ok = false;
      }
      if (!ok) {
        v.outside[c] = 1;
        if (g.is_ocean(c))
          throw InputError(ctx + ": the ocean cell (i, j) = (" + std::to_string(c % g.nx()) + ", " +
                           std::to_string(c / g.nx()) + ") at lat " + fmt(g.lat()[c]) + ", lon " +
                           fmt(g.lon()[c]) + " lies outside its lat/lon grid (" + v.src_extent +
                           "); give forcing that covers the whole grid");
        continue;
      }
      const std::size_t j0 = ilat[kj], j1 = ilat[kj + 1];
      const std::size_t i0 = ilon[ki0], i1 = ilon[ki1];
      v.src[c] = {j0 * v.src_nx + i0, j0 * v.src_nx + i1, j1 * v.src_nx + i0, j1 * v.src_nx + i1};
      v.w[c] = {(1 - wj) * (1 - wi), (1 - wj) * wi, wj * (1 - wi), wj * wi};
    }
  }

  // Packing and missing values.
  std::vector<double> a;
  if (double_att(m.ncid, v.varid, "scale_factor", a)) v.pack_scale = a[0];
  if (double_att(m.ncid, v.varid, "add_offset", a)) v.pack_offset = a[0];
  bool have_fill = false;
  if (double_att(m.ncid, v.varid, "_FillValue", a)) {
    v.fills.insert(v.fills.end(), a.begin(), a.end());
    have_fill = true;
  }
  if (double_att(m.ncid, v.varid, "missing_value", a)) {
    v.fills.insert(v.fills.end(), a.begin(), a.end());
    have_fill = true;
  }
  if (!have_fill) {
    nc_type t;
    nc_inq_vartype(m.ncid, v.varid, &t);
    if (t == NC_FLOAT) v.fills.push_back(static_cast<double>(NC_FILL_FLOAT));
    if (t == NC_DOUBLE) v.fills.push_back(NC_FILL_DOUBLE);
  }

  // Units: the units attribute, converted with UDUNITS-2.
  std::string from = text_att(m.ncid, v.varid, "units");
  if (from.empty())
    throw InputError(ctx + " has no units attribute; add one (e.g. ncatted -a units," + name +
                     ",c,c,'" + units + "' " + m.path + ")");
  v.units_from = from;
  const std::string lf = lower(from);
  if (lf == "psu" || lf == "practical_salinity_unit" || lf == "practical_salinity_units" ||
      lf == "pss-78")
    from = "1e-3";
  if (units_convertible(from, units)) {
    v.conv = unit_conversion(from, units, ctx);
  } else if (units_convertible(from, "m s-1") && units_convertible("kg m-2 s-1", units)) {
    // Water-equivalent rate: depth of water per time times the density of fresh water.
    const UnitConversion to_speed = unit_conversion(from, "m s-1", ctx);
    const UnitConversion to_target = unit_conversion("kg m-2 s-1", units, ctx);
    v.conv.scale = to_target.scale * kRhoFreshWater * to_speed.scale;
    v.conv.offset = to_target.scale * kRhoFreshWater * to_speed.offset + to_target.offset;
  } else {
    throw InputError(ctx + " has units '" + v.units_from + "', which do not convert to '" + units +
                     "'; fix the units attribute or map another variable in the config");
  }
  m.vars.push_back(std::move(v));
  return static_cast<int>(m.vars.size()) - 1;
}

void ForcingReader::values(int var, double t, std::vector<double>& out) {
  Impl& m = *impl_;
  Impl::Variable& v = m.vars.at(static_cast<std::size_t>(var));
  long k0 = 0, k1 = 0;
  double w = 0;
  m.bracket(m.var_context(v), t, k0, k1, w);
  const std::vector<double>& a = m.record(v, k0, -1);
  if (w == 0.0) {
    out = a;
    return;
  }
  const std::vector<double>& b = m.record(v, k1, k0);
  out.resize(a.size());
  for (std::size_t c = 0; c < a.size(); ++c) out[c] = (1.0 - w) * a[c] + w * b[c];
}

void ForcingReader::check_coverage(double t0, double t1) const {
  const Impl& m = *impl_;
  if (m.opt.cyclic) return;
  const std::string who = m.vars.empty() ? m.path : m.var_context(m.vars.front());
  for (double t : {t0, t1}) {
    const double ft = m.file_time(t);
    if (ft < m.times.front() || ft > m.times.back()) m.not_covered(who, t);
  }
}

double ForcingReader::file_time(double t) const {
  return impl_->file_time(t);
}
const std::string& ForcingReader::path() const {
  return impl_->path;
}
Calendar ForcingReader::file_calendar() const {
  return impl_->cal;
}
std::size_t ForcingReader::record_count() const {
  return impl_->times.size();
}
bool ForcingReader::regridded(int var) const {
  return impl_->vars.at(static_cast<std::size_t>(var)).latlon;
}

}  // namespace floes
