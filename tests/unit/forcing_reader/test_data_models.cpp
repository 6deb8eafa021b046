// DataModels: the driver's data atmosphere and data ocean. Variable mapping and units, the
// moist-air density, the sea-surface slope from zos by centred differences (exact for a
// linear surface, also next to land), '{var}' file patterns, config and coverage errors,
// set_imports into a Model, and the normal-year set of forcing/make_normal_year.py.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/config.hpp"
#include "core/error.hpp"
#include "driver/data_models.hpp"
#include "grid/grid.hpp"
#include "model/model.hpp"
#include "nc_test_file.hpp"

using namespace floes;
using floes::test::TestFile;
using floes::test::TestVar;

namespace {

// The model's keys, the data models' and the run keys the scenes use (as the driver's
// build_schema declares them).
const Schema& schema() {
  static Schema schema_ = [] {
    Schema s;
    Model::declare_config(s);
    if (!s.find("forcing.files.atmosphere.file")) DataModels::declare_config(s);
    if (!s.find("run.duration")) s.add_double("run.duration", 86400.0, "s", 0.0, {}, "run length");
    if (!s.find("run.name")) s.add_string("run.name", "", "title");
    if (!s.find("run.start")) s.add_string("run.start", "2000-01-01", "start date");
    if (!s.find("run.calendar"))
      s.add_choice("run.calendar", "noleap", {"standard", "noleap", "360_day"}, "calendar");
    if (!s.find("run.coupling_interval"))
      s.add_double("run.coupling_interval", 3600.0, "s", 1e-9, {}, "coupling interval");
    if (!s.find("run.output_dir")) s.add_string("run.output_dir", "output", "output folder");
    return s;
  }();
  return schema_;
}

// forcing/make_normal_year.py into the test folder; false when python3 lacks xarray.
bool make_normal_year(const std::string& out) {
  if (std::system("/usr/bin/python3 -c 'import xarray, numpy' > /dev/null 2>&1") != 0) return false;
  static bool done = false;
  if (!done) {
    const std::string cmd = "/usr/bin/python3 " FLOES_SOURCE_DIR
                            "/forcing/make_normal_year.py --out " +
                            out + " > /dev/null";
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("failed: " + cmd);
    done = true;
  }
  return true;
}

Config config(const std::string& yaml) {
  return Config::from_yaml(schema(), yaml, "test.yaml");
}

std::string dir() {
  const std::string d = testing::TempDir() + "data_models/";
  std::filesystem::create_directories(d);
  return d;
}

// 6 x 5 cells of 10 km, land in cell (2, 2).
const char* kGridYaml =
    "grid: {nx: 6, ny: 5, dx: 10 km, dy: 10 km, pole_x: 30 km, pole_y: 25 km}\n";

Grid test_grid() {
  Grid g = Grid::from_config(config(kGridYaml));
  std::vector<std::uint8_t> mask(g.size(), 1);
  mask[g.index(2, 2)] = 0;
  g.set_mask(mask);
  return g;
}

TestFile grid_file(const Grid& g, std::vector<double> hours) {
  TestFile f;
  f.ny = g.ny();
  f.nx = g.nx();
  f.times = std::move(hours);
  return f;
}

}  // namespace

