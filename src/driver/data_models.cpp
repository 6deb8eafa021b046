#include "driver/data_models.hpp"

#include <filesystem>
#include <map>

#include "core/config.hpp"
#include "core/error.hpp"
#include "grid/grid.hpp"
#include "io/forcing_reader.hpp"
#include "model/coupling_fields.hpp"
#include "model/model.hpp"

namespace floes {
namespace {

/// Gas constant of dry air, J kg-1 K-1 (Wallace & Hobbs 2006, Table 3.1 value 287.0).
constexpr double kGasConstantDryAir = 287.04;
/// R_v / R_d - 1 of the virtual temperature T_v = T (1 + 0.608 q).
constexpr double kVirtualFactor = 0.608;

struct Role {
  const char* key;     // config key under vars., and the default variable name
  const char* import;  // import field it fills ("" for zos: the slope pair)
};

const Role kAtmosphere[] = {{"uas", "Sa_u"},       {"vas", "Sa_v"},       {"tas", "Sa_tbot"},
                            {"huss", "Sa_shum"},   {"rsds", "Faxa_swdn"}, {"rlds", "Faxa_lwdn"},
                            {"prsn", "Faxa_snow"}, {"prra", "Faxa_rain"}, {"psl", "Sa_pbot"}};
const Role kOcean[] = {
    {"uo", "So_u"}, {"vo", "So_v"}, {"tos", "So_t"}, {"sos", "So_s"}, {"zos", ""}};

const CouplingFieldInfo& import_info(const std::string& name) {
  const CouplingFieldInfo* f = find_import_field(name);
  if (!f) throw Error("data models: '" + name + "' is not an import field");
  return *f;
}

std::string resolve(const Config& cfg, const std::string& pattern, const std::string& var) {
  std::string p = pattern;
  for (auto pos = p.find("{var}"); pos != std::string::npos; pos = p.find("{var}"))
    p.replace(pos, 5, var);
  std::filesystem::path fp(p);
  if (fp.is_relative()) {
    const std::filesystem::path src(cfg.source());
    if (!cfg.source().empty() && std::filesystem::is_regular_file(src)) fp = src.parent_path() / fp;
  }
  return fp.string();
}

}  // namespace

struct DataModels::Impl {
  struct Field {
    std::string import;  // import field name; "zos" for the sea surface height
    ForcingReader* reader = nullptr;
    int var = -1;
  };
  const Grid* grid = nullptr;
  std::map<std::string, std::unique_ptr<ForcingReader>> readers;  // by path
  std::vector<Field> fields;
  std::vector<std::string> names;                     // imports set
  std::map<std::string, std::vector<double>> values;  // import name -> grid values
  std::vector<double> zos;                            // m
  bool has_zos = false, has_dens = false;

  void open_component(const Config& cfg, const std::string& comp, const Role* roles, int nroles,
                      const DateTime& start, Calendar cal) {
    const std::string base = "forcing.files." + comp;
    const std::string pattern = cfg.get_string(base + ".file");
    if (pattern.empty()) return;
    ForcingReaderOptions opt;
    opt.model_start = start;
    opt.model_calendar = cal;
    opt.cyclic = cfg.get_bool(base + ".cyclic");
    opt.cyclic_key = base + ".cyclic";
    for (int r = 0; r < nroles; ++r) {
      const std::string var = cfg.get_string(base + ".vars." + roles[r].key);
      if (var.empty()) continue;
      const std::string path = resolve(cfg, pattern, var);
      auto& reader = readers[path];
      if (!reader) reader = std::make_unique<ForcingReader>(path, *grid, opt);
      Field f;
      f.reader = reader.get();
      const std::string import = roles[r].import;
      if (import.empty()) {  // zos: sea surface height, m
        f.import = "zos";
        f.var = reader->add_variable(var, "m", 0.0);
        has_zos = true;
      } else {
        const CouplingFieldInfo& info = import_info(import);
        f.import = import;
        f.var = reader->add_variable(var, info.units, info.default_value);
        names.push_back(import);
        values[import].assign(grid->size(), info.default_value);
      }
      fields.push_back(f);
    }
  }

