#include <gtest/gtest.h>
#include <netcdf.h>

#include <cmath>
#include <filesystem>

#include "core/calendar.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "io/history_writer.hpp"

using namespace floes;
namespace fs = std::filesystem;

namespace {

std::string att(int ncid, int var, const char* name) {
  size_t len = 0;
  if (nc_inq_attlen(ncid, var, name, &len) != NC_NOERR) return "";
  std::string s(len, '\0');
  nc_get_att_text(ncid, var, name, s.data());
  return s;
}

int varid(int ncid, const char* name) {
  int v = -1;
  EXPECT_EQ(nc_inq_varid(ncid, name, &v), NC_NOERR) << name;
  return v;
}

Grid small_grid() {
  ProjectionParams p;
  p.kind = Projection::NorthPolarStereographic;
  Grid g = Grid::uniform(3, 2, 1e6, 1e6, 25e3, 25e3, p);
  auto m = g.mask();
  m[g.index(2, 1)] = 0;  // one land cell
  g.set_mask(m);
  return g;
}

HistoryParams params(const std::string& dir) {
  HistoryParams p;
  p.output_dir = dir;
  p.prefix = "hist";
  p.interval = 86400.0;
  p.meta.title = "unit test";
  p.meta.config_text = "grid:\n  nx: 3\n";
  p.meta.reference_date = parse_datetime("2000-01-30");
  return p;
}

// Linear in time: f(t) = a_c + b t. The value handed for a step is its mean over the step,
// f at the step midpoint, so the exact interval mean is f at the interval midpoint.
double lin(std::size_t c, double t) {
  return 1.0 + 0.5 * static_cast<double>(c) + 1e-5 * t;
}

GriddedFields step_at(const Grid& g, double t, double dt) {
  GriddedFields s;
  s.time = t;
  s.dt = dt;
  const double tm = t - 0.5 * dt;
  std::vector<double> conc(g.size()), thick(g.size()), vol(g.size());
  for (std::size_t c = 0; c < g.size(); ++c) {
    const bool ocean = g.is_ocean(c);
    conc[c] = ocean ? 50.0 + 10.0 * std::sin(tm / 40000.0) : NAN;  // %
    thick[c] = ocean ? lin(c, tm) : NAN;
    vol[c] = ocean ? 0.01 * conc[c] * thick[c] : NAN;
  }
  s.fields["siconc"] = conc;
  s.fields["sithick"] = thick;
  s.fields["sivol"] = vol;
  s.scalars["floes_element_area"] = 1e9 + t;
  return s;
}

}  // namespace

