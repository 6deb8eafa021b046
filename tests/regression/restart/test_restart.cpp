// R1: exact restart (VERIFICATION.md), through the driver (run_scene) as `floes run` runs it.
//
// Scene restart_scene.yaml: 10 days, 3-hour coupling, history means every 2 days, restart
// files every day. Runs:
//   A  0 -> 10 d in one go (restarts at every day end),
//   B  0 -> 5 d, stops with a restart at 5 d (between the history ends 4 d and 6 d),
//   C  B's restart -> 10 d,
//   D  A's restart at 4 d (a history end) -> 10 d.
// Asserted: restart files byte for byte equal (B's at 5 d = A's at 5 d; C's and D's at 10 d
// = A's), and every history variable with a time dimension of A equals B's records followed
// by C's, and A's records from 4 d on equal D's, bit for bit. The scene runs with the hooke
// contact (thermodynamics, slab ocean with frazil, element creation and removal, contacts)
// and again with the hopkins contact (bonds breaking and ridging as well).
#include <gtest/gtest.h>
#include <netcdf.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/error.hpp"
#include "driver/run_loop.hpp"
#include "io/restart.hpp"

namespace fs = std::filesystem;
using namespace floes;

namespace {

const std::string kScene =
    std::string(FLOES_SOURCE_DIR) + "/tests/regression/restart/restart_scene.yaml";

void run(const std::string& out, std::vector<std::string> sets) {
  const Schema schema = build_schema();
  Config cfg = Config::from_file(schema, kScene);
  for (const auto& s : sets) cfg.set_override(s);
  RunOptions opt;
  opt.out_dir = out;
  opt.progress = false;
  opt.quiet = true;
  ASSERT_EQ(run_scene(cfg, opt), 0);
}

std::string bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  EXPECT_TRUE(f.good()) << path;
  return std::string(std::istreambuf_iterator<char>(f), {});
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

/// Every entry of two bundles equal, doubles bit for bit.
void expect_same_bundle(const StateBundle& a, const StateBundle& b, const std::string& what) {
  EXPECT_EQ(a.texts, b.texts) << what;
  EXPECT_EQ(a.integers, b.integers) << what;
  ASSERT_EQ(a.reals.size(), b.reals.size()) << what;
  for (const auto& [name, v] : a.reals) {
    const auto it = b.reals.find(name);
    ASSERT_NE(it, b.reals.end()) << what << ": " << name;
    EXPECT_TRUE(same_bits(v, it->second)) << what << ": " << name;
  }
}

void expect_same_restart(const std::string& a, const std::string& b) {
  ASSERT_TRUE(fs::exists(a)) << a;
  ASSERT_TRUE(fs::exists(b)) << b;
  expect_same_bundle(read_restart(a), read_restart(b), a + " vs " + b);
  EXPECT_TRUE(bytes(a) == bytes(b)) << a << " and " << b << " differ byte for byte";
}

/// The variables of a history file that have the time dimension first, as doubles, record by
/// record: name -> records (each record the variable's values at one time).
std::map<std::string, std::vector<std::vector<double>>> history(const std::string& path) {
  std::map<std::string, std::vector<std::vector<double>>> out;
  int ncid;
  EXPECT_EQ(nc_open(path.c_str(), NC_NOWRITE, &ncid), NC_NOERR) << path;
  int tdim, nvars;
  EXPECT_EQ(nc_inq_dimid(ncid, "time", &tdim), NC_NOERR) << path;
  size_t nt = 0;
  nc_inq_dimlen(ncid, tdim, &nt);
  nc_inq_nvars(ncid, &nvars);
  for (int v = 0; v < nvars; ++v) {
    char name[NC_MAX_NAME + 1];
    int ndims, dims[NC_MAX_VAR_DIMS];
    nc_inq_var(ncid, v, name, nullptr, &ndims, dims, nullptr);
    if (ndims == 0 || dims[0] != tdim) continue;
    size_t per = 1;
    for (int d = 1; d < ndims; ++d) {
      size_t len;
      nc_inq_dimlen(ncid, dims[d], &len);
      per *= len;
    }
    std::vector<double> all(nt * per);
    if (!all.empty()) {
      EXPECT_EQ(nc_get_var_double(ncid, v, all.data()), NC_NOERR) << name;
    }
    auto& recs = out[name];
    for (size_t t = 0; t < nt; ++t)
      recs.emplace_back(all.begin() + t * per, all.begin() + (t + 1) * per);
  }
  nc_close(ncid);
  return out;
}

/// whole's records [offset, ...) equal parts' records in order (bit for bit, NaN = NaN).
void expect_records(const std::string& whole_path, std::size_t offset,
                    const std::vector<std::string>& part_paths) {
  const auto whole = history(whole_path);
  std::map<std::string, std::vector<std::vector<double>>> joined;
  for (const auto& p : part_paths) {
    for (auto& [name, recs] : history(p)) {
      auto& j = joined[name];
      j.insert(j.end(), recs.begin(), recs.end());
    }
  }
  ASSERT_GT(whole.size(), 5u) << whole_path;
  ASSERT_EQ(whole.size(), joined.size());
  for (const auto& [name, recs] : whole) {
    const auto& j = joined.at(name);
    ASSERT_EQ(recs.size(), offset + j.size()) << name;
    for (std::size_t t = 0; t < j.size(); ++t) {
      EXPECT_TRUE(same_bits(recs[offset + t], j[t])) << name << " record " << offset + t;
    }
  }
}

/// The four runs of the header comment under `root`, with `extra` overrides on the scene.
void run_variant(const std::string& root, const std::vector<std::string>& extra) {
  auto with = [&](std::vector<std::string> sets) {
    sets.insert(sets.begin(), extra.begin(), extra.end());
    return sets;
  };
  run(root + "/A", with({}));
  run(root + "/B", with({"run.duration=5 day", "restart.interval=0"}));
  run(root + "/C", with({"restart.interval=0",
                         "restart.file=" + root + "/B/floes_restart.2000-03-06-00000.nc"}));
  run(root + "/D", with({"restart.interval=0",
                         "restart.file=" + root + "/A/floes_restart.2000-03-05-00000.nc"}));
}

/// B's stop, C's and D's continuation against the continuous run A, bit for bit.
void expect_exact_restarts(const std::string& root) {
  // B stops at 5 d with a restart: the same file as A's mid-run restart at 5 d.
  expect_same_restart(root + "/B/floes_restart.2000-03-06-00000.nc",
                      root + "/A/floes_restart.2000-03-06-00000.nc");
  // 5 d lies inside the history interval (4 d, 6 d]: B writes 2 records, C 3.
  expect_same_restart(root + "/C/floes_restart.2000-03-11-00000.nc",
                      root + "/A/floes_restart.2000-03-11-00000.nc");
  expect_records(root + "/A/floes_history.nc", 0,
                 {root + "/B/floes_history.nc", root + "/C/floes_history.nc"});
  // 4 d is a history interval end.
  expect_same_restart(root + "/D/floes_restart.2000-03-11-00000.nc",
                      root + "/A/floes_restart.2000-03-11-00000.nc");
  expect_records(root + "/A/floes_history.nc", 2, {root + "/D/floes_history.nc"});
}

std::int64_t next_id(const StateBundle& b) {
  return b.integers.at("element.next_id")[0];
}
std::size_t element_count(const StateBundle& b) {
  return b.integers.at("element.id").size();
}

class RestartR1 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all("r1");
    run_variant("r1", {});
  }
};

