#include "io/history_writer.hpp"

#include <netcdf.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <span>
#include <sstream>

#include "core/config.hpp"
#include "core/error.hpp"
#include "grid/nc_util.hpp"

#ifndef FLOES_VERSION
#define FLOES_VERSION "unknown"
#endif

namespace floes {

namespace {

constexpr float kFill = 1.0e20f;

std::string default_source() {
  return std::string("floes ") + FLOES_VERSION + " discrete-element sea-ice model";
}

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string cell_methods(const VariableMeta& v, bool snapshot) {
  const std::string tm = snapshot ? "time: point" : "time: mean";
  if (v.scalar) return "area: sum " + tm;
  if (v.over_ice)
    return snapshot ? "area: mean where sea_ice time: point" : "area: time: mean where sea_ice";
  return "area: mean where sea " + tm;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : text) {
    if (ch == ',' || ch == ' ' || ch == '\t') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

void put_common_globals(int ncid, const OutputMetadata& m, const std::string& path) {
  nc::put_text(ncid, NC_GLOBAL, "Conventions", "CF-1.8", path);
  nc::put_text(ncid, NC_GLOBAL, "title", m.title, path);
  nc::put_text(ncid, NC_GLOBAL, "source", m.source.empty() ? default_source() : m.source, path);
  nc::put_text(ncid, NC_GLOBAL, "institution", "floes developers", path);
  nc::put_text(ncid, NC_GLOBAL, "realm", "seaIce", path);
  nc::put_text(ncid, NC_GLOBAL, "floes_version", FLOES_VERSION, path);
  nc::put_text(ncid, NC_GLOBAL, "history", now_utc() + " written by floes " + FLOES_VERSION, path);
  nc::put_text(ncid, NC_GLOBAL, "reference_date", format_datetime(m.reference_date), path);
  nc::put_text(ncid, NC_GLOBAL, "calendar", calendar_name(m.calendar), path);
  nc::put_text(ncid, NC_GLOBAL, "config", m.config_text.empty() ? "(none)" : m.config_text, path);
}

std::string time_units(const DateTime& ref) {
  return "seconds since " + format_datetime(ref);
}

}  // namespace

// ---- catalogue --------------------------------------------------------------------------------

const std::vector<VariableMeta>& history_catalogue() {
  static const std::vector<VariableMeta> cat = {
      {"siconc", "sea_ice_area_fraction", "Sea-Ice Area Percentage (Ocean Grid)", "%", false,
       false},
      {"sithick", "sea_ice_thickness", "Sea-Ice Thickness", "m", true, false},
      {"sivol", "sea_ice_thickness", "Sea-Ice Volume per Area", "m", false, false},
      {"simass", "sea_ice_amount", "Sea-Ice Mass per Area", "kg m-2", false, false},
      {"sisnthick", "surface_snow_thickness", "Snow Thickness", "m", true, false},
      {"siu", "sea_ice_x_velocity", "X-Component of Sea-Ice Velocity", "m s-1", true, false},
      {"siv", "sea_ice_y_velocity", "Y-Component of Sea-Ice Velocity", "m s-1", true, false},
      {"sispeed", "sea_ice_speed", "Sea-Ice Speed", "m s-1", true, false},
      {"sistrxdtop", "surface_downward_x_stress", "X-Component of Atmospheric Stress on Sea Ice",
       "N m-2", true, false},
      {"sistrydtop", "surface_downward_y_stress", "Y-Component of Atmospheric Stress on Sea Ice",
       "N m-2", true, false},
      {"sistrxubot", "upward_x_stress_at_sea_ice_base", "X-Component of Ocean Stress on Sea Ice",
       "N m-2", true, false},
      {"sistryubot", "upward_y_stress_at_sea_ice_base", "Y-Component of Ocean Stress on Sea Ice",
       "N m-2", true, false},
      {"sidivvel", "divergence_of_sea_ice_velocity", "Divergence of the Sea-Ice Velocity Field",
       "s-1", true, false},
      {"sicompstren", "compressive_strength_of_sea_ice", "Compressive Sea Ice Strength", "N m-1",
       true, false},
      {"sitemptop", "sea_ice_surface_temperature", "Surface Temperature of Sea Ice", "K", true,
       false},
      {"sidmassgrowthbot", "tendency_of_sea_ice_amount_due_to_congelation_ice_accumulation",
       "Sea-Ice Mass Change Through Basal Growth", "kg m-2 s-1", false, false},
      {"sidmassgrowthwat", "tendency_of_sea_ice_amount_due_to_frazil_ice_accumulation_in_leads",
       "Sea-Ice Mass Change Through Growth in Supercooled Open Water (Frazil)", "kg m-2 s-1", false,
       false},
      {"sidmassmelttop", "tendency_of_sea_ice_amount_due_to_surface_melting",
       "Sea-Ice Mass Change Through Surface Melting", "kg m-2 s-1", false, false},
      {"sidmassmeltbot", "tendency_of_sea_ice_amount_due_to_basal_melting",
       "Sea-Ice Mass Change Through Bottom Melting", "kg m-2 s-1", false, false},
      {"sidmasslat", "tendency_of_sea_ice_amount_due_to_lateral_melting",
       "Sea-Ice Mass Change Through Lateral Melting", "kg m-2 s-1", false, false},
      {"sidmasssi", "tendency_of_sea_ice_amount_due_to_conversion_of_snow_to_sea_ice",
       "Sea-Ice Mass Change Through Snow-to-Ice Conversion", "kg m-2 s-1", false, false},
      {"siarean", "sea_ice_area", "Sea-Ice Area North", "1e6 km2", false, true},
      {"siareas", "sea_ice_area", "Sea-Ice Area South", "1e6 km2", false, true},
      {"sivoln", "sea_ice_volume", "Sea-Ice Volume North", "1e3 km3", false, true},
      {"sivols", "sea_ice_volume", "Sea-Ice Volume South", "1e3 km3", false, true},
      {"siextentn", "sea_ice_extent", "Sea-Ice Extent North", "1e6 km2", false, true},
      {"siextents", "sea_ice_extent", "Sea-Ice Extent South", "1e6 km2", false, true},
      {"floes_element_area", "", "Total ice area of the elements mapped to the grid", "m2", false,
       true},
      {"floes_clipped_area", "",
       "Ice area removed by capping the concentration at 100 % (element area minus grid area)",
       "m2", false, true},
  };
  return cat;
}

const VariableMeta* find_history_variable(const std::string& name) {
  for (const auto& v : history_catalogue())
    if (v.name == name) return &v;
  return nullptr;
}

// ---- configuration ----------------------------------------------------------------------------

void declare_io_config(Schema& s) {
  s.add_string("io.output_dir", "output", "folder for history and element snapshot files");
  s.add_string("io.title", "floes sea-ice run", "title global attribute of the output files");
  s.add_bool("io.history.enabled", true, "write gridded SIMIP history files");
  s.add_double("io.history.interval", 86400.0, "s", 1e-6, {},
               "output interval: time means (or snapshots) over this interval");
  s.add_choice("io.history.mode", "mean", {"mean", "snapshot"},
               "mean: time means with time_bnds; snapshot: instantaneous values at interval ends");
  s.add_choice("io.history.split", "none", {"none", "month", "year"},
               "one history file for the run, or one per month or per year");
  s.add_string("io.history.fields", "all",
               "gridded fields to write, comma-separated SIMIP names (e.g. 'siconc, sithick'), "
               "or 'all' for every field the model provides");
  s.add_string("io.history.prefix", "floes_history", "history file name prefix");
  s.add_bool("io.elements.enabled", false, "write per-element snapshots");
  s.add_double("io.elements.interval", 86400.0, "s", 1e-6, {}, "element snapshot interval");
  s.add_string("io.elements.prefix", "floes_elements", "element snapshot file name prefix");
}

namespace {
OutputMetadata metadata_from_config(const Config& c) {
  OutputMetadata m;
  m.title = c.get_string("io.title");
  m.config_text = c.to_yaml(false);
  if (c.schema().find("run.start")) {
    try {
      m.reference_date = parse_datetime(c.get_string("run.start"));
    } catch (const Error& e) {
      c.fail("run.start", e.what());
    }
  }
  if (c.schema().find("run.calendar")) m.calendar = parse_calendar(c.get_string("run.calendar"));
  return m;
}
}  // namespace

HistoryParams history_params_from_config(const Config& c) {
  HistoryParams p;
  p.enabled = c.get_bool("io.history.enabled");
  p.output_dir = c.get_string("io.output_dir");
  p.prefix = c.get_string("io.history.prefix");
  p.interval = c.get_double("io.history.interval");
  p.snapshot = c.get_string("io.history.mode") == "snapshot";
  p.split = c.get_string("io.history.split");
  const auto list = split_list(c.get_string("io.history.fields"));
  if (!(list.size() == 1 && list[0] == "all")) {
    for (const auto& name : list) {
      const VariableMeta* v = find_history_variable(name);
      if (!v) {
        std::string names;
        for (const auto& m : history_catalogue())
          if (!m.scalar) names += (names.empty() ? "" : ", ") + m.name;
        c.fail("io.history.fields", "unknown field '" + name + "'; the fields are: " + names);
      }
      if (!v->scalar) p.fields.push_back(name);
    }
  }
  p.meta = metadata_from_config(c);
  return p;
}

ElementSnapshotParams element_snapshot_params_from_config(const Config& c, bool& enabled) {
  ElementSnapshotParams p;
  enabled = c.get_bool("io.elements.enabled");
  p.path = (std::filesystem::path(c.get_string("io.output_dir")) /
            (c.get_string("io.elements.prefix") + ".nc"))
               .string();
  p.interval = c.get_double("io.elements.interval");
  p.meta = metadata_from_config(c);
  return p;
}

// ---- HistoryWriter ----------------------------------------------------------------------------

struct HistoryWriter::Accumulator {
  std::map<std::string, std::vector<double>> sum, wsum, last;
  std::map<std::string, double> ssum, slast;
  std::vector<double> last_conc;  // siconc of the latest step (%), for snapshots
  double total_w = 0.0;
  void clear() {
    for (auto& [k, v] : sum) std::fill(v.begin(), v.end(), 0.0);
    for (auto& [k, v] : wsum) std::fill(v.begin(), v.end(), 0.0);
    for (auto& [k, v] : ssum) v = 0.0;
    total_w = 0.0;
  }
};

HistoryWriter::HistoryWriter(const Grid& grid, HistoryParams params)
    : grid_(grid), p_(std::move(params)), acc_(std::make_unique<Accumulator>()) {
  if (!(p_.interval > 0.0) || !std::isfinite(p_.interval))
    throw ConfigError("io.history.interval must be a positive number of seconds");
  if (p_.split != "none" && p_.split != "month" && p_.split != "year")
    throw ConfigError("io.history.split must be none, month or year (got '" + p_.split + "')");
  for (const auto& name : p_.fields) {
    bool known = find_history_variable(name) != nullptr;
    for (const auto& v : p_.extra_variables) known = known || v.name == name;
    if (!known)
      throw ConfigError("io.history.fields: unknown field '" + name +
                        "' (no metadata; see history_catalogue())");
  }
  for (double lat : grid_.lat()) {
    if (lat >= 0.0) has_north_ = true;
    if (lat < 0.0) has_south_ = true;
  }
}

HistoryWriter::~HistoryWriter() {
  if (ncid_ >= 0) nc_close(ncid_);  // left under the temporary name: not a complete file
}

void HistoryWriter::check_fields(const GriddedFields& step) {
  const auto meta_of = [&](const std::string& name) -> const VariableMeta* {
    for (const auto& v : p_.extra_variables)
      if (v.name == name) return &v;
    return find_history_variable(name);
  };
  if (p_.fields.empty()) {
    for (const auto& v : history_catalogue())
      if (!v.scalar && step.fields.count(v.name)) vars_.push_back(v);
    for (const auto& v : p_.extra_variables)
      if (!v.scalar && step.fields.count(v.name)) vars_.push_back(v);
  } else {
    for (const auto& name : p_.fields) {
      if (!step.fields.count(name))
        throw Error("history output: field '" + name +
                    "' is listed in io.history.fields but the model does not provide it in this "
                    "run; remove it from io.history.fields");
      vars_.push_back(*meta_of(name));
    }
  }
  bool need_conc = false;
  for (const auto& v : vars_) need_conc = need_conc || v.over_ice;
  if (need_conc && !step.fields.count("siconc"))
    throw Error("history output: over-ice fields are weighted by siconc, which the step lacks");
  if (step.fields.count("siconc")) {
    if (has_north_) {
      vars_.push_back(*find_history_variable("siarean"));
      vars_.push_back(*find_history_variable("siextentn"));
    }
    if (has_south_) {
      vars_.push_back(*find_history_variable("siareas"));
      vars_.push_back(*find_history_variable("siextents"));
    }
  }
  if (step.fields.count("sivol")) {
    if (has_north_) vars_.push_back(*find_history_variable("sivoln"));
    if (has_south_) vars_.push_back(*find_history_variable("sivols"));
  }
  for (const auto& [name, value] : step.scalars) {
    const VariableMeta* m = meta_of(name);
    if (!m || !m->scalar)
      throw Error("history output: scalar '" + name +
                  "' has no metadata; add it to HistoryParams::extra_variables");
    vars_.push_back(*m);
  }
  for (const auto& v : vars_) {
    if (v.scalar) {
      acc_->ssum[v.name] = 0.0;
    } else {
      acc_->sum[v.name].assign(grid_.size(), 0.0);
      acc_->wsum[v.name].assign(grid_.size(), 0.0);
    }
  }
}

void HistoryWriter::accumulate(const GriddedFields& step, double w) {
  const std::size_t n = grid_.size();
  const std::vector<double>* conc = nullptr;
  if (auto it = step.fields.find("siconc"); it != step.fields.end()) conc = &it->second;
  // Global series of this step: SIMIP units 1e6 km2 = 1e12 m2 and 1e3 km3 = 1e12 m3.
  std::map<std::string, double> scal = step.scalars;
  if (conc) {
    double an = 0, as = 0, en = 0, es = 0;
    for (std::size_t c = 0; c < n; ++c) {
      const double f = (*conc)[c];
      if (!grid_.is_ocean(c) || !std::isfinite(f)) continue;
      const double a = grid_.cell_area(c);
      const bool north = grid_.lat()[c] >= 0.0;
      (north ? an : as) += 0.01 * f * a;
      if (f >= 15.0) (north ? en : es) += a;
    }
    scal["siarean"] = an * 1e-12;
    scal["siareas"] = as * 1e-12;
    scal["siextentn"] = en * 1e-12;
    scal["siextents"] = es * 1e-12;
  }
  if (auto it = step.fields.find("sivol"); it != step.fields.end()) {
    double vn = 0, vs = 0;
    for (std::size_t c = 0; c < n; ++c) {
      const double h = it->second[c];
      if (!grid_.is_ocean(c) || !std::isfinite(h)) continue;
      (grid_.lat()[c] >= 0.0 ? vn : vs) += h * grid_.cell_area(c);
    }
    scal["sivoln"] = vn * 1e-12;
    scal["sivols"] = vs * 1e-12;
  }
  for (const auto& v : vars_) {
    if (v.scalar) {
      const auto it = scal.find(v.name);
      if (it == scal.end())
        throw Error("history output: scalar '" + v.name + "' missing from this step");
      acc_->ssum[v.name] += w * it->second;
      acc_->slast[v.name] = it->second;
      continue;
    }
    const auto it = step.fields.find(v.name);
    if (it == step.fields.end())
      throw Error("history output: field '" + v.name +
                  "' was handed in the first step but is missing from the step ending at t = " +
                  std::to_string(step.time) + " s");
    const std::vector<double>& f = it->second;
    if (f.size() != n)
      throw Error("history output: field '" + v.name + "' has " + std::to_string(f.size()) +
                  " values, the grid has " + std::to_string(n) + " cells");
    auto& s = acc_->sum[v.name];
    auto& ws = acc_->wsum[v.name];
    for (std::size_t c = 0; c < n; ++c) {
      if (!std::isfinite(f[c])) continue;
      double wc = w;
      if (v.over_ice) {
        const double a = conc ? 0.01 * (*conc)[c] : 0.0;
        if (!(a > 0.0)) continue;
        wc *= a;
      }
      s[c] += wc * f[c];
      ws[c] += wc;
    }
    acc_->last[v.name] = f;
  }
  if (conc) acc_->last_conc = *conc;
  acc_->total_w += w;
}

void HistoryWriter::add_step(const GriddedFields& step) {
  if (!(step.dt > 0.0) || !std::isfinite(step.dt) || !std::isfinite(step.time))
    throw Error("history output: step length must be > 0 s and time finite (got dt = " +
                std::to_string(step.dt) + " s, time = " + std::to_string(step.time) + " s)");
  const double tol = 1e-9 * p_.interval;
  double t0 = step.time - step.dt;
  const double t1 = step.time;
  if (!started_) {
    check_fields(step);
    started_ = true;
    cur_start_ = t0;
    cur_end_ = (std::floor(t0 / p_.interval + 1e-9) + 1.0) * p_.interval;
  } else if (t0 < cur_start_ - tol) {
    throw Error(
        "history output: steps must advance in time (step starting at t = " + std::to_string(t0) +
        " s is before the open interval at " + std::to_string(cur_start_) + " s)");
  }
  while (true) {
    const double seg_end = std::min(t1, cur_end_);
    const double w = seg_end - t0;
    if (w > tol) accumulate(step, w);
    if (t1 >= cur_end_ - tol) {
      write_record(cur_start_, cur_end_);
      cur_start_ = cur_end_;
      cur_end_ += p_.interval;
      t0 = seg_end;
      if (t1 - t0 <= tol) break;
    } else {
      break;
    }
  }
}

std::string HistoryWriter::path_for(double t) const {
  std::string name = p_.prefix;
  if (p_.split != "none") {
    const DateTime c = add_seconds(p_.meta.reference_date, t, p_.meta.calendar);
    char buf[32];
    if (p_.split == "month")
      std::snprintf(buf, sizeof buf, "_%04d-%02d", c.year, c.month);
    else
      std::snprintf(buf, sizeof buf, "_%04d", c.year);
    name += buf;
  }
  return (std::filesystem::path(p_.output_dir) / (name + ".nc")).string();
}

std::string HistoryWriter::current_path() const {
  return ncid_ >= 0 ? open_path_ : path_for(cur_start_);
}

void HistoryWriter::open_file(const std::string& path) {
  ncid_ = nc::create_temporary(path);
  open_path_ = path;
  record_ = 0;
  varid_.clear();
  const std::string tmp = nc::temporary_name(path);
  const int id = ncid_;
  const int nx = grid_.nx(), ny = grid_.ny();
  int dt, db, dx, dy, dv;
  nc::check(nc_def_dim(id, "time", NC_UNLIMITED, &dt), tmp, "defining dimension time");
  nc::check(nc_def_dim(id, "bnds", 2, &db), tmp, "defining dimension bnds");
  nc::check(nc_def_dim(id, "y", ny, &dy), tmp, "defining dimension y");
  nc::check(nc_def_dim(id, "x", nx, &dx), tmp, "defining dimension x");
  nc::check(nc_def_dim(id, "nv4", 4, &dv), tmp, "defining dimension nv4");
  const auto def = [&](const char* name, nc_type type, std::vector<int> dims) {
    int v;
    nc::check(nc_def_var(id, name, type, static_cast<int>(dims.size()), dims.data(), &v), tmp,
              std::string("defining variable '") + name + "'");
    varid_[name] = v;
    return v;
  };
  const int vt = def("time", NC_DOUBLE, {dt});
  time_id_ = vt;
  nc::put_text(id, vt, "standard_name", "time", tmp);
  nc::put_text(id, vt, "long_name", "time", tmp);
  nc::put_text(id, vt, "units", time_units(p_.meta.reference_date), tmp);
  nc::put_text(id, vt, "calendar", calendar_name(p_.meta.calendar), tmp);
  nc::put_text(id, vt, "axis", "T", tmp);
  bnds_id_ = -1;
  if (!p_.snapshot) {
    nc::put_text(id, vt, "bounds", "time_bnds", tmp);
    bnds_id_ = def("time_bnds", NC_DOUBLE, {dt, db});
  }
  const int vx = def("x", NC_DOUBLE, {dx});
  nc::put_text(id, vx, "standard_name", "projection_x_coordinate", tmp);
  nc::put_text(id, vx, "long_name", "x coordinate of cell centres in the model plane", tmp);
  nc::put_text(id, vx, "units", "m", tmp);
  nc::put_text(id, vx, "axis", "X", tmp);
  const int vy = def("y", NC_DOUBLE, {dy});
  nc::put_text(id, vy, "standard_name", "projection_y_coordinate", tmp);
  nc::put_text(id, vy, "long_name", "y coordinate of cell centres in the model plane", tmp);
  nc::put_text(id, vy, "units", "m", tmp);
  nc::put_text(id, vy, "axis", "Y", tmp);
  const int vlat = def("lat", NC_DOUBLE, {dy, dx});
  nc::put_text(id, vlat, "standard_name", "latitude", tmp);
  nc::put_text(id, vlat, "units", "degrees_north", tmp);
  nc::put_text(id, vlat, "bounds", "lat_bnds", tmp);
  const int vlon = def("lon", NC_DOUBLE, {dy, dx});
  nc::put_text(id, vlon, "standard_name", "longitude", tmp);
  nc::put_text(id, vlon, "units", "degrees_east", tmp);
  nc::put_text(id, vlon, "bounds", "lon_bnds", tmp);
  def("lat_bnds", NC_DOUBLE, {dy, dx, dv});
  def("lon_bnds", NC_DOUBLE, {dy, dx, dv});
  const int va = def("areacello", NC_DOUBLE, {dy, dx});
  nc::put_text(id, va, "standard_name", "cell_area", tmp);
  nc::put_text(id, va, "long_name", "Grid-Cell Area (projected plane)", tmp);
  nc::put_text(id, va, "units", "m2", tmp);
  nc::put_text(id, va, "coordinates", "lat lon", tmp);
  const int vm = def("sftof", NC_DOUBLE, {dy, dx});
  nc::put_text(id, vm, "standard_name", "sea_area_fraction", tmp);
  nc::put_text(id, vm, "long_name", "Sea Area Percentage (ocean mask: 100 ocean, 0 land)", tmp);
  nc::put_text(id, vm, "units", "%", tmp);
  nc::put_text(id, vm, "coordinates", "lat lon", tmp);
  const int vmask = def("mask", NC_BYTE, {dy, dx});
  nc::put_text(id, vmask, "long_name", "ocean mask (1 = ocean, 0 = land)", tmp);
  const signed char flags[2] = {0, 1};
  nc::check(nc_put_att_schar(id, vmask, "flag_values", NC_BYTE, 2, flags), tmp, "flag_values");
  nc::put_text(id, vmask, "flag_meanings", "land ocean", tmp);
  nc::put_text(id, vmask, "coordinates", "lat lon", tmp);
  const ProjectionParams& pr = grid_.projection();
  const bool polar = pr.kind != Projection::Plane;
  if (polar) {
    const int vc = def("crs", NC_INT, {});
    const bool north = pr.kind == Projection::NorthPolarStereographic;
    nc::put_text(id, vc, "grid_mapping_name", "polar_stereographic", tmp);
    nc::put_double(id, vc, "latitude_of_projection_origin", north ? 90.0 : -90.0, tmp);
    nc::put_double(id, vc, "straight_vertical_longitude_from_pole", pr.central_lon_deg, tmp);
    nc::put_double(id, vc, "standard_parallel",
                   north ? std::abs(pr.true_scale_lat_deg) : -std::abs(pr.true_scale_lat_deg), tmp);
    nc::put_double(id, vc, "false_easting", pr.pole_x, tmp);
    nc::put_double(id, vc, "false_northing", pr.pole_y, tmp);
    nc::put_double(id, vc, "earth_radius", pr.earth_radius, tmp);
  }
  const float fill = kFill;
  for (const auto& v : vars_) {
    int var;
    if (v.scalar) {
      var = def(v.name.c_str(), NC_DOUBLE, {dt});
      const double dfill = kFill;
      nc::check(nc_def_var_fill(id, var, 0, &dfill), tmp, "fill value of " + v.name);
    } else {
      var = def(v.name.c_str(), NC_FLOAT, {dt, dy, dx});
      nc::check(nc_def_var_fill(id, var, 0, &fill), tmp, "fill value of " + v.name);
      nc::check(nc_put_att_float(id, var, "missing_value", NC_FLOAT, 1, &fill), tmp,
                "missing_value of " + v.name);
      nc::check(nc_def_var_deflate(id, var, 1, 1, 1), tmp, "compression of " + v.name);
      nc::put_text(id, var, "coordinates", "lat lon", tmp);
      nc::put_text(id, var, "cell_measures", "area: areacello", tmp);
      if (polar) nc::put_text(id, var, "grid_mapping", "crs", tmp);
    }
    if (!v.standard_name.empty()) nc::put_text(id, var, "standard_name", v.standard_name, tmp);
    nc::put_text(id, var, "long_name", v.long_name, tmp);
    nc::put_text(id, var, "units", v.units, tmp);
    nc::put_text(id, var, "cell_methods", cell_methods(v, p_.snapshot), tmp);
    if (v.over_ice && !p_.snapshot)
      nc::put_text(id, var, "comment",
                   "time mean weighted by the sea-ice area fraction (siconc/100); fill where "
                   "there was no ice during the interval",
                   tmp);
  }
  put_common_globals(id, p_.meta, tmp);
  nc::put_text(id, NC_GLOBAL, "frequency",
               std::to_string(static_cast<long long>(std::llround(p_.interval))) + " s", tmp);
  nc::put_text(id, NC_GLOBAL, "grid_projection", projection_name(pr.kind), tmp);
  if (!polar) {
    std::ostringstream s;
    s << "lat/lon of the model plane by a local tangent-plane mapping about " << pr.ref_lat_deg
      << " N, " << pr.ref_lon_deg << " E at (x, y) = (" << pr.pole_x << ", " << pr.pole_y << ") m";
    nc::put_text(id, NC_GLOBAL, "grid_mapping_comment", s.str(), tmp);
  }
  nc::check(nc_enddef(id), tmp, "leaving define mode");

  std::vector<double> xc(nx), yc(ny), latb(grid_.size() * 4), lonb(grid_.size() * 4),
      sftof(grid_.size());
  for (int i = 0; i < nx; ++i) xc[i] = grid_.xc(i);
  for (int j = 0; j < ny; ++j) yc[j] = grid_.yc(j);
  for (std::size_t c = 0; c < grid_.size(); ++c) {
    grid_.corner_latlon(c, &latb[4 * c], &lonb[4 * c]);
    sftof[c] = grid_.is_ocean(c) ? 100.0 : 0.0;
  }
  std::vector<signed char> m(grid_.mask().begin(), grid_.mask().end());
  nc::check(nc_put_var_double(id, vx, xc.data()), tmp, "writing x");
  nc::check(nc_put_var_double(id, vy, yc.data()), tmp, "writing y");
  nc::check(nc_put_var_double(id, vlat, grid_.lat().data()), tmp, "writing lat");
  nc::check(nc_put_var_double(id, vlon, grid_.lon().data()), tmp, "writing lon");
  nc::check(nc_put_var_double(id, varid_["lat_bnds"], latb.data()), tmp, "writing lat_bnds");
  nc::check(nc_put_var_double(id, varid_["lon_bnds"], lonb.data()), tmp, "writing lon_bnds");
  nc::check(nc_put_var_double(id, va, grid_.cell_areas().data()), tmp, "writing areacello");
  nc::check(nc_put_var_double(id, vm, sftof.data()), tmp, "writing sftof");
  nc::check(nc_put_var_schar(id, vmask, m.data()), tmp, "writing mask");
}

void HistoryWriter::close_file() {
  if (ncid_ < 0) return;
  const std::string tmp = nc::temporary_name(open_path_);
  const int st = nc_close(ncid_);
  ncid_ = -1;
  nc::check(st, tmp, "closing");
  nc::commit_file(open_path_);
  written_.push_back(open_path_);
}

void HistoryWriter::write_record(double t0, double t1) {
  const std::string path = path_for(t0);
  if (ncid_ >= 0 && path != open_path_) close_file();
  if (ncid_ < 0) open_file(path);
  const std::string tmp = nc::temporary_name(open_path_);
  const std::size_t k = record_;
  const double tval = p_.snapshot ? t1 : 0.5 * (t0 + t1);
  const std::size_t one = 1;
  nc::check(nc_put_vara_double(ncid_, time_id_, &k, &one, &tval), tmp, "writing time");
  if (bnds_id_ >= 0) {
    const double b[2] = {t0, t1};
    const std::size_t st[2] = {k, 0}, ct[2] = {1, 2};
    nc::check(nc_put_vara_double(ncid_, bnds_id_, st, ct, b), tmp, "writing time_bnds");
  }
  const std::size_t n = grid_.size();
  std::vector<float> buf(n);
  for (const auto& v : vars_) {
    const int var = varid_.at(v.name);
    if (v.scalar) {
      double val = p_.snapshot ? acc_->slast[v.name]
                               : (acc_->total_w > 0 ? acc_->ssum[v.name] / acc_->total_w : kFill);
      nc::check(nc_put_vara_double(ncid_, var, &k, &one, &val), tmp, "writing " + v.name);
      continue;
    }
    if (p_.snapshot) {
      const auto& f = acc_->last[v.name];
      for (std::size_t c = 0; c < n; ++c) {
        const bool ok = std::isfinite(f[c]) && grid_.is_ocean(c) &&
                        (!v.over_ice || (c < acc_->last_conc.size() && acc_->last_conc[c] > 0.0));
        buf[c] = ok ? static_cast<float>(f[c]) : kFill;
      }
    } else {
      const auto& s = acc_->sum[v.name];
      const auto& ws = acc_->wsum[v.name];
      for (std::size_t c = 0; c < n; ++c)
        buf[c] = (ws[c] > 0.0 && grid_.is_ocean(c)) ? static_cast<float>(s[c] / ws[c]) : kFill;
    }
    const std::size_t st[3] = {k, 0, 0};
    const std::size_t ct[3] = {1, static_cast<std::size_t>(grid_.ny()),
                               static_cast<std::size_t>(grid_.nx())};
    nc::check(nc_put_vara_float(ncid_, var, st, ct, buf.data()), tmp, "writing " + v.name);
  }
  ++record_;
  acc_->clear();
}

void HistoryWriter::finalize(bool write_partial) {
  if (write_partial && started_ && acc_->total_w > 1e-9 * p_.interval)
    write_record(cur_start_, cur_start_ + acc_->total_w);
  close_file();
}

HistoryWriter::State HistoryWriter::state() const {
  State s;
  s.started = started_;
  s.interval_start = cur_start_;
  s.interval_end = cur_end_;
  s.accumulated = acc_->total_w;
  for (const auto& v : vars_) {
    s.names.push_back(v.name);
    if (v.scalar) {
      s.sum.push_back({acc_->ssum.at(v.name)});
      s.weight.emplace_back();
      const auto it = acc_->slast.find(v.name);
      s.last.push_back({it == acc_->slast.end() ? 0.0 : it->second});
    } else {
      s.sum.push_back(acc_->sum.at(v.name));
      s.weight.push_back(acc_->wsum.at(v.name));
      const auto it = acc_->last.find(v.name);
      s.last.push_back(it == acc_->last.end() ? std::vector<double>() : it->second);
    }
  }
  s.last_siconc = acc_->last_conc;
  return s;
}

void HistoryWriter::restore(const State& s) {
  if (started_) throw Error("history output: restore() must come before the first step");
  if (!s.started) return;
  const auto meta_of = [&](const std::string& name) -> const VariableMeta* {
    for (const auto& v : p_.extra_variables)
      if (v.name == name) return &v;
    return find_history_variable(name);
  };
  if (s.sum.size() != s.names.size() || s.weight.size() != s.names.size() ||
      s.last.size() != s.names.size())
    throw Error("history output: restart state is inconsistent (per-variable lists differ)");
  vars_.clear();
  *acc_ = Accumulator();
  for (std::size_t k = 0; k < s.names.size(); ++k) {
    const VariableMeta* m = meta_of(s.names[k]);
    if (!m)
      throw Error("history output: restart state names '" + s.names[k] +
                  "', which has no metadata");
    vars_.push_back(*m);
    if (m->scalar) {
      if (s.sum[k].size() != 1) throw Error("history output: restart state of '" + m->name + "'");
      acc_->ssum[m->name] = s.sum[k][0];
      if (!s.last[k].empty()) acc_->slast[m->name] = s.last[k][0];
    } else {
      if (s.sum[k].size() != grid_.size() || s.weight[k].size() != grid_.size())
        throw Error("history output: restart state of '" + m->name + "' has " +
                    std::to_string(s.sum[k].size()) + " values, the grid has " +
                    std::to_string(grid_.size()) + " cells");
      acc_->sum[m->name] = s.sum[k];
      acc_->wsum[m->name] = s.weight[k];
      if (!s.last[k].empty()) acc_->last[m->name] = s.last[k];
    }
  }
  acc_->last_conc = s.last_siconc;
  acc_->total_w = s.accumulated;
  cur_start_ = s.interval_start;
  cur_end_ = s.interval_end;
  started_ = true;
}

// ---- ElementSnapshotWriter --------------------------------------------------------------------

ElementSnapshotWriter::ElementSnapshotWriter(ElementSnapshotParams params) : p_(std::move(params)) {
  if (!(p_.interval > 0.0))
    throw ConfigError("io.elements.interval must be a positive number of seconds");
}

ElementSnapshotWriter::~ElementSnapshotWriter() {
  if (ncid_ >= 0) nc_close(ncid_);
}

bool ElementSnapshotWriter::due(double time) const {
  if (!have_next_) return true;
  return time >= next_ - 1e-9 * p_.interval;
}

void ElementSnapshotWriter::maybe_write(double time, const ElementStore& st,
                                        const std::vector<int>* bonds) {
  if (due(time)) write(time, st, bonds);
}

void ElementSnapshotWriter::open() {
  ncid_ = nc::create_temporary(p_.path);
  const std::string tmp = nc::temporary_name(p_.path);
  int ds, de;
  nc::check(nc_def_dim(ncid_, "snapshot", NC_UNLIMITED, &ds), tmp, "defining snapshot");
  nc::check(nc_def_dim(ncid_, "element", NC_UNLIMITED, &de), tmp, "defining element");
  const auto def = [&](const char* name, nc_type t, int dim, const char* units,
                       const char* long_name, const char* standard_name) {
    int v;
    nc::check(nc_def_var(ncid_, name, t, 1, &dim, &v), tmp, std::string("defining ") + name);
    if (units[0]) nc::put_text(ncid_, v, "units", units, tmp);
    nc::put_text(ncid_, v, "long_name", long_name, tmp);
    if (standard_name[0]) nc::put_text(ncid_, v, "standard_name", standard_name, tmp);
    v_[name] = v;
    return v;
  };
  const int vt = def("time", NC_DOUBLE, ds, "", "time of the snapshot", "time");
  nc::put_text(ncid_, vt, "units", time_units(p_.meta.reference_date), tmp);
  nc::put_text(ncid_, vt, "calendar", calendar_name(p_.meta.calendar), tmp);
  const int vc = def("element_count", NC_INT, ds, "", "number of elements in the snapshot", "");
  nc::put_text(ncid_, vc, "sample_dimension", "element", tmp);
  def("id", NC_INT64, de, "", "global element id (never reused)", "");
  def("x", NC_DOUBLE, de, "m", "element centre x in the model plane", "projection_x_coordinate");
  def("y", NC_DOUBLE, de, "m", "element centre y in the model plane", "projection_y_coordinate");
  def("r", NC_DOUBLE, de, "m", "element footprint radius", "");
  def("thickness", NC_DOUBLE, de, "m", "ice thickness (ice volume / ice area)",
      "sea_ice_thickness");
  def("u", NC_DOUBLE, de, "m s-1", "element velocity x component", "sea_ice_x_velocity");
  def("v", NC_DOUBLE, de, "m s-1", "element velocity y component", "sea_ice_y_velocity");
  def("bond_count", NC_INT, de, "1", "number of intact bonds of the element", "");
  def("fixed", NC_BYTE, de, "1", "1 for fixed (coast) elements, 0 for mobile ice", "");
  put_common_globals(ncid_, p_.meta, tmp);
  nc::put_text(ncid_, NC_GLOBAL, "layout",
               "contiguous ragged array: the elements of snapshot k are the element_count[k] "
               "entries along dimension 'element' after those of snapshots 0..k-1",
               tmp);
  nc::check(nc_enddef(ncid_), tmp, "leaving define mode");
}

void ElementSnapshotWriter::write(double time, const ElementStore& st,
                                  const std::vector<int>* bonds) {
  if (ncid_ < 0) open();
  const std::string tmp = nc::temporary_name(p_.path);
  const std::size_t n = st.size();
  if (bonds && bonds->size() != n)
    throw Error(p_.path + ": bond counts given for " + std::to_string(bonds->size()) +
                " elements, the store has " + std::to_string(n));
  const std::size_t one = 1, k = snaps_;
  const int count = static_cast<int>(n);
  nc::check(nc_put_vara_double(ncid_, v_["time"], &k, &one, &time), tmp, "writing time");
  nc::check(nc_put_vara_int(ncid_, v_["element_count"], &k, &one, &count), tmp,
            "writing element_count");
  if (n > 0) {
    std::vector<double> h(n);
    std::vector<int> b(n, 0);
    std::vector<signed char> fx(n);
    std::vector<long long> ids(st.id.begin(), st.id.end());
    for (std::size_t e = 0; e < n; ++e) {
      h[e] = st.ice_area[e] > 0 ? st.ice_volume[e] / st.ice_area[e] : 0.0;
      if (bonds) b[e] = (*bonds)[e];
      fx[e] = st.is_fixed(e) ? 1 : 0;
    }
    const std::size_t s0 = total_;
    const auto putd = [&](const char* name, std::span<const double> d) {
      nc::check(nc_put_vara_double(ncid_, v_[name], &s0, &n, d.data()), tmp,
                std::string("writing ") + name);
    };
    nc::check(nc_put_vara_longlong(ncid_, v_["id"], &s0, &n, ids.data()), tmp, "writing id");
    putd("x", st.x);
    putd("y", st.y);
    putd("r", st.radius);
    putd("thickness", h);
    putd("u", st.vx);
    putd("v", st.vy);
    nc::check(nc_put_vara_int(ncid_, v_["bond_count"], &s0, &n, b.data()), tmp,
              "writing bond_count");
    nc::check(nc_put_vara_schar(ncid_, v_["fixed"], &s0, &n, fx.data()), tmp, "writing fixed");
  }
  total_ += n;
  ++snaps_;
  next_ = (std::floor(time / p_.interval + 1e-9) + 1.0) * p_.interval;
  have_next_ = true;
}

void ElementSnapshotWriter::finalize() {
  if (ncid_ < 0) return;
  const int st = nc_close(ncid_);
  ncid_ = -1;
  nc::check(st, nc::temporary_name(p_.path), "closing");
  nc::commit_file(p_.path);
}

}  // namespace floes
