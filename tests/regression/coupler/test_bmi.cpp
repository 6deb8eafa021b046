// The BMI contract of floes::Bmi (coupler/include/floes/bmi.hpp) on the example scene
// (coupler/examples/slab_scene.yaml: 16 x 8 cells of 10 km, hourly coupling, one day).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "floes/bmi.hpp"
#include "grid/grid.hpp"
#include "model/coupling_fields.hpp"
#include "model/model.hpp"

namespace {

const std::string kScene = std::string(FLOES_SOURCE_DIR) + "/coupler/examples/slab_scene.yaml";
constexpr int kNx = 16, kNy = 8, kN = kNx * kNy;

// Expect `f` to throw E with a message containing every one of `parts`.
template <class E, class F>
void expect_error(F&& f, std::vector<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no error thrown; expected one containing '" << parts.front() << "'";
  } catch (const E& e) {
    const std::string msg = e.what();
    for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << msg;
  }
}

class BmiTest : public ::testing::Test {
 protected:
  void SetUp() override { bmi.initialize(kScene); }
  floes::Bmi bmi;
};

TEST_F(BmiTest, ComponentAndVariableLists) {
  EXPECT_EQ(bmi.get_component_name(), "floes");
  const auto in = bmi.get_input_var_names();
  const auto out = bmi.get_output_var_names();
  ASSERT_EQ(bmi.get_input_item_count(), static_cast<int>(in.size()));
  ASSERT_EQ(bmi.get_output_item_count(), static_cast<int>(out.size()));
  ASSERT_EQ(in.size(), floes::import_field_info().size());
  ASSERT_EQ(out.size(), floes::export_field_info().size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    EXPECT_EQ(in[k], floes::import_field_info()[k].name);
    EXPECT_EQ(bmi.get_var_units(in[k]), floes::import_field_info()[k].units);
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    EXPECT_EQ(out[k], floes::export_field_info()[k].name);
    EXPECT_EQ(bmi.get_var_units(out[k]), floes::export_field_info()[k].units);
  }
  // The NUOPC names of PHYSICS §8 with their units.
  for (const char* n :
       {"So_t", "So_s", "So_u", "So_v", "So_dhdx", "So_dhdy", "Fioo_q", "Sa_u", "Sa_v", "Sa_tbot",
        "Sa_shum", "Sa_pbot", "Faxa_lwdn", "Faxa_swdn", "Faxa_snow", "Faxa_rain"}) {
    EXPECT_NE(std::find(in.begin(), in.end(), n), in.end()) << n;
  }
  for (const char* n :
       {"Si_ifrac", "Si_t", "Si_vice", "Si_vsno", "Faii_taux", "Faii_tauy", "Fioi_melth",
        "Fioi_swpen", "Fioi_meltw", "Fioi_salt", "Fioi_taux", "Fioi_tauy"}) {
    EXPECT_NE(std::find(out.begin(), out.end(), n), out.end()) << n;
  }
  EXPECT_EQ(bmi.get_var_units("So_t"), "K");
  EXPECT_EQ(bmi.get_var_units("Sa_u"), "m s-1");
  EXPECT_EQ(bmi.get_var_units("Faxa_swdn"), "W m-2");
  EXPECT_EQ(bmi.get_var_units("Fioi_melth"), "W m-2");
  EXPECT_EQ(bmi.get_var_units("Fioi_meltw"), "kg m-2 s-1");
  EXPECT_EQ(bmi.get_var_units("Fioi_taux"), "N m-2");
  EXPECT_EQ(bmi.get_var_units("Si_ifrac"), "1");
}

TEST_F(BmiTest, VariableTypesSizesGridLocation) {
  for (const auto& names : {bmi.get_input_var_names(), bmi.get_output_var_names()}) {
    for (const auto& n : names) {
      EXPECT_EQ(bmi.get_var_type(n), "double") << n;
      EXPECT_EQ(bmi.get_var_itemsize(n), 8) << n;
      EXPECT_EQ(bmi.get_var_nbytes(n), 8 * kN) << n;
      EXPECT_EQ(bmi.get_var_grid(n), 0) << n;
      EXPECT_EQ(bmi.get_var_location(n), "node") << n;
    }
  }
}