TEST(DataModels, MapsVariablesConvertsUnitsAndDerivesDensityAndSlope) {
  const Grid g = test_grid();
  // Atmosphere on the grid, hourly, with JRA55-do names except tas as 't2m' in degC.
  TestFile a = grid_file(g, {0, 1, 2});
  a.vars.push_back({"uas", "m s-1", [](int k, int, int i) { return 1.0 + i + k; }});
  a.vars.push_back({"vas", "m s-1", [](int, int j, int) { return -2.0 * j; }});
  a.vars.push_back({"t2m", "degC", [](int k, int, int) { return -20.0 + k; }});
  a.vars.push_back({"huss", "1", [](int, int, int) { return 1e-3; }});
  a.vars.push_back({"rsds", "W m-2", [](int, int, int) { return 100.0; }});
  a.vars.push_back({"rlds", "W m-2", [](int, int, int) { return 200.0; }});
  a.vars.push_back({"prsn", "mm/day", [](int, int, int) { return 8.64; }});
  a.vars.push_back({"psl", "hPa", [](int, int, int) { return 1000.0; }});
  a.write(dir() + "atm.nc");
  // Ocean: one file per variable, zos = 0.1 + 2e-6 x - 1e-6 y (m), so the slope is exact.
  for (const std::string v : {"uo", "vo", "tos", "sos", "zos"}) {
    TestFile o = grid_file(g, {0, 24});
    TestVar tv{v,
               v == "tos"   ? "degC"
               : v == "sos" ? "psu"
               : v == "zos" ? "m"
                            : "m s-1",
               [v, &g](int, int j, int i) {
                 if (v == "zos") return 0.1 + 2e-6 * g.xc(i) - 1e-6 * g.yc(j);
                 if (v == "tos") return -1.5;
                 if (v == "sos") return 33.0;
                 return v == "uo" ? 0.05 : -0.02;
               }};
    if (v == "zos") {  // fill over the land cell only
      tv.has_fill = true;
      tv.fill = 1e20;
      const auto inner = tv.value;
      tv.value = [inner](int k, int j, int i) { return i == 2 && j == 2 ? 1e20 : inner(k, j, i); };
    }
    o.vars.push_back(tv);
    o.write(dir() + "ocean_" + v + ".nc");
  }
  const Config c = config(
      std::string(kGridYaml) + "run: {duration: 2 hour}\nforcing:\n  source: coupled\n  files:\n" +
      "    atmosphere: {file: " + dir() + "atm.nc, vars: {tas: t2m, prra: ''}}\n" +
      "    ocean: {file: '" + dir() + "ocean_{var}.nc'}\n");
  DataModels dm(c, g, parse_datetime("2000-01-01"), Calendar::NoLeap);
  EXPECT_TRUE(dm.active());
  const auto& names = dm.field_names();
  for (const char* n : {"Sa_u", "Sa_v", "Sa_tbot", "Sa_shum", "Faxa_swdn", "Faxa_lwdn", "Faxa_snow",
                        "Sa_pbot", "So_u", "So_v", "So_t", "So_s", "So_dhdx", "So_dhdy", "Sa_dens"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  EXPECT_EQ(std::find(names.begin(), names.end(), "Faxa_rain"), names.end());
  dm.evaluate(1.5 * 3600.0);
  const std::size_t c0 = g.index(4, 3);
  EXPECT_NEAR(dm.field("Sa_u")[c0], 1.0 + 4 + 1.5, 1e-12);
  EXPECT_NEAR(dm.field("Sa_v")[c0], -6.0, 1e-12);
  EXPECT_NEAR(dm.field("Sa_tbot")[c0], 273.15 - 18.5, 1e-12);
  EXPECT_NEAR(dm.field("Faxa_snow")[c0], 1e-4, 1e-17);  // 8.64 mm/day of water
  EXPECT_NEAR(dm.field("Sa_pbot")[c0], 1e5, 1e-8);
  EXPECT_NEAR(dm.field("So_t")[c0], 271.65, 1e-12);
  EXPECT_NEAR(dm.field("So_s")[c0], 33.0, 1e-12);
  // rho = p / (R_d T (1 + 0.608 q)).
  EXPECT_NEAR(dm.field("Sa_dens")[c0], 1e5 / (287.04 * 254.65 * (1 + 0.608e-3)), 1e-12);
  // Slope exact everywhere over ocean (centred, or one-sided beside land and edges).
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (!g.is_ocean(k)) {
      EXPECT_EQ(dm.field("So_dhdx")[k], 0.0);
      continue;
    }
    EXPECT_NEAR(dm.field("So_dhdx")[k], 2e-6, 1e-15) << k;
    EXPECT_NEAR(dm.field("So_dhdy")[k], -1e-6, 1e-15) << k;
  }
  EXPECT_THROW(dm.field("Faxa_rain"), Error);
}

TEST(DataModels, NoFilesConfiguredIsInactive) {
  const Grid g = test_grid();
  DataModels dm(config(kGridYaml), g, parse_datetime("2000-01-01"), Calendar::NoLeap);
  EXPECT_FALSE(dm.active());
  EXPECT_TRUE(dm.field_names().empty());
}

TEST(DataModels, FilesNeedCoupledForcingAndCoverTheRun) {
  const Grid g = test_grid();
  TestFile a = grid_file(g, {0, 12});
  a.vars.push_back({"uas", "m s-1", [](int, int, int) { return 1.0; }});
  a.write(dir() + "short.nc");
  const std::string files = "  files: {atmosphere: {file: " + dir() +
                            "short.nc, vars: {vas: '', tas: '', huss: '', rsds: '', rlds: '', "
                            "prsn: '', prra: '', psl: ''}}}\n";
  try {
    DataModels dm(config(std::string(kGridYaml) + "forcing:\n" + files), g,
                  parse_datetime("2000-01-01"), Calendar::NoLeap);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("forcing.source: coupled"), std::string::npos) << e.what();
  }
  // run.duration 1 day but the file holds 12 hours.
  try {
    DataModels dm(config(std::string(kGridYaml) +
                         "run: {duration: 1 day}\nforcing:\n  source: coupled\n" + files),
                  g, parse_datetime("2000-01-01"), Calendar::NoLeap);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("short.nc: variable 'uas': no data for 2000-01-02 00:00:00"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("forcing.files.atmosphere.cyclic"), std::string::npos) << m;
  }
  // Cyclic: covered.
  Config cyc = config(std::string(kGridYaml) +
                      "run: {duration: 1 day}\nforcing:\n  source: coupled\n" + files);
  cyc.set_override("forcing.files.atmosphere.cyclic=true");
  EXPECT_NO_THROW(DataModels(cyc, g, parse_datetime("2000-01-01"), Calendar::NoLeap));
}