TEST(History, TimeMeansBoundsNamesAndRename) {
  const std::string dir = "hist_means";
  fs::remove_all(dir);
  const Grid g = small_grid();
  HistoryWriter w(g, params(dir));
  // 2.5 days of 5 h steps: 86400 / 18000 = 4.8, so steps straddle the interval ends.
  const double dt = 18000.0;
  double t = 0;
  for (int k = 0; k < 12; ++k) {
    t += dt;
    w.add_step(step_at(g, t, dt));
    if (k == 5) {  // after day 1 was written: only the temporary file exists
      EXPECT_TRUE(fs::exists(dir + "/hist.nc.tmp"));
      EXPECT_FALSE(fs::exists(dir + "/hist.nc"));
    }
  }
  w.finalize();
  ASSERT_TRUE(fs::exists(dir + "/hist.nc"));
  EXPECT_FALSE(fs::exists(dir + "/hist.nc.tmp"));
  ASSERT_EQ(w.files_written().size(), 1u);

  int ncid;
  ASSERT_EQ(nc_open((dir + "/hist.nc").c_str(), NC_NOWRITE, &ncid), NC_NOERR);
  int dimt;
  size_t nt;
  nc_inq_dimid(ncid, "time", &dimt);
  nc_inq_dimlen(ncid, dimt, &nt);
  ASSERT_EQ(nt, 3u);  // two whole days and the partial last half day (60 h in all)
  std::vector<double> time(nt), bnds(2 * nt);
  nc_get_var_double(ncid, varid(ncid, "time"), time.data());
  nc_get_var_double(ncid, varid(ncid, "time_bnds"), bnds.data());
  EXPECT_DOUBLE_EQ(bnds[0], 0.0);
  EXPECT_DOUBLE_EQ(bnds[1], 86400.0);
  EXPECT_DOUBLE_EQ(bnds[3], 172800.0);
  EXPECT_DOUBLE_EQ(bnds[5], 216000.0);
  EXPECT_DOUBLE_EQ(time[1], 129600.0);
  EXPECT_EQ(att(ncid, varid(ncid, "time"), "units"), "seconds since 2000-01-30 00:00:00");
  EXPECT_EQ(att(ncid, varid(ncid, "time"), "bounds"), "time_bnds");
  EXPECT_EQ(att(ncid, varid(ncid, "time"), "calendar"), "standard");
  const int vs = varid(ncid, "siconc");
  EXPECT_EQ(att(ncid, vs, "units"), "%");
  EXPECT_EQ(att(ncid, vs, "standard_name"), "sea_ice_area_fraction");
  EXPECT_EQ(att(ncid, vs, "cell_methods"), "area: mean where sea time: mean");
  EXPECT_EQ(att(ncid, vs, "cell_measures"), "area: areacello");
  const int vh = varid(ncid, "sithick");
  EXPECT_EQ(att(ncid, vh, "cell_methods"), "area: time: mean where sea_ice");
  EXPECT_EQ(att(ncid, varid(ncid, "siarean"), "units"), "1e6 km2");
  EXPECT_EQ(att(ncid, varid(ncid, "sivoln"), "units"), "1e3 km3");
  EXPECT_EQ(att(ncid, NC_GLOBAL, "Conventions"), "CF-1.8");
  EXPECT_EQ(att(ncid, NC_GLOBAL, "floes_version"), FLOES_VERSION);
  EXPECT_EQ(att(ncid, NC_GLOBAL, "config"), "grid:\n  nx: 3\n");
  EXPECT_EQ(att(ncid, varid(ncid, "crs"), "grid_mapping_name"), "polar_stereographic");
  for (const char* name : {"lat", "lon", "x", "y", "areacello", "mask", "sftof", "lat_bnds"})
    varid(ncid, name);

  // siconc: plain time mean of a sine; sithick: siconc-weighted mean of a linear field.
  std::vector<float> conc(nt * g.size()), thick(nt * g.size());
  nc_get_var_float(ncid, vs, conc.data());
  nc_get_var_float(ncid, vh, thick.data());
  for (std::size_t k = 0; k < nt; ++k) {
    const double t0 = bnds[2 * k], t1 = bnds[2 * k + 1];
    // Piecewise-constant steps of 5 h, split at the interval ends: sum over pieces.
    double wsum = 0, csum = 0, hsum = 0;
    for (int s = 0; s < 12; ++s) {
      const double a = std::max(s * dt, t0), b = std::min((s + 1) * dt, t1);
      if (b <= a) continue;
      const GriddedFields st = step_at(g, (s + 1) * dt, dt);
      const double c0 = st.fields.at("siconc")[0];
      wsum += (b - a);
      csum += (b - a) * c0;
      hsum += (b - a) * c0 * st.fields.at("sithick")[0];
    }
    EXPECT_NEAR(conc[k * g.size()], csum / wsum, 1e-5 * 50);
    EXPECT_NEAR(thick[k * g.size()], hsum / csum, 1e-6 * 3);
    // Land cell (2, 1) is fill.
    EXPECT_FLOAT_EQ(conc[k * g.size() + g.index(2, 1)], 1e20f);
  }
  // The scalar series is a plain time mean of the pieces too.
  std::vector<double> area(nt);
  nc_get_var_double(ncid, varid(ncid, "floes_element_area"), area.data());
  for (std::size_t k = 0; k < nt; ++k) {
    const double t0 = bnds[2 * k], t1 = bnds[2 * k + 1];
    double wsum = 0, asum = 0;
    for (int s = 0; s < 12; ++s) {
      const double a = std::max(s * dt, t0), b = std::min((s + 1) * dt, t1);
      if (b <= a) continue;
      wsum += b - a;
      asum += (b - a) * step_at(g, (s + 1) * dt, dt).scalars.at("floes_element_area");
    }
    EXPECT_NEAR(area[k], asum / wsum, 1e-6) << "record " << k;
  }
  nc_close(ncid);
}

