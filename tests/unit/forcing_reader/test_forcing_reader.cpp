// ForcingReader: linear interpolation in time (exact for linear-in-time data), CF time units,
// the three calendars and their aliases, cyclic climatologies, unit conversion with
// UDUNITS-2, bilinear lat/lon regridding (exact for fields linear in lat and lon, longitude
// wrap), and every input error with its message.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "grid/grid.hpp"
#include "io/forcing_reader.hpp"
#include "nc_test_file.hpp"

using namespace floes;
using floes::test::TestFile;
using floes::test::TestVar;

namespace {

std::string tmp(const std::string& name) {
  return testing::TempDir() + "forcing_" + name + ".nc";
}

// 4 x 3 cells of 10 km, plane projection labelled at 75 N, 0 E about its centre.
Grid small_grid() {
  ProjectionParams p;
  p.kind = Projection::Plane;
  p.ref_lat_deg = 75.0;
  p.ref_lon_deg = 0.0;
  p.pole_x = 20e3;
  p.pole_y = 15e3;
  return Grid::uniform(4, 3, 0.0, 0.0, 10e3, 10e3, p);
}

ForcingReaderOptions opts(const std::string& start, Calendar cal, bool cyclic = false) {
  ForcingReaderOptions o;
  o.model_start = parse_datetime(start);
  o.model_calendar = cal;
  o.cyclic = cyclic;
  o.cyclic_key = "forcing.files.atmosphere.cyclic";
  return o;
}

TestFile on_grid(const Grid& g, std::vector<double> times, TestVar v) {
  TestFile f;
  f.ny = g.ny();
  f.nx = g.nx();
  f.times = std::move(times);
  f.vars.push_back(std::move(v));
  return f;
}

// Expect an InputError whose message holds every one of `parts`.
template <class F>
void expect_error(F&& f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no error thrown";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const auto& p : parts)
      EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  }
}

}  // namespace

TEST(ForcingReader, LinearInTimeIsExact) {
  const Grid g = small_grid();
  // v = 2 + 0.5 t_h + 10 i + 100 j, hourly records 0..5 h.
  const std::string path = tmp("linear");
  on_grid(g, {0, 1, 2, 3, 4, 5},
          {"tas", "K", [](int k, int j, int i) { return 2.0 + 0.5 * k + 10 * i + 100 * j; }})
      .write(path);
  ForcingReader r(path, g, opts("2000-01-01", Calendar::NoLeap));
  const int v = r.add_variable("tas", "K", 0.0);
  EXPECT_FALSE(r.regridded(v));
  std::vector<double> out;
  // In order, then out of order (the two-record cache must not evict the record in use).
  for (double th : {0.0, 0.25, 1.0, 2.7, 4.999, 5.0, 2.0, 4.0, 2.5, 0.5, 4.5, 1.0, 3.2}) {
    r.values(v, th * 3600.0, out);
    for (int j = 0; j < g.ny(); ++j)
      for (int i = 0; i < g.nx(); ++i)
        EXPECT_NEAR(out[g.index(i, j)], 2.0 + 0.5 * th + 10 * i + 100 * j, 1e-12) << th;
  }
  // Model start after the axis reference: model time 0 is file hour 2.
  ForcingReader r2(path, g, opts("2000-01-01 02:00:00", Calendar::NoLeap));
  const int v2 = r2.add_variable("tas", "K", 0.0);
  r2.values(v2, 1800.0, out);
  EXPECT_NEAR(out[0], 2.0 + 0.5 * 2.5, 1e-12);
}

TEST(ForcingReader, CfTimeUnits) {
  CfTimeUnits u = parse_cf_time_units("days since 1900-1-1 0:0:0", "f");
  EXPECT_EQ(u.scale, 86400.0);
  EXPECT_EQ(u.reference.year, 1900);
  EXPECT_EQ(u.reference.month, 1);
  u = parse_cf_time_units("hours since 2000-03-01T06:30:00Z", "f");
  EXPECT_EQ(u.scale, 3600.0);
  EXPECT_EQ(u.reference.hour, 6);
  EXPECT_EQ(u.reference.minute, 30);
  u = parse_cf_time_units("seconds since 1990-05-01", "f");
  EXPECT_EQ(u.scale, 1.0);
  EXPECT_EQ(u.reference.day, 1);
  EXPECT_THROW(parse_cf_time_units("days after 2000-01-01", "f"), InputError);
  EXPECT_THROW(parse_cf_time_units("fortnights since 2000-01-01", "f"), InputError);
  EXPECT_THROW(parse_cf_time_units("days since 2000-01-01 00:00 +05:00", "f"), InputError);
}