TEST_F(RestartR1, SceneHasCreationRemovalContactsAndAWarmSlab) {
  const StateBundle d5 = read_restart("r1/A/floes_restart.2000-03-06-00000.nc");
  const StateBundle d10 = read_restart("r1/A/floes_restart.2000-03-11-00000.nc");
  // Removal before the restart, creation after it (ids are never reused).
  EXPECT_LT(element_count(d5), static_cast<std::size_t>(next_id(d5)));
  EXPECT_GT(next_id(d10), next_id(d5));
  // Touching pairs with tangential springs, and a slab that cooled to frazil.
  std::size_t springs = 0;
  for (double v : d5.reals.at("contact.spring_x")) springs += v != 0.0;
  EXPECT_GT(springs, 10u);
  double frazil = 0;
  for (double v : d10.reals.at("thermo.frazil")) frazil += v;
  EXPECT_GT(frazil, 0.0);
}

TEST_F(RestartR1, TenDaysEqualFivePlusRestartPlusFive) {
  expect_exact_restarts("r1");
}

/// The same scene with the hopkins contact: bonds between discs closer than a tenth of the
/// smaller radius, soft and weak enough (E = 1 MPa, sigma_t0 = 2 kPa, sigma_c0 = 10 kPa,
/// c_r = 2 kPa) that the cyclone breaks bonds and ridges the ice through the ten days.
class RestartR1Hopkins : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all("r1_hopkins");
    run_variant("r1_hopkins", {"contact.model=hopkins", "contact.hopkins.initial_bonds=gap",
                               "contact.hopkins.bond_gap=0.1", "contact.hopkins.E=1e6",
                               "contact.hopkins.sigma_t0=2e3", "contact.hopkins.sigma_c0=1e4",
                               "contact.hopkins.c_r=2e3"});
  }
};

TEST_F(RestartR1Hopkins, SceneHasBondsBreakingAndRidgingAfterTheRestart) {
  const StateBundle d5 = read_restart("r1_hopkins/A/floes_restart.2000-03-06-00000.nc");
  const StateBundle d10 = read_restart("r1_hopkins/A/floes_restart.2000-03-11-00000.nc");
  const auto full = [](const StateBundle& b) {
    const auto& c = b.integers.at("bond.counts");  // tension, compression, shear, partial
    return c[0] + c[1] + c[2];
  };
  EXPECT_GT(full(d5), 0);
  EXPECT_GT(full(d10), full(d5));
  EXPECT_GT(d10.integers.at("bond.id_i").size(), 100u);  // bonds still in the table
  const double ridged5 = d5.reals.at("contact.ridged_area")[0];
  const double ridged10 = d10.reals.at("contact.ridged_area")[0];
  EXPECT_GT(ridged5, 0.0);
  EXPECT_GT(ridged10, ridged5);
  EXPECT_LT(element_count(d5), static_cast<std::size_t>(next_id(d5)));
  EXPECT_GT(next_id(d10), next_id(d5));
}