TEST(History, LinearFieldMeanIsMidpointValue) {
  const std::string dir = "hist_linear";
  fs::remove_all(dir);
  const Grid g = small_grid();
  HistoryParams p = params(dir);
  p.fields = {"sivol"};  // a plain (not over-ice) field
  HistoryWriter w(g, p);
  const double dt = 3600.0;
  for (int k = 1; k <= 48; ++k) w.add_step(step_at(g, k * dt, dt));
  w.finalize();
  int ncid;
  ASSERT_EQ(nc_open((dir + "/hist.nc").c_str(), NC_NOWRITE, &ncid), NC_NOERR);
  int v;
  EXPECT_NE(nc_inq_varid(ncid, "sithick", &v), NC_NOERR);  // not selected
  std::vector<float> vol(2 * g.size());
  nc_get_var_float(ncid, varid(ncid, "sivol"), vol.data());
  nc_close(ncid);
  (void)vol;
  // sivol = conc * thick is not linear; check with a linear field instead.
  const std::string dir2 = "hist_linear2";
  fs::remove_all(dir2);
  HistoryParams p2 = params(dir2);
  p2.fields = {"sivol"};
  HistoryWriter w2(g, p2);
  for (int k = 1; k <= 48; ++k) {
    GriddedFields s;
    s.time = k * dt;
    s.dt = dt;
    std::vector<double> f(g.size());
    for (std::size_t c = 0; c < g.size(); ++c) f[c] = lin(c, s.time - 0.5 * dt);
    s.fields["sivol"] = f;
    w2.add_step(s);
  }
  w2.finalize();
  ASSERT_EQ(nc_open((dir2 + "/hist.nc").c_str(), NC_NOWRITE, &ncid), NC_NOERR);
  std::vector<float> f(2 * g.size());
  nc_get_var_float(ncid, varid(ncid, "sivol"), f.data());
  std::vector<double> sivoln(2);
  nc_get_var_double(ncid, varid(ncid, "sivoln"), sivoln.data());
  nc_close(ncid);
  double expect_vol[2] = {0, 0};
  for (int k = 0; k < 2; ++k)
    for (std::size_t c = 0; c < g.size(); ++c) {
      if (!g.is_ocean(c)) continue;
      const double exact = lin(c, 43200.0 + 86400.0 * k);
      EXPECT_NEAR(f[k * g.size() + c], exact, 1e-6 * exact);
      expect_vol[k] += exact * g.cell_area(c) * 1e-12;
    }
  EXPECT_NEAR(sivoln[0], expect_vol[0], 1e-12 * expect_vol[0] * 10);
  EXPECT_NEAR(sivoln[1], expect_vol[1], 1e-12 * expect_vol[1] * 10);
}

TEST(History, MonthSplitAndSnapshots) {
  const std::string dir = "hist_split";
  fs::remove_all(dir);
  const Grid g = small_grid();
  HistoryParams p = params(dir);  // reference 2000-01-30
  p.split = "month";
  p.snapshot = true;
  {
    HistoryWriter w(g, p);
    for (int k = 1; k <= 16; ++k) w.add_step(step_at(g, k * 21600.0, 21600.0));  // 4 days
    w.finalize();
    ASSERT_EQ(w.files_written().size(), 2u);
  }
  EXPECT_TRUE(fs::exists(dir + "/hist_2000-01.nc"));
  EXPECT_TRUE(fs::exists(dir + "/hist_2000-02.nc"));
  int ncid, dimt;
  size_t nt;
  ASSERT_EQ(nc_open((dir + "/hist_2000-02.nc").c_str(), NC_NOWRITE, &ncid), NC_NOERR);
  nc_inq_dimid(ncid, "time", &dimt);
  nc_inq_dimlen(ncid, dimt, &nt);
  EXPECT_EQ(nt, 2u);  // Feb 1 and Feb 2 start their intervals in February
  int v;
  EXPECT_NE(nc_inq_varid(ncid, "time_bnds", &v), NC_NOERR);  // snapshots: no bounds
  std::vector<double> time(nt);
  nc_get_var_double(ncid, varid(ncid, "time"), time.data());
  EXPECT_DOUBLE_EQ(time[0], 3 * 86400.0);
  std::vector<float> h(nt * g.size());
  nc_get_var_float(ncid, varid(ncid, "sithick"), h.data());
  EXPECT_NEAR(h[0], lin(0, 3 * 86400.0 - 10800.0), 1e-5);  // the last step's value
  EXPECT_EQ(att(ncid, varid(ncid, "siconc"), "cell_methods"), "area: mean where sea time: point");
  nc_close(ncid);
}