TEST_F(BmiTest, Grid) {
  EXPECT_EQ(bmi.get_grid_rank(0), 2);
  EXPECT_EQ(bmi.get_grid_size(0), kN);
  EXPECT_EQ(bmi.get_grid_type(0), "uniform_rectilinear");
  int shape[2] = {0, 0};
  bmi.get_grid_shape(0, shape);
  EXPECT_EQ(shape[0], kNy);  // BMI order: y (slowest) first
  EXPECT_EQ(shape[1], kNx);
  double spacing[2], origin[2];
  bmi.get_grid_spacing(0, spacing);
  bmi.get_grid_origin(0, origin);
  EXPECT_EQ(spacing[0], 10e3);
  EXPECT_EQ(spacing[1], 10e3);
  EXPECT_EQ(origin[0], 5e3);  // centre of the first row and column (grid.x0 = y0 = 0)
  EXPECT_EQ(origin[1], 5e3);
  std::vector<double> x(kNx), y(kNy);
  bmi.get_grid_x(0, x.data());
  bmi.get_grid_y(0, y.data());
  for (int i = 0; i < kNx; ++i) EXPECT_EQ(x[i], 5e3 + 10e3 * i);
  for (int j = 0; j < kNy; ++j) EXPECT_EQ(y[j], 5e3 + 10e3 * j);
  EXPECT_EQ(bmi.get_grid_node_count(0), kN);
  EXPECT_EQ(bmi.get_grid_edge_count(0), (kNx - 1) * kNy + kNx * (kNy - 1));
  EXPECT_EQ(bmi.get_grid_face_count(0), (kNx - 1) * (kNy - 1));
  std::vector<double> area(kN);
  bmi.get_grid_cell_area(0, area.data());
  for (double a : area) EXPECT_EQ(a, 1e8);
  std::vector<int> mask(kN);
  bmi.get_grid_mask(0, mask.data());
  int ocean = 0;
  for (int m : mask) ocean += m;
  EXPECT_EQ(ocean, kNx * 6);  // the 60 km channel: 6 of the 8 rows are ocean
  double z;
  int conn;
  expect_error<floes::ArgumentError>([&] { bmi.get_grid_z(0, &z); }, {"get_grid_z", "rank 2"});
  expect_error<floes::ArgumentError>([&] { bmi.get_grid_face_nodes(0, &conn); },
                                     {"get_grid_face_nodes", "structured"});
  expect_error<floes::ArgumentError>([&] { bmi.get_grid_rank(1); },
                                     {"get_grid_rank", "grid 1 does not exist"});
  expect_error<floes::ArgumentError>([&] { bmi.get_grid_shape(-1, shape); }, {"grid -1"});
}

TEST_F(BmiTest, Times) {
  EXPECT_EQ(bmi.get_time_units(), "s");
  EXPECT_EQ(bmi.get_start_time(), 0.0);
  EXPECT_EQ(bmi.get_end_time(), 86400.0);
  EXPECT_EQ(bmi.get_time_step(), 3600.0);
  EXPECT_EQ(bmi.get_current_time(), 0.0);
  bmi.update();
  EXPECT_EQ(bmi.get_current_time(), 3600.0);
  EXPECT_EQ(bmi.model().time(), 3600.0);
  bmi.update_until(3 * 3600.0);
  EXPECT_EQ(bmi.get_current_time(), 10800.0);
  EXPECT_EQ(bmi.model().stats().coupling_steps, 3);
  bmi.update_until(10800.0);  // zero intervals: nothing happens
  EXPECT_EQ(bmi.model().stats().coupling_steps, 3);

  expect_error<floes::ArgumentError>([&] { bmi.update_until(10800.0 + 1800.0); },
                                     {"update_until(12600 s)", "whole number of coupling intervals",
                                      "run.coupling_interval = 3600 s", "10800 s and 14400 s"});
  expect_error<floes::ArgumentError>([&] { bmi.update_until(3600.0); },
                                     {"update_until(3600 s)", "before the current time 10800 s"});
  expect_error<floes::ArgumentError>([&] { bmi.update_until(1e4); }, {"before the current time"});
  expect_error<floes::ArgumentError>([&] { bmi.update_until(std::nan("")); }, {"finite"});
  // Failed calls leave the model where it was.
  EXPECT_EQ(bmi.get_current_time(), 10800.0);
  EXPECT_EQ(bmi.model().stats().coupling_steps, 3);
  EXPECT_EQ(bmi.model().time(), 10800.0);
}