TEST(ForcingReader, ThreeCalendarsAndAliases) {
  // Daily records from 1999-12-01 holding the day number; model start 2000-03-01 00:00 in
  // the same calendar: Dec + Jan + Feb = 31 + 31 + 29 = 91 days (standard),
  // 31 + 31 + 28 = 90 (noleap), 3 x 30 = 90 (360_day).
  const Grid g = small_grid();
  struct Case {
    std::string cf;
    Calendar cal;
    double days;
  };
  for (const Case& c :
       {Case{"standard", Calendar::Standard, 91}, Case{"gregorian", Calendar::Standard, 91},
        Case{"proleptic_gregorian", Calendar::Standard, 91}, Case{"noleap", Calendar::NoLeap, 90},
        Case{"365_day", Calendar::NoLeap, 90}, Case{"360_day", Calendar::Day360, 90}}) {
    TestFile f = on_grid(g, {}, {"tas", "K", [](int k, int, int) { return 1.0 * k; }});
    for (int d = 0; d < 120; ++d) f.times.push_back(d);
    f.time_units = "days since 1999-12-01";
    f.calendar = c.cf;
    const std::string path = tmp("cal_" + c.cf);
    f.write(path);
    ForcingReader r(path, g, opts("2000-03-01", c.cal));
    EXPECT_EQ(r.file_calendar(), c.cal) << c.cf;
    const int v = r.add_variable("tas", "K", 0.0);
    std::vector<double> out;
    r.values(v, 0.0, out);
    EXPECT_NEAR(out[0], c.days, 1e-12) << c.cf;
    r.values(v, 5.5 * 86400.0, out);  // half a day on: linear between days
    EXPECT_NEAR(out[5], c.days + 5.5, 1e-9) << c.cf;
  }
  // No calendar attribute: CF's default, the standard calendar.
  TestFile f = on_grid(g, {0, 100}, {"tas", "K", [](int k, int, int) { return 100.0 * k; }});
  f.time_units = "days since 1999-12-01";
  f.calendar = "";
  f.write(tmp("cal_none"));
  ForcingReader r(tmp("cal_none"), g, opts("2000-03-01", Calendar::Standard));
  EXPECT_EQ(r.file_calendar(), Calendar::Standard);
}

TEST(ForcingReader, ModelAndFileCalendarsDifferByYearFraction) {
  // Model noleap 2000-07-02 12:00 is day 182.5 of 365: half the year. In a 360_day file that
  // is day 180 of 2000.
  const Grid g = small_grid();
  TestFile f = on_grid(g, {0, 360}, {"tas", "K", [](int k, int, int) { return 360.0 * k; }});
  f.time_units = "days since 2000-01-01";
  f.calendar = "360_day";
  f.write(tmp("calmix"));
  ForcingReader r(tmp("calmix"), g, opts("2000-01-01", Calendar::NoLeap));
  const int v = r.add_variable("tas", "K", 0.0);
  std::vector<double> out;
  r.values(v, 182.5 * 86400.0, out);
  EXPECT_NEAR(out[0], 180.0, 1e-9);
  EXPECT_NEAR(r.file_time(182.5 * 86400.0), 180.0 * 86400.0, 1e-6);
}

