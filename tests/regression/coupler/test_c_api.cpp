// The C interface (coupler/include/floes.h): error codes and messages, no exception crossing,
// and the same answers as floes::Bmi.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "floes.h"
#include "floes/bmi.hpp"

namespace {

const std::string kScene = std::string(FLOES_SOURCE_DIR) + "/coupler/examples/slab_scene.yaml";

bool has(const char* msg, const std::string& part) {
  return std::string(msg).find(part) != std::string::npos;
}

TEST(CApi, ErrorCodesAndMessages) {
  // NULL handle.
  EXPECT_EQ(floes_update(nullptr), FLOES_EARGUMENT);
  EXPECT_TRUE(has(floes_last_error(nullptr), "NULL"));

  floes_t* h = floes_create();
  ASSERT_NE(h, nullptr);
  EXPECT_STREQ(floes_last_error(h), "");

  // Before initialize.
  double t = -1;
  EXPECT_EQ(floes_get_current_time(h, &t), FLOES_ESTATE);
  EXPECT_TRUE(has(floes_last_error(h), "not initialized")) << floes_last_error(h);
  EXPECT_EQ(floes_update(h), FLOES_ESTATE);

  // Config errors: a missing file, an unknown key (the message names the key).
  EXPECT_EQ(floes_initialize(h, "/nonexistent/scene.yaml"), FLOES_ECONFIG);
  EXPECT_TRUE(has(floes_last_error(h), "/nonexistent/scene.yaml")) << floes_last_error(h);
  EXPECT_EQ(floes_initialize(h, nullptr), FLOES_EARGUMENT);
  EXPECT_TRUE(has(floes_last_error(h), "'config_file' is NULL"));

  ASSERT_EQ(floes_initialize(h, kScene.c_str()), FLOES_OK) << floes_last_error(h);
  EXPECT_STREQ(floes_last_error(h), "");  // cleared by a call that succeeds
  EXPECT_EQ(floes_initialize(h, kScene.c_str()), FLOES_ESTATE);
  EXPECT_TRUE(has(floes_last_error(h), "already initialized"));

  // Unknown names, NULL arguments, short buffers, bad indices, bad grids, bad times.
  std::vector<double> v(128);
  EXPECT_EQ(floes_get_value(h, "So_tt", v.data()), FLOES_EARGUMENT);
  EXPECT_TRUE(has(floes_last_error(h), "'So_tt' is not a floes variable"));
  EXPECT_TRUE(has(floes_last_error(h), "did you mean 'So_t'"));
  EXPECT_EQ(floes_get_value(h, nullptr, v.data()), FLOES_EARGUMENT);
  EXPECT_TRUE(has(floes_last_error(h), "floes_get_value: argument 'name' is NULL"));
  EXPECT_EQ(floes_get_value(h, "So_t", nullptr), FLOES_EARGUMENT);
  EXPECT_TRUE(has(floes_last_error(h), "'dest' is NULL"));
  EXPECT_EQ(floes_set_value(h, "Si_ifrac", v.data()), FLOES_EARGUMENT);
  EXPECT_TRUE(has(floes_last_error(h), "output variable"));
  char small[3];
  EXPECT_EQ(floes_get_var_units(h, "Fioi_meltw", small, 3), FLOES_EARGUMENT);
  EXPECT_TRUE(has(floes_last_error(h), "too short for 'kg m-2 s-1'"));
  char name[FLOES_MAX_NAME];
  EXPECT_EQ(floes_get_input_var_name(h, 17, name, FLOES_MAX_NAME), FLOES_EARGUMENT);
  EXPECT_TRUE(has(floes_last_error(h), "index 17 is outside 0 .. 16"));
  int rank;
  EXPECT_EQ(floes_get_grid_rank(h, 3, &rank), FLOES_EARGUMENT);
  EXPECT_TRUE(has(floes_last_error(h), "grid 3 does not exist"));
  const int inds[1] = {128};
  EXPECT_EQ(floes_get_value_at_indices(h, "So_t", v.data(), inds, 1), FLOES_EARGUMENT);
  EXPECT_TRUE(has(floes_last_error(h), "index 128"));
  EXPECT_EQ(floes_update_until(h, 5400.0), FLOES_EARGUMENT);
  EXPECT_TRUE(has(floes_last_error(h), "whole number of coupling intervals"));
  EXPECT_EQ(floes_update_until(h, -3600.0), FLOES_EARGUMENT);
  EXPECT_TRUE(has(floes_last_error(h), "before the current time"));

  // A binding's own error.
  EXPECT_EQ(floes_set_error(h, FLOES_EARGUMENT, "binding: bad size"), FLOES_EARGUMENT);
  EXPECT_STREQ(floes_last_error(h), "binding: bad size");

  EXPECT_EQ(floes_finalize(h), FLOES_OK);
  EXPECT_EQ(floes_finalize(h), FLOES_ESTATE);
  floes_destroy(h);
  floes_destroy(nullptr);
}

TEST(CApi, SameAnswersAsBmi) {
  floes_t* h = floes_create();
  ASSERT_EQ(floes_initialize(h, kScene.c_str()), FLOES_OK) << floes_last_error(h);
  floes::Bmi bmi;
  bmi.initialize(kScene);

  char s[FLOES_MAX_NAME];
  ASSERT_EQ(floes_get_component_name(h, s, FLOES_MAX_NAME), FLOES_OK);
  EXPECT_STREQ(s, "floes");
  int nin = 0, nout = 0;
  ASSERT_EQ(floes_get_input_item_count(h, &nin), FLOES_OK);
  ASSERT_EQ(floes_get_output_item_count(h, &nout), FLOES_OK);
  EXPECT_EQ(nin, 17);
  EXPECT_EQ(nout, 21);
  for (int k = 0; k < nin; ++k) {
    ASSERT_EQ(floes_get_input_var_name(h, k, s, FLOES_MAX_NAME), FLOES_OK);
    EXPECT_EQ(s, bmi.get_input_var_names()[k]);
    char units[FLOES_MAX_NAME];
    ASSERT_EQ(floes_get_var_units(h, s, units, FLOES_MAX_NAME), FLOES_OK);
    EXPECT_EQ(units, bmi.get_var_units(s));
  }
  for (int k = 0; k < nout; ++k) {
    ASSERT_EQ(floes_get_output_var_name(h, k, s, FLOES_MAX_NAME), FLOES_OK);
    EXPECT_EQ(s, bmi.get_output_var_names()[k]);
  }
  int grid = -1, size = 0, nbytes = 0, itemsize = 0;
  ASSERT_EQ(floes_get_var_grid(h, "So_t", &grid), FLOES_OK);
  ASSERT_EQ(floes_get_var_itemsize(h, "So_t", &itemsize), FLOES_OK);
  ASSERT_EQ(floes_get_var_nbytes(h, "So_t", &nbytes), FLOES_OK);
  ASSERT_EQ(floes_get_grid_size(h, grid, &size), FLOES_OK);
  EXPECT_EQ(grid, 0);
  EXPECT_EQ(size, 128);
  EXPECT_EQ(nbytes, itemsize * size);
  ASSERT_EQ(floes_get_var_type(h, "So_t", s, FLOES_MAX_NAME), FLOES_OK);
  EXPECT_STREQ(s, "double");
  ASSERT_EQ(floes_get_var_location(h, "So_t", s, FLOES_MAX_NAME), FLOES_OK);
  EXPECT_STREQ(s, "node");
  ASSERT_EQ(floes_get_grid_type(h, 0, s, FLOES_MAX_NAME), FLOES_OK);
  EXPECT_STREQ(s, "uniform_rectilinear");
  int shape[2];
  double spacing[2], origin[2];
  ASSERT_EQ(floes_get_grid_shape(h, 0, shape), FLOES_OK);
  ASSERT_EQ(floes_get_grid_spacing(h, 0, spacing), FLOES_OK);
  ASSERT_EQ(floes_get_grid_origin(h, 0, origin), FLOES_OK);
  EXPECT_EQ(shape[0], 8);
  EXPECT_EQ(shape[1], 16);
  EXPECT_EQ(spacing[1], 10e3);
  EXPECT_EQ(origin[1], 5e3);
  double dt = 0, t_end = 0;
  ASSERT_EQ(floes_get_time_step(h, &dt), FLOES_OK);
  ASSERT_EQ(floes_get_end_time(h, &t_end), FLOES_OK);
  ASSERT_EQ(floes_get_time_units(h, s, FLOES_MAX_NAME), FLOES_OK);
  EXPECT_EQ(dt, 3600.0);
  EXPECT_EQ(t_end, 86400.0);
  EXPECT_STREQ(s, "s");

  // Same forcing through both interfaces: bit-identical exports after two intervals.
  std::vector<double> wind(128, 12.0), current(128, -0.05);
  ASSERT_EQ(floes_set_value(h, "Sa_u", wind.data()), FLOES_OK);
  bmi.set_value("Sa_u", wind.data());
  double* p = nullptr;
  ASSERT_EQ(floes_get_value_ptr(h, "So_v", &p), FLOES_OK);
  for (int c = 0; c < 128; ++c) p[c] = current[c];
  bmi.set_value("So_v", current.data());
  ASSERT_EQ(floes_update_until(h, 7200.0), FLOES_OK) << floes_last_error(h);
  bmi.update();
  bmi.update();
  double now = 0;
  ASSERT_EQ(floes_get_current_time(h, &now), FLOES_OK);
  EXPECT_EQ(now, 7200.0);
  std::vector<double> a(128), b(128);
  for (const auto& n : bmi.get_output_var_names()) {
    ASSERT_EQ(floes_get_value(h, n.c_str(), a.data()), FLOES_OK);
    bmi.get_value(n, b.data());
    EXPECT_EQ(a, b) << n;
  }
  const int inds[2] = {20, 40};
  double two[2];
  ASSERT_EQ(floes_get_value(h, "Si_ifrac", a.data()), FLOES_OK);
  ASSERT_EQ(floes_get_value_at_indices(h, "Si_ifrac", two, inds, 2), FLOES_OK);
  EXPECT_EQ(two[0], a[20]);
  EXPECT_EQ(two[1], a[40]);
  const double vals[2] = {271.0, 272.0};
  ASSERT_EQ(floes_set_value_at_indices(h, "So_t", inds, 2, vals), FLOES_OK);
  ASSERT_EQ(floes_get_value_at_indices(h, "So_t", two, inds, 2), FLOES_OK);
  EXPECT_EQ(two[0], 271.0);
  EXPECT_EQ(two[1], 272.0);

  floes_destroy(h);  // finalizes
}

}  // namespace