TEST(History, NoLeapCalendarSplit) {
  // noleap: 2001-02-27 + 2 days is 2001-03-01 (no Feb 29 in any year).
  const std::string dir = "hist_noleap";
  fs::remove_all(dir);
  const Grid g = small_grid();
  HistoryParams p = params(dir);
  p.meta.reference_date = parse_datetime("2004-02-28");
  p.meta.calendar = Calendar::NoLeap;
  p.split = "month";
  HistoryWriter w(g, p);
  for (int k = 1; k <= 8; ++k) w.add_step(step_at(g, k * 21600.0, 21600.0));  // 2 days
  w.finalize();
  EXPECT_TRUE(fs::exists(dir + "/hist_2004-02.nc"));
  EXPECT_TRUE(fs::exists(dir + "/hist_2004-03.nc"));  // day 2 is March 1 in noleap
  int ncid;
  ASSERT_EQ(nc_open((dir + "/hist_2004-03.nc").c_str(), NC_NOWRITE, &ncid), NC_NOERR);
  EXPECT_EQ(att(ncid, varid(ncid, "time"), "calendar"), "noleap");
  EXPECT_EQ(att(ncid, varid(ncid, "time"), "units"), "seconds since 2004-02-28 00:00:00");
  nc_close(ncid);
}

TEST(History, RestartMidIntervalIsBitForBit) {
  // 3 days in one run vs 1.25 days, saved state, and the rest in a second writer: the
  // records of the second file continue the first exactly (bit for bit).
  const Grid g = small_grid();
  const double dt = 10800.0;  // 3 h
  const auto read = [&](const std::string& path, const char* name) {
    int ncid, dimt;
    size_t nt;
    EXPECT_EQ(nc_open(path.c_str(), NC_NOWRITE, &ncid), NC_NOERR) << path;
    nc_inq_dimid(ncid, "time", &dimt);
    nc_inq_dimlen(ncid, dimt, &nt);
    std::vector<float> f(nt * g.size());
    nc_get_var_float(ncid, varid(ncid, name), f.data());
    nc_close(ncid);
    return f;
  };
  fs::remove_all("hist_restart");
  HistoryParams pa = params("hist_restart");
  pa.prefix = "whole";
  {
    HistoryWriter w(g, pa);
    for (int k = 1; k <= 24; ++k) w.add_step(step_at(g, k * dt, dt));
    w.finalize();
  }
  HistoryParams p1 = params("hist_restart");
  p1.prefix = "part1";
  HistoryWriter::State saved;
  {
    HistoryWriter w(g, p1);
    for (int k = 1; k <= 10; ++k) w.add_step(step_at(g, k * dt, dt));
    saved = w.state();
    w.finalize(false);
  }
  HistoryParams p2 = params("hist_restart");
  p2.prefix = "part2";
  {
    HistoryWriter w(g, p2);
    w.restore(saved);
    for (int k = 11; k <= 24; ++k) w.add_step(step_at(g, k * dt, dt));
    w.finalize();
  }
  for (const char* name : {"siconc", "sithick"}) {
    const auto whole = read("hist_restart/whole.nc", name);
    const auto a = read("hist_restart/part1.nc", name);
    const auto b = read("hist_restart/part2.nc", name);
    ASSERT_EQ(a.size() + b.size(), whole.size()) << name;
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k], whole[k]) << name;
    for (std::size_t k = 0; k < b.size(); ++k) EXPECT_EQ(b[k], whole[a.size() + k]) << name;
  }
}