TEST(ForcingReader, CyclicNormalYearWraps) {
  // Noleap normal year: daily means at day + 0.5 holding their time in days.
  const Grid g = small_grid();
  TestFile f = on_grid(g, {}, {"tas", "K", [](int k, int, int) { return k + 0.5; }});
  for (int d = 0; d < 365; ++d) f.times.push_back(d + 0.5);
  f.time_units = "days since 2000-01-01";
  f.write(tmp("cyclic"));
  ForcingReader r(tmp("cyclic"), g, opts("2000-03-01", Calendar::NoLeap, true));
  const int v = r.add_variable("tas", "K", 0.0);
  EXPECT_NO_THROW(r.check_coverage(0, 1e9));
  std::vector<double> out;
  // 2001-01-01 00:00 is midway between the last record (day 364.5 -> 364.5) and the first
  // one a year later (day 365.5 -> 0.5): (364.5 + 0.5) / 2.
  const double t_newyear = 306.0 * 86400.0;  // 2000-03-01 + 306 days = 2001-01-01 (noleap)
  r.values(v, t_newyear, out);
  EXPECT_NEAR(out[0], 182.5, 1e-12);
  r.values(v, t_newyear - 0.25 * 86400.0, out);  // day 364.75: 3/4 of the way from 364.5
  EXPECT_NEAR(out[0], 364.5 + 0.25 * (0.5 - 364.5) / 1.0, 1e-9);
  // Any later year: 2003-06-15 12:00 is day 165.5 of its year.
  const double t = (306.0 + 2 * 365 + 165.5) * 86400.0;
  r.values(v, t, out);
  EXPECT_NEAR(out[0], 165.5, 1e-9);
  // A standard-calendar model reads the noleap normal year by year fraction: 2004-03-01 is
  // 60 days into the 366 of 2004, i.e. day 365 * 60 / 366 of the file's year.
  ForcingReader rs(tmp("cyclic"), g, opts("2004-03-01", Calendar::Standard, true));
  const int vs = rs.add_variable("tas", "K", 0.0);
  rs.values(vs, 0.0, out);
  EXPECT_NEAR(out[0], 60.0 / 366.0 * 365.0, 1e-9);
}

TEST(ForcingReader, CyclicFileLongerThanAYearIsAnError) {
  const Grid g = small_grid();
  TestFile f = on_grid(g, {0, 200, 400}, {"tas", "K", [](int, int, int) { return 1.0; }});
  f.time_units = "days since 2000-01-01";
  f.write(tmp("cyclic_long"));
  expect_error(
      [&] { ForcingReader r(tmp("cyclic_long"), g, opts("2000-01-01", Calendar::NoLeap, true)); },
      {tmp("cyclic_long"), "at most one year", "365 days", "2000-01-01 00:00:00",
       "forcing.files.atmosphere.cyclic"});
}

TEST(ForcingReader, UnitConversions) {
  const Grid g = small_grid();
  TestFile f = on_grid(g, {0, 1}, {"tas", "degC", [](int k, int, int i) { return -1.8 + k + i; }});
  f.vars.push_back({"prra", "mm/day", [](int, int, int) { return 86.4; }});
  f.vars.push_back({"sos", "psu", [](int, int, int) { return 34.5; }});
  f.vars.push_back({"rlds", "kW m-2", [](int, int, int) { return 0.25; }});
  // Packed: raw short 1000 -> 1000 * 0.01 + 1000 = 1010 hPa.
  TestVar packed{"psl", "hPa", [](int, int, int) { return 1000.0; }};
  packed.scale_factor = 0.01;
  packed.add_offset = 1000.0;
  f.vars.push_back(packed);
  f.write(tmp("units"));
  ForcingReader r(tmp("units"), g, opts("2000-01-01", Calendar::NoLeap));
  const int t = r.add_variable("tas", "K", 0.0);
  const int p = r.add_variable("prra", "kg m-2 s-1", 0.0);
  const int s = r.add_variable("sos", "1e-3", 0.0);
  const int l = r.add_variable("rlds", "W m-2", 0.0);
  const int q = r.add_variable("psl", "Pa", 0.0);
  std::vector<double> out;
  r.values(t, 0.0, out);
  EXPECT_NEAR(out[g.index(0, 0)], 271.35, 1e-12);  // -1.8 degC
  EXPECT_NEAR(out[g.index(3, 2)], 274.35, 1e-12);
  r.values(p, 0.0, out);  // 86.4 mm/day = 1e-6 m s-1 of water = 1e-3 kg m-2 s-1
  EXPECT_NEAR(out[0], 1e-3, 1e-15);
  r.values(s, 0.0, out);
  EXPECT_NEAR(out[0], 34.5, 1e-12);
  r.values(l, 0.0, out);
  EXPECT_NEAR(out[0], 250.0, 1e-10);
  r.values(q, 0.0, out);  // (1000 * 0.01 + 1000) hPa = 101000 Pa
  EXPECT_NEAR(out[0], 101000.0, 1e-8);
}