TEST(DataModels, RelativeFileNamesAreRelativeToTheConfigFile) {
  const Grid g = test_grid();
  const std::string d = dir() + "scene_dir/";
  std::filesystem::create_directories(d);
  TestFile a = grid_file(g, {0, 12});
  a.vars.push_back({"uas", "m s-1", [](int, int, int) { return 3.0; }});
  a.write(d + "rel_uas.nc");
  std::ofstream(d + "scene.yaml") << kGridYaml
                                  << "run: {duration: 6 hour}\nforcing:\n  source: coupled\n"
                                     "  files: {atmosphere: {file: 'rel_{var}.nc', vars: {vas: '', "
                                     "tas: '', huss: '', rsds: '', rlds: '', prsn: '', prra: '', "
                                     "psl: ''}}}\n";
  const Config c = Config::from_file(schema(), d + "scene.yaml");
  DataModels dm(c, g, parse_datetime("2000-01-01"), Calendar::NoLeap);
  ASSERT_EQ(dm.field_names(), std::vector<std::string>{"Sa_u"});
  dm.evaluate(3600.0);
  EXPECT_EQ(dm.field("Sa_u")[0], 3.0);
}

TEST(DataModels, SetImportsFillsTheModelsImportFields) {
  const std::string elements = dir() + "one.txt";
  std::ofstream(elements) << "x y r thickness\n30e3 25e3 4e3 1.0\n";
  const Config c = config(
      std::string(kGridYaml) + "packing: {kind: file, file: " + elements +
      "}\ncontact: {model: none}\nrun: {duration: 2 hour}\nforcing:\n  source: coupled\n  files: "
      "{atmosphere: {file: " +
      dir() + "atm.nc, vars: {tas: t2m, prra: ''}}}\n");
  Model model(c);
  DataModels dm(c, model.grid(), parse_datetime("2000-01-01"), Calendar::NoLeap);
  const double dt = 1800.0;
  dm.set_imports(model, model.time() + 0.5 * dt);
  for (const auto& n : dm.field_names()) EXPECT_EQ(model.import_field(n), dm.field(n)) << n;
  EXPECT_NEAR(model.import_field("Sa_u")[model.grid().index(0, 0)], 1.0 + 0.25, 1e-12);
  EXPECT_NO_THROW(model.advance(dt));
}