TEST(History, InterruptedRunLeavesOnlyTemporaryFile) {
  const std::string dir = "hist_interrupted";
  fs::remove_all(dir);
  const Grid g = small_grid();
  {
    HistoryWriter w(g, params(dir));
    for (int k = 1; k <= 6; ++k) w.add_step(step_at(g, k * 21600.0, 21600.0));
  }  // destroyed without finalize (an exception unwinding the driver)
  EXPECT_FALSE(fs::exists(dir + "/hist.nc"));
  EXPECT_TRUE(fs::exists(dir + "/hist.nc.tmp"));
}

TEST(History, ErrorsNameFileAndKey) {
  const Grid g = small_grid();
  HistoryParams p = params("/proc/floes_cannot_write_here");
  HistoryWriter w(g, p);
  try {
    for (int k = 1; k <= 5; ++k) w.add_step(step_at(g, k * 21600.0, 21600.0));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/floes_cannot_write_here"), std::string::npos)
        << e.what();
  }
  Schema s;
  declare_io_config(s);
  Config c = Config::from_yaml(s, "io:\n  history:\n    fields: siconc, sithik\n", "run.yaml");
  try {
    history_params_from_config(c);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("io.history.fields"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sithik"), std::string::npos) << e.what();
  }
  s.add_string("run.start", "2000-01-01", "start");
  s.add_choice("run.calendar", "noleap", {"standard", "noleap", "360_day"}, "calendar");
  Config ok =
      Config::from_yaml(s,
                        "run:\n  start: 2001-05-01 12:00\n  calendar: 360_day\nio:\n  history:\n"
                        "    fields: siconc, sithick\n    interval: 6 hours\n",
                        "run.yaml");
  const HistoryParams hp = history_params_from_config(ok);
  EXPECT_EQ(hp.fields.size(), 2u);
  EXPECT_DOUBLE_EQ(hp.interval, 21600.0);
  EXPECT_EQ(hp.meta.calendar, Calendar::Day360);
  EXPECT_EQ(format_datetime(hp.meta.reference_date), "2001-05-01 12:00:00");
  // A listed field the model does not provide is a clear error.
  HistoryParams p2 = params("hist_missing");
  p2.fields = {"siu"};
  HistoryWriter w2(g, p2);
  EXPECT_THROW(w2.add_step(step_at(g, 3600, 3600)), Error);
}

TEST(ElementSnapshots, RaggedLayout) {
  const std::string path = "elem_snap/elements.nc";
  fs::remove_all("elem_snap");
  ElementSnapshotParams p;
  p.path = path;
  p.interval = 3600.0;
  ElementSnapshotWriter w(p);
  ElementStore st;
  for (int k = 0; k < 3; ++k) {
    ElementInit e;
    e.x = 100.0 * k;
    e.radius = 10.0;
    e.ice_area = 300.0;
    e.ice_volume = 600.0;
    e.vx = 0.1 * k;
    st.add(e);
  }
  std::vector<int> bonds = {2, 1, 1};
  EXPECT_TRUE(w.due(0.0));
  w.maybe_write(0.0, st, &bonds);
  EXPECT_FALSE(w.due(1800.0));
  w.maybe_write(1800.0, st, &bonds);  // not due: nothing written
  st.compact({1, 0, 1});
  w.maybe_write(3600.0, st, nullptr);
  EXPECT_FALSE(fs::exists(path));
  w.finalize();
  ASSERT_TRUE(fs::exists(path));
  int ncid;
  ASSERT_EQ(nc_open(path.c_str(), NC_NOWRITE, &ncid), NC_NOERR);
  int cnt[2];
  nc_get_var_int(ncid, varid(ncid, "element_count"), cnt);
  EXPECT_EQ(cnt[0], 3);
  EXPECT_EQ(cnt[1], 2);
  EXPECT_EQ(att(ncid, varid(ncid, "element_count"), "sample_dimension"), "element");
  long long ids[5];
  nc_get_var_longlong(ncid, varid(ncid, "id"), ids);
  EXPECT_EQ(ids[3], 0);
  EXPECT_EQ(ids[4], 2);
  double h[5];
  nc_get_var_double(ncid, varid(ncid, "thickness"), h);
  EXPECT_DOUBLE_EQ(h[4], 2.0);
  int b[5];
  nc_get_var_int(ncid, varid(ncid, "bond_count"), b);
  EXPECT_EQ(b[0], 2);
  EXPECT_EQ(b[3], 0);
  nc_close(ncid);
}