TEST(ForcingReader, LatLonRegriddingIsExactForLinearFields) {
  // f = 3 + 0.2 lat - 0.05 lon on a regional lat/lon grid (latitude descending, as in many
  // reanalyses); bilinear interpolation in (lat, lon) is exact at every cell centre.
  ProjectionParams p;
  p.kind = Projection::Plane;
  p.ref_lat_deg = 75.0;
  p.ref_lon_deg = 10.0;
  p.pole_x = 200e3;
  p.pole_y = 150e3;
  const Grid g = Grid::uniform(20, 15, 0.0, 0.0, 20e3, 20e3, p);
  TestFile f;
  f.latlon = true;
  for (double la = 80.0; la >= 70.0 - 1e-9; la -= 0.5) f.lat.push_back(la);
  for (double lo = -20.0; lo <= 40.0 + 1e-9; lo += 0.75) f.lon.push_back(lo);
  f.times = {0, 6};
  const auto lat = f.lat, lon = f.lon;
  f.vars.push_back({"tas", "K", [lat, lon](int k, int j, int i) {
                      return 3.0 + 0.2 * lat[j] - 0.05 * lon[i] + k;
                    }});
  f.write(tmp("latlon"));
  ForcingReader r(tmp("latlon"), g, opts("2000-01-01", Calendar::NoLeap));
  const int v = r.add_variable("tas", "K", 0.0);
  EXPECT_TRUE(r.regridded(v));
  std::vector<double> out;
  r.values(v, 3 * 3600.0, out);
  double worst = 0;
  for (std::size_t c = 0; c < g.size(); ++c)
    worst = std::max(worst, std::fabs(out[c] - (3.0 + 0.2 * g.lat()[c] - 0.05 * g.lon()[c] + 0.5)));
  EXPECT_LT(worst, 1e-11);
}

TEST(ForcingReader, GlobalLongitudeWraps) {
  // A global 5-degree grid in 0..355 E holding the column index: a cell at 2.5 W = 357.5 E
  // lies half way between 355 E (index 71) and 360 E = 0 E (index 0).
  for (double ref_lon : {-2.5, 357.5, 177.5}) {
    ProjectionParams p;
    p.kind = Projection::Plane;
    p.ref_lat_deg = 60.0;
    p.ref_lon_deg = ref_lon;
    const Grid g = Grid::uniform(1, 1, -500.0, -500.0, 1000.0, 1000.0, p);
    TestFile f;
    f.latlon = true;
    for (double la = -87.5; la <= 87.5; la += 5.0) f.lat.push_back(la);
    for (int i = 0; i < 72; ++i) f.lon.push_back(5.0 * i);
    f.times = {0};
    f.vars.push_back({"uas", "m s-1", [](int, int, int i) { return 1.0 * i; }});
    f.write(tmp("global"));
    ForcingReader r(tmp("global"), g, opts("2000-01-01", Calendar::NoLeap));
    const int v = r.add_variable("uas", "m s-1", 0.0);
    std::vector<double> out;
    r.values(v, 0.0, out);
    const double expected = ref_lon == 177.5 ? 35.5 : 0.5 * (71.0 + 0.0);
    EXPECT_NEAR(out[0], expected, 1e-9) << ref_lon;
  }
}

TEST(ForcingReader, PolarCapOfAGlobalGridTakesTheLastRow) {
  // Global 5-degree grid with rows at -87.5 .. 87.5 holding 100 j + i: a cell at 89 N (or
  // 89 S), 2.5 W takes the last (first) row interpolated in longitude.
  for (double ref_lat : {89.0, -89.0}) {
    ProjectionParams p;
    p.kind = Projection::Plane;
    p.ref_lat_deg = ref_lat;
    p.ref_lon_deg = -2.5;
    const Grid g = Grid::uniform(1, 1, -500.0, -500.0, 1000.0, 1000.0, p);
    TestFile f;
    f.latlon = true;
    for (double la = -87.5; la <= 87.5; la += 5.0) f.lat.push_back(la);
    for (int i = 0; i < 72; ++i) f.lon.push_back(5.0 * i);
    f.times = {0};
    f.vars.push_back({"tas", "K", [](int, int j, int i) { return 100.0 * j + i; }});
    f.write(tmp("polar"));
    ForcingReader r(tmp("polar"), g, opts("2000-01-01", Calendar::NoLeap));
    const int v = r.add_variable("tas", "K", 0.0);
    std::vector<double> out;
    r.values(v, 0.0, out);
    EXPECT_NEAR(out[0], (ref_lat > 0 ? 3500.0 : 0.0) + 35.5, 1e-9) << ref_lat;
  }
}