TEST(DataModels, NormalYearGenerator) {
  const std::string out = dir() + "normal_year";
  if (!make_normal_year(out))
    GTEST_SKIP() << "/usr/bin/python3 lacks xarray or numpy: forcing/make_normal_year.py not run";
  // The default basin grid (configs/default.yaml).
  const std::string grid_yaml =
      "grid: {nx: 50, ny: 50, dx: 20 km, dy: 20 km, projection: plane, reference_latitude: 75,\n"
      "       pole_x: 500 km, pole_y: 500 km, land: basin_island,\n"
      "       basin: {radius: 470 km, island_radius: 70 km, island_x: 140 km, island_y: 60 km}}\n";
  const Config c =
      config(grid_yaml + "run: {duration: 730 day}\nforcing:\n  source: coupled\n  files:\n" +
             "    atmosphere: {file: " + out + "/normal_year_atmosphere.nc, cyclic: true}\n" +
             "    ocean: {file: " + out + "/normal_year_ocean.nc, cyclic: true}\n");
  const Grid g = Grid::from_config(c);
  DataModels dm(c, g, parse_datetime("2000-03-01"), Calendar::NoLeap);
  EXPECT_EQ(dm.field_names().size(), 16u);
  const double day = 86400.0;
  for (double t : {0.25 * day, 100.3 * day, 305.99 * day, 306.01 * day, 500.0 * day}) {
    dm.evaluate(t);
    for (std::size_t k = 0; k < g.size(); ++k) {
      if (!g.is_ocean(k)) continue;
      const double T = dm.field("Sa_tbot")[k];
      EXPECT_GT(T, 236.0 - 1e-3);
      EXPECT_LT(T, 275.2);
      EXPECT_GT(dm.field("Sa_shum")[k], 0.0);
      EXPECT_GT(dm.field("Faxa_lwdn")[k], 100.0);
      EXPECT_GE(dm.field("Faxa_swdn")[k], 0.0);
      // Precipitation 0.3 to 6.3 mm/day water equivalent, snow or rain (rain read in mm/day).
      const double p = dm.field("Faxa_snow")[k] + dm.field("Faxa_rain")[k];
      EXPECT_GT(p, 0.3 / 86400.0 * (1 - 1e-5));
      EXPECT_LT(p, 6.3 / 86400.0 * (1 + 1e-5));
      EXPECT_NEAR(dm.field("Sa_dens")[k], 1.375, 0.14);
      EXPECT_GE(dm.field("So_t")[k], 271.35 - 1e-4);
    }
    // Geostrophy: the generator's currents balance its zos dome, u = -(g/f) dh/dy,
    // v = (g/f) dh/dx; centred differences of the Gaussian (L = 200 km, dx = 20 km) agree to
    // O((dx/L)^2) ~ 1 % of the peak current.
    double umax = 0, err = 0;
    for (int j = 2; j < g.ny() - 2; ++j)
      for (int i = 2; i < g.nx() - 2; ++i) {
        const std::size_t k = g.index(i, j);
        if (!(g.is_ocean(k) && g.is_ocean(i + 1, j) && g.is_ocean(i - 1, j) &&
              g.is_ocean(i, j + 1) && g.is_ocean(i, j - 1)))
          continue;
        const double f = 2 * 7.292e-5 * std::sin(g.lat()[k] * M_PI / 180.0);
        umax = std::max(umax, std::fabs(dm.field("So_u")[k]));
        err = std::max(err, std::fabs(dm.field("So_u")[k] + 9.80616 / f * dm.field("So_dhdy")[k]));
        err = std::max(err, std::fabs(dm.field("So_v")[k] - 9.80616 / f * dm.field("So_dhdx")[k]));
      }
    EXPECT_GT(umax, 0.01);
    EXPECT_LT(err, 0.02 * umax) << t / day;
  }
  // Cost: a month of hourly coupling steps (mid-step times), reported for the record.
  const auto w0 = std::chrono::steady_clock::now();
  for (int h = 0; h < 30 * 24; ++h) dm.evaluate((h + 0.5) * 3600.0);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  std::printf("data models, default basin, 16 fields: %.3f ms per coupling step\n",
              1e3 * wall / (30 * 24));
  // The year wraps smoothly: 2000-12-31 23:46 and 2001-01-01 00:14 differ by the 6-hourly
  // rate of change only.
  dm.evaluate(305.99 * day);
  const std::vector<double> before = dm.field("Sa_tbot");
  dm.evaluate(306.01 * day);
  for (std::size_t k = 0; k < g.size(); ++k) EXPECT_NEAR(dm.field("Sa_tbot")[k], before[k], 1.0);
}

TEST(DataModels, NormalYearScene) {
  // forcing/normal_year.yaml, its files pointed at the generated set: the model runs two
  // hourly coupling steps on the imports the data models set.
  const std::string out = dir() + "normal_year";
  if (!make_normal_year(out))
    GTEST_SKIP() << "/usr/bin/python3 lacks xarray or numpy: forcing/make_normal_year.py not run";
  Config c = Config::from_file(schema(), FLOES_SOURCE_DIR "/forcing/normal_year.yaml");
  c.set_override("forcing.files.atmosphere.file=" + out + "/normal_year_atmosphere.nc");
  c.set_override("forcing.files.ocean.file=" + out + "/normal_year_ocean.nc");
  c.set_override("run.duration=2 hour");
  Model model(c);
  DataModels dm(c, model.grid(), parse_datetime(c.get_string("run.start")),
                parse_calendar(c.get_string("run.calendar")));
  const double dt = c.get_double("run.coupling_interval");
  for (int step = 0; step < 2; ++step) {
    dm.set_imports(model, model.time() + 0.5 * dt);
    model.advance(dt);
  }
  EXPECT_DOUBLE_EQ(model.time(), 2 * dt);
  EXPECT_GT(model.kinetic_energy(), 0.0);  // the winds and currents moved the ice
}