TEST_F(BmiTest, GetSetRoundTrip) {
  std::vector<double> src(kN), dst(kN, -1.0);
  for (int c = 0; c < kN; ++c) src[c] = 271.0 + 0.001 * c;
  bmi.set_value("So_t", src.data());
  bmi.get_value("So_t", dst.data());
  EXPECT_EQ(dst, src);
  EXPECT_EQ(bmi.model().import_field("So_t"), src);  // the model's own storage

  // get_value_ptr: the same storage; writing an input through it is seen by get_value.
  double* p = bmi.get_value_ptr("So_t");
  EXPECT_EQ(p, bmi.model().import_field("So_t").data());
  p[5] = 280.0;
  bmi.get_value("So_t", dst.data());
  EXPECT_EQ(dst[5], 280.0);

  // At indices.
  const int inds[3] = {0, 77, kN - 1};
  const double vals[3] = {1.5, -2.25, 3.125};
  bmi.set_value_at_indices("Sa_u", inds, 3, vals);
  double got[3];
  bmi.get_value_at_indices("Sa_u", got, inds, 3);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(got[k], vals[k]);
  bmi.get_value("Sa_u", dst.data());
  EXPECT_EQ(dst[77], -2.25);
  EXPECT_EQ(dst[1], 0.0);  // untouched: the default of Sa_u
  const int bad[2] = {3, kN};
  expect_error<floes::ArgumentError>([&] { bmi.get_value_at_indices("Sa_u", got, bad, 2); },
                                     {"index 128 (entry 1)", "0 .. 127"});
  const int negative[1] = {-1};
  expect_error<floes::ArgumentError>([&] { bmi.set_value_at_indices("Sa_u", negative, 1, vals); },
                                     {"index -1"});

  // Outputs can be read everywhere, set nowhere.
  bmi.get_value_at_indices("Si_ifrac", got, inds, 3);
  expect_error<floes::ArgumentError>([&] { bmi.set_value("Si_ifrac", src.data()); },
                                     {"set_value", "'Si_ifrac' is an output variable"});
  expect_error<floes::ArgumentError>([&] { bmi.set_value_at_indices("Fioi_taux", inds, 1, vals); },
                                     {"output variable"});
}

TEST_F(BmiTest, OutputPointersFollowUpdates) {
  const double* ifrac = bmi.get_value_ptr("Si_ifrac");
  const double* taux = bmi.get_value_ptr("Fioi_taux");
  std::vector<double> wind(kN, 15.0);
  bmi.set_value("Sa_u", wind.data());
  bmi.update();
  std::vector<double> v(kN);
  bmi.get_value("Si_ifrac", v.data());
  EXPECT_EQ(std::vector<double>(ifrac, ifrac + kN), v);
  bmi.get_value("Fioi_taux", v.data());
  EXPECT_EQ(std::vector<double>(taux, taux + kN), v);
  double ice = 0, stress = 0;
  for (int c = 0; c < kN; ++c) ice += ifrac[c], stress += taux[c];
  EXPECT_GT(ice, 10.0);  // the western half of the channel is ice covered
  // An eastward wind drives the ice east; the drag of the ice on the ocean points east too.
  EXPECT_GT(stress, 0.0);
}