  /// So_dhdx, So_dhdy from the sea surface height by centred differences between the ocean
  /// neighbours of each ocean cell: (h[i+1] - h[i-1]) / (x[i+1] - x[i-1]); one-sided next to
  /// land or the grid edge; 0 where the cell has no ocean neighbour in that direction. Land
  /// cells get 0. Sign: dh/dx > 0 when the surface rises eastward (along +x).
  void slopes() {
    const Grid& g = *grid;
    auto& sx = values["So_dhdx"];
    auto& sy = values["So_dhdy"];
    sx.assign(g.size(), 0.0);
    sy.assign(g.size(), 0.0);
    for (int j = 0; j < g.ny(); ++j) {
      for (int i = 0; i < g.nx(); ++i) {
        const std::size_t c = g.index(i, j);
        if (!g.is_ocean(c)) continue;
        const bool e = i + 1 < g.nx() && g.is_ocean(i + 1, j);
        const bool w = i > 0 && g.is_ocean(i - 1, j);
        const bool n = j + 1 < g.ny() && g.is_ocean(i, j + 1);
        const bool s = j > 0 && g.is_ocean(i, j - 1);
        const int ie = e ? i + 1 : i, iw = w ? i - 1 : i;
        const int jn = n ? j + 1 : j, js = s ? j - 1 : j;
        if (ie != iw) sx[c] = (zos[g.index(ie, j)] - zos[g.index(iw, j)]) / (g.xc(ie) - g.xc(iw));
        if (jn != js) sy[c] = (zos[g.index(i, jn)] - zos[g.index(i, js)]) / (g.yc(jn) - g.yc(js));
      }
    }
  }
};

void DataModels::declare_config(Schema& s) {
  const char* atm_help[] = {"eastward near-surface wind (m s-1)",
                            "northward near-surface wind (m s-1)",
                            "near-surface air temperature",
                            "near-surface specific humidity",
                            "downward shortwave radiation at the surface",
                            "downward longwave radiation at the surface",
                            "snowfall flux (mass or water-depth rate)",
                            "rainfall flux (mass or water-depth rate)",
                            "sea-level pressure, used as the pressure of the lowest level"};
  const char* ocn_help[] = {"eastward surface current", "northward surface current",
                            "sea surface temperature", "sea surface salinity",
                            "sea surface height (its centred differences give the slope)"};
  s.add_string("forcing.files.atmosphere.file", "",
               "netCDF file of the data atmosphere (on the grid or on a lat/lon grid); "
               "'{var}' in the name is replaced by each variable name (one file per variable); "
               "relative to the config file; empty: no data atmosphere");
  s.add_bool("forcing.files.atmosphere.cyclic", false,
             "the atmosphere file is a climatology of at most one year, repeated every year");
  for (int r = 0; r < 9; ++r)
    s.add_string(std::string("forcing.files.atmosphere.vars.") + kAtmosphere[r].key,
                 kAtmosphere[r].key,
                 std::string("file variable of ") + atm_help[r] + " -> " + kAtmosphere[r].import +
                     "; empty: not read");
  s.add_string("forcing.files.ocean.file", "",
               "netCDF file of the data ocean (on the grid or on a lat/lon grid); '{var}' is "
               "replaced by each variable name; relative to the config file; empty: no data "
               "ocean");
  s.add_bool("forcing.files.ocean.cyclic", false,
             "the ocean file is a climatology of at most one year, repeated every year");
  for (int r = 0; r < 5; ++r)
    s.add_string(std::string("forcing.files.ocean.vars.") + kOcean[r].key, kOcean[r].key,
                 std::string("file variable of the ") + ocn_help[r] + " -> " +
                     (r == 4 ? "So_dhdx, So_dhdy" : kOcean[r].import) + "; empty: not read");
}

DataModels::DataModels(const Config& cfg, const Grid& grid, const DateTime& start,
                       Calendar calendar)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.grid = &grid;
  m.open_component(cfg, "atmosphere", kAtmosphere, 9, start, calendar);
  m.open_component(cfg, "ocean", kOcean, 5, start, calendar);
  if (m.has_zos) {
    for (const char* n : {"So_dhdx", "So_dhdy"}) m.names.push_back(n);
    m.zos.assign(grid.size(), 0.0);
    m.slopes();
  }
  if (m.values.count("Sa_tbot")) {
    m.has_dens = true;
    m.names.push_back("Sa_dens");
    m.values["Sa_dens"].assign(grid.size(), import_info("Sa_dens").default_value);
  }
  if (active() && cfg.schema().find("forcing.source") &&
      cfg.get_string("forcing.source") != "coupled") {
    const std::string key = cfg.get_string("forcing.files.atmosphere.file").empty()
                                ? "forcing.files.ocean.file"
                                : "forcing.files.atmosphere.file";
    cfg.fail(key, "is set but forcing.source is '" + cfg.get_string("forcing.source") +
                      "': the model reads forcing files only through its import fields; set "
                      "forcing.source: coupled");
  }
  if (cfg.schema().find("run.duration")) {
    const double duration = cfg.get_double("run.duration");
    for (auto& [path, reader] : m.readers) reader->check_coverage(0.0, duration);
  }
}

DataModels::~DataModels() = default;

bool DataModels::active() const {
  return !impl_->readers.empty();
}
const std::vector<std::string>& DataModels::field_names() const {
  return impl_->names;
}

void DataModels::evaluate(double t) {
  Impl& m = *impl_;
  for (auto& f : m.fields)
    f.reader->values(f.var, t, f.import == "zos" ? m.zos : m.values[f.import]);
  if (m.has_zos) m.slopes();
  if (m.has_dens) {
    const Grid& g = *m.grid;
    const auto& T = m.values["Sa_tbot"];
    const auto pit = m.values.find("Sa_pbot");
    const auto qit = m.values.find("Sa_shum");
    const double p_def = import_info("Sa_pbot").default_value;
    auto& rho = m.values["Sa_dens"];
    for (std::size_t c = 0; c < g.size(); ++c) {
      const double p = pit != m.values.end() ? pit->second[c] : p_def;
      const double q = qit != m.values.end() ? qit->second[c] : 0.0;
      // rho = p / (R_d T_v), T_v = T (1 + 0.608 q): kg m-3.
      rho[c] = p / (kGasConstantDryAir * T[c] * (1.0 + kVirtualFactor * q));
    }
  }
}

const std::vector<double>& DataModels::field(const std::string& name) const {
  const auto it = impl_->values.find(name);
  if (it == impl_->values.end())
    throw Error("data models: no field '" + name + "' (the configured forcing files set: " + [&] {
      std::string s;
      for (const auto& n : impl_->names) s += (s.empty() ? "" : ", ") + n;
      return s.empty() ? std::string("none") : s;
    }() + ")");
  return it->second;
}

void DataModels::set_imports(Model& model, double t) {
  if (!active()) return;
  evaluate(t);
  for (const auto& n : impl_->names) model.import_field(n) = impl_->values.at(n);
}

}  // namespace floes