TEST(ForcingReader, FillOverLandTakesTheLandValue) {
  Grid g = small_grid();
  std::vector<std::uint8_t> mask(g.size(), 1);
  mask[g.index(0, 0)] = 0;
  g.set_mask(mask);
  TestVar v{"tos", "degC", [](int, int j, int i) { return i == 0 && j == 0 ? 1e20 : 0.0; }};
  v.has_fill = true;
  on_grid(g, {0, 1}, v).write(tmp("landfill"));
  ForcingReader r(tmp("landfill"), g, opts("2000-01-01", Calendar::NoLeap));
  const int id = r.add_variable("tos", "K", 271.35);
  std::vector<double> out;
  r.values(id, 1800.0, out);
  EXPECT_EQ(out[g.index(0, 0)], 271.35);
  EXPECT_NEAR(out[g.index(1, 0)], 273.15, 1e-12);
}

// ---- Errors: one message naming file, variable and time -------------------------------

TEST(ForcingReaderErrors, MissingFile) {
  const Grid g = small_grid();
  expect_error(
      [&] { ForcingReader r("/nonexistent/forcing.nc", g, opts("2000-01-01", Calendar::NoLeap)); },
      {"/nonexistent/forcing.nc", "not found"});
}

TEST(ForcingReaderErrors, MissingVariable) {
  const Grid g = small_grid();
  on_grid(g, {0, 1}, {"tas", "K", [](int, int, int) { return 250.0; }}).write(tmp("missvar"));
  ForcingReader r(tmp("missvar"), g, opts("2000-01-01", Calendar::NoLeap));
  expect_error([&] { r.add_variable("huss", "kg kg-1", 0.0); },
               {tmp("missvar"), "variable 'huss' not found", "tas"});
}

TEST(ForcingReaderErrors, WrongDimensions) {
  const Grid g = small_grid();
  TestFile f;
  f.ny = 5;  // grid has 3 x 4
  f.nx = 4;
  f.times = {0, 1};
  f.vars.push_back({"tas", "K", [](int, int, int) { return 250.0; }});
  f.write(tmp("dims"));
  ForcingReader r(tmp("dims"), g, opts("2000-01-01", Calendar::NoLeap));
  expect_error(
      [&] { r.add_variable("tas", "K", 0.0); },
      {tmp("dims"), "variable 'tas'", "wrong dimensions", "(time=2, y=5, x=4)", "(y, x) = (3, 4)"});
}

TEST(ForcingReaderErrors, TimesThatDoNotCoverTheRun) {
  const Grid g = small_grid();
  on_grid(g, {0, 24}, {"tas", "K", [](int, int, int) { return 250.0; }}).write(tmp("cover"));
  ForcingReader r(tmp("cover"), g, opts("2000-01-01", Calendar::NoLeap));
  const int v = r.add_variable("tas", "K", 0.0);
  EXPECT_NO_THROW(r.check_coverage(0.0, 86400.0));
  expect_error([&] { r.check_coverage(0.0, 2 * 86400.0); },
               {tmp("cover"), "variable 'tas'", "no data for 2000-01-03 00:00:00",
                "2000-01-01 00:00:00 to 2000-01-02 00:00:00", "forcing.files.atmosphere.cyclic"});
  std::vector<double> out;
  expect_error([&] { r.values(v, 86400.0 + 60.0, out); },
               {tmp("cover"), "variable 'tas'", "no data for 2000-01-02 00:01:00"});
  // Model start before the first record.
  ForcingReader early(tmp("cover"), g, opts("1999-12-31 23:00:00", Calendar::NoLeap));
  const int ve = early.add_variable("tas", "K", 0.0);
  expect_error([&] { early.values(ve, 0.0, out); }, {"no data for 1999-12-31 23:00:00"});
}