TEST_F(RestartR1Hopkins, TenDaysEqualFivePlusRestartPlusFive) {
  expect_exact_restarts("r1_hopkins");
}

TEST_F(RestartR1, IncompatibleGridIsAClearErrorNamingTheFile) {
  const std::string file = "r1/B/floes_restart.2000-03-06-00000.nc";
  const Schema schema = build_schema();
  Config cfg = Config::from_file(schema, kScene);
  cfg.set_override("grid.nx=5");
  cfg.set_override("grid.ny=5");
  cfg.set_override("restart.file=" + file);
  RunOptions opt;
  opt.out_dir = "r1/E";
  opt.quiet = true;
  opt.progress = false;
  try {
    run_scene(cfg, opt);
    FAIL() << "restart from a 6 x 6 grid into a 5 x 5 grid was accepted";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(file), std::string::npos) << m;
    EXPECT_NE(m.find("grid=6x6"), std::string::npos) << m;
    EXPECT_NE(m.find("grid=5x5"), std::string::npos) << m;
  }
}

TEST_F(RestartR1, OtherContactModelIsAClearError) {
  const std::string file = "r1/B/floes_restart.2000-03-06-00000.nc";
  try {
    run("r1/G", {"contact.model=hopkins", "restart.file=" + file});
    FAIL() << "a hooke restart was accepted by a hopkins run";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(file), std::string::npos) << m;
    EXPECT_NE(m.find("contact=hooke"), std::string::npos) << m;
    EXPECT_NE(m.find("contact=hopkins"), std::string::npos) << m;
  }
}

TEST_F(RestartR1, OtherVersionIsAClearError) {
  StateBundle b = read_restart("r1/B/floes_restart.2000-03-06-00000.nc");
  b.texts["floes_version"] = "0.0.1";
  const std::string file = "r1/old_version.nc";
  write_restart(file, b);
  try {
    run("r1/F", {"restart.file=" + file});
    FAIL() << "restart from another version was accepted";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(file), std::string::npos) << m;
    EXPECT_NE(m.find("0.0.1"), std::string::npos) << m;
  }
}

TEST(RestartFile, RoundTripIsExact) {
  StateBundle b;
  const double nan_payload = [] {
    std::uint64_t bits = 0x7ff8000000000123ull;
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }();
  b.reals["a.values"] = {0.1,
                         -0.0,
                         1e-310,
                         std::numeric_limits<double>::infinity(),
                         -std::numeric_limits<double>::max(),
                         nan_payload,
                         1.0 / 3.0};
  b.reals["a.empty"] = {};
  b.integers["b.ids"] = {0, -1, std::numeric_limits<std::int64_t>::max(),
                         std::numeric_limits<std::int64_t>::min()};
  b.integers["b.empty"] = {};
  b.texts["version"] = "1.2.3";
  b.texts["empty_text"] = "";
  fs::remove_all("rt");
  write_restart("rt/state.nc", b);
  EXPECT_FALSE(fs::exists("rt/state.nc.tmp"));
  const StateBundle r = read_restart("rt/state.nc");
  expect_same_bundle(b, r, "round trip");
}

TEST(RestartFile, ErrorsNameTheFileAndVariable) {
  try {
    read_restart("rt/missing.nc");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rt/missing.nc"), std::string::npos) << e.what();
  }
  fs::create_directories("rt");
  std::ofstream("rt/not_netcdf.nc") << "not a netCDF file\n";
  try {
    read_restart("rt/not_netcdf.nc");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rt/not_netcdf.nc"), std::string::npos) << e.what();
  }
  StateBundle bad;
  bad.reals["bad name"] = {1.0};
  try {
    write_restart("rt/bad.nc", bad);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'bad name'"), std::string::npos) << e.what();
  }
  // A 2-D variable is not a restart array.
  int ncid, d[2], v;
  ASSERT_EQ(nc_create("rt/two_d.nc", NC_CLOBBER | NC_NETCDF4, &ncid), NC_NOERR);
  nc_def_dim(ncid, "a", 2, &d[0]);
  nc_def_dim(ncid, "b", 2, &d[1]);
  nc_def_var(ncid, "field", NC_DOUBLE, 2, d, &v);
  nc_close(ncid);
  try {
    read_restart("rt/two_d.nc");
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("rt/two_d.nc"), std::string::npos) << m;
    EXPECT_NE(m.find("'field'"), std::string::npos) << m;
  }
}

}  // namespace