TEST_F(BmiTest, UnknownNamesGiveClearErrors) {
  double v[kN];
  expect_error<floes::ArgumentError>(
      [&] { bmi.get_value("So_tt", v); },
      {"get_value", "'So_tt' is not a floes variable", "did you mean 'So_t'",
       "input variables:", "output variables:", "Fioi_melth"});
  expect_error<floes::ArgumentError>([&] { bmi.get_var_units("sea_ice_conc"); },
                                     {"get_var_units", "'sea_ice_conc'"});
  expect_error<floes::ArgumentError>([&] { bmi.get_value_ptr("si_ifrac"); },
                                     {"did you mean 'Si_ifrac'"});
  expect_error<floes::ArgumentError>([&] { bmi.set_value("Fioi_tau", v); },
                                     {"set_value", "'Fioi_tau'"});
  expect_error<floes::ArgumentError>([&] { bmi.get_var_grid(""); }, {"get_var_grid"});
}

TEST(BmiGrid, RectilinearGridFromFile) {
  // Cells 10, 20, 30 km wide along x and 5, 15 km along y: a "rectilinear" BMI grid.
  const std::string path = "coupler_bmi_rectilinear_grid.nc";
  floes::Grid::rectilinear({0.0, 10e3, 30e3, 60e3}, {0.0, 5e3, 20e3}).write_netcdf(path);
  floes::Bmi bmi;
  bmi.initialize_from_yaml(
      "grid: {file: " + path + "}\npacking: {kind: none}\nforcing: {source: coupled}\n",
      "<rectilinear>");
  EXPECT_EQ(bmi.get_grid_type(0), "rectilinear");
  int shape[2];
  bmi.get_grid_shape(0, shape);
  EXPECT_EQ(shape[0], 2);
  EXPECT_EQ(shape[1], 3);
  double x[3], y[2], area[6];
  bmi.get_grid_x(0, x);
  bmi.get_grid_y(0, y);
  EXPECT_EQ(x[0], 5e3);
  EXPECT_EQ(x[1], 20e3);
  EXPECT_EQ(x[2], 45e3);
  EXPECT_EQ(y[0], 2.5e3);
  EXPECT_EQ(y[1], 12.5e3);
  bmi.get_grid_cell_area(0, area);
  EXPECT_EQ(area[5], 30e3 * 15e3);  // cell (i = 2, j = 1)
  double spacing[2];
  expect_error<floes::ArgumentError>([&] { bmi.get_grid_spacing(0, spacing); },
                                     {"get_grid_spacing", "'rectilinear'", "get_grid_x"});
  expect_error<floes::ArgumentError>([&] { bmi.get_grid_origin(0, spacing); }, {"rectilinear"});
  EXPECT_EQ(bmi.get_var_nbytes("So_t"), 8 * 6);
}

TEST(BmiState, CallsOutsideInitializeFinalize) {
  floes::Bmi bmi;
  EXPECT_FALSE(bmi.initialized());
  expect_error<floes::StateError>([&] { bmi.update(); }, {"update", "not initialized"});
  expect_error<floes::StateError>([&] { bmi.get_current_time(); }, {"get_current_time"});
  expect_error<floes::StateError>([&] { bmi.get_grid_size(0); }, {"not initialized"});
  double v[1];
  expect_error<floes::StateError>([&] { bmi.get_value("So_t", v); }, {"get_value"});
  bmi.initialize(kScene);
  expect_error<floes::StateError>([&] { bmi.initialize(kScene); }, {"already initialized"});
  bmi.update();
  bmi.finalize();
  expect_error<floes::StateError>([&] { bmi.update(); }, {"not initialized"});
  bmi.initialize(kScene);  // a new run from the start
  EXPECT_EQ(bmi.get_current_time(), 0.0);
}

TEST(BmiState, ConfigErrors) {
  floes::Bmi bmi;
  expect_error<floes::ConfigError>(
      [&] {
        bmi.initialize_from_yaml("grid: {nx: 4, ny: 4}\npacking: {kind: none}\n", "<analytic>");
      },
      {"forcing.source", "coupled"});
  expect_error<floes::ConfigError>(
      [&] { bmi.initialize_from_yaml("forcing: {source: coupled}\ngird: {nx: 4}\n", "<typo>"); },
      {"gird"});
  expect_error<floes::Error>([&] { bmi.initialize("/nonexistent/scene.yaml"); },
                             {"/nonexistent/scene.yaml"});
  EXPECT_FALSE(bmi.initialized());
}

}  // namespace