TEST(ForcingReaderErrors, NaNOverOcean) {
  const Grid g = small_grid();
  on_grid(g, {0, 1, 2},
          {"tas", "K",
           [](int k, int j, int i) {
             return k == 2 && i == 2 && j == 1 ? std::numeric_limits<double>::quiet_NaN() : 250.0;
           }})
      .write(tmp("nan"));
  ForcingReader r(tmp("nan"), g, opts("2000-01-01", Calendar::NoLeap));
  const int v = r.add_variable("tas", "K", 0.0);
  std::vector<double> out;
  EXPECT_NO_THROW(r.values(v, 0.5 * 3600.0, out));
  expect_error([&] { r.values(v, 1.5 * 3600.0, out); },
               {tmp("nan"), "variable 'tas'", "2000-01-01 02:00:00", "record 2", "(i, j) = (2, 1)",
                "no fill"});
}

TEST(ForcingReaderErrors, FillValueOverOcean) {
  const Grid g = small_grid();
  TestVar v{"tos", "degC", [](int, int j, int i) { return i == 3 && j == 0 ? -999.0 : 0.0; }};
  v.has_fill = true;
  v.fill = -999.0;
  on_grid(g, {0, 1}, v).write(tmp("fill"));
  ForcingReader r(tmp("fill"), g, opts("2000-01-01", Calendar::NoLeap));
  const int id = r.add_variable("tos", "K", 0.0);
  std::vector<double> out;
  expect_error(
      [&] { r.values(id, 0.0, out); },
      {tmp("fill"), "variable 'tos'", "2000-01-01 00:00:00", "_FillValue", "(i, j) = (3, 0)"});
}

TEST(ForcingReaderErrors, IncompatibleAndMissingUnits) {
  const Grid g = small_grid();
  TestFile f = on_grid(g, {0, 1}, {"uas", "K", [](int, int, int) { return 1.0; }});
  f.vars.push_back({"vas", "", [](int, int, int) { return 1.0; }});
  f.write(tmp("badunits"));
  ForcingReader r(tmp("badunits"), g, opts("2000-01-01", Calendar::NoLeap));
  expect_error([&] { r.add_variable("uas", "m s-1", 0.0); },
               {tmp("badunits"), "variable 'uas'", "units 'K'", "do not convert to 'm s-1'"});
  expect_error([&] { r.add_variable("vas", "m s-1", 0.0); },
               {tmp("badunits"), "variable 'vas'", "no units attribute"});
}

TEST(ForcingReaderErrors, RegionalGridNotCoveringAnOceanCell) {
  const Grid g = small_grid();  // about 75 N, 0 E
  TestFile f;
  f.latlon = true;
  f.lat = {60.0, 70.0};  // ends south of the grid
  f.lon = {-10.0, 10.0};
  f.times = {0};
  f.vars.push_back({"tas", "K", [](int, int, int) { return 250.0; }});
  f.write(tmp("regional"));
  ForcingReader r(tmp("regional"), g, opts("2000-01-01", Calendar::NoLeap));
  expect_error(
      [&] { r.add_variable("tas", "K", 0.0); },
      {tmp("regional"), "variable 'tas'", "lies outside its lat/lon grid", "lat 60 to 70"});
}

TEST(ForcingReaderErrors, NoTimeAxisAndBadCalendar) {
  const Grid g = small_grid();
  TestFile f = on_grid(g, {0, 1}, {"tas", "K", [](int, int, int) { return 250.0; }});
  f.time_units = "hours";
  f.write(tmp("notime"));
  expect_error([&] { ForcingReader r(tmp("notime"), g, opts("2000-01-01", Calendar::NoLeap)); },
               {tmp("notime"), "no CF time axis"});
  f.time_units = "hours since 2000-01-01";
  f.calendar = "julian";
  f.write(tmp("julian"));
  expect_error([&] { ForcingReader r(tmp("julian"), g, opts("2000-01-01", Calendar::NoLeap)); },
               {tmp("julian"), "variable 'time'", "calendar 'julian' is not supported"});
}
