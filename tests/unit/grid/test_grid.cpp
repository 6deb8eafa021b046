#include <gtest/gtest.h>
#include <netcdf.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "core/config.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "grid/grid.hpp"

using namespace floes;

namespace {
constexpr double kDeg = constants::kPi / 180.0;

ProjectionParams north() {
  ProjectionParams p;
  p.kind = Projection::NorthPolarStereographic;
  p.true_scale_lat_deg = 70.0;
  p.central_lon_deg = -45.0;
  return p;
}
ProjectionParams south() {
  ProjectionParams p;
  p.kind = Projection::SouthPolarStereographic;
  p.true_scale_lat_deg = -70.0;
  p.central_lon_deg = 0.0;
  return p;
}
}  // namespace

TEST(Grid, UniformGeometry) {
  Grid g = Grid::uniform(4, 3, -20e3, 10e3, 10e3, 5e3);
  EXPECT_EQ(g.size(), 12u);
  EXPECT_DOUBLE_EQ(g.xc(0), -15e3);
  EXPECT_DOUBLE_EQ(g.yc(2), 22.5e3);
  double total = 0;
  for (double a : g.cell_areas()) total += a;
  EXPECT_DOUBLE_EQ(total, 40e3 * 15e3);
  EXPECT_DOUBLE_EQ(g.cell_area(g.index(3, 2)), 50e6);
  EXPECT_EQ(g.find_i(-20e3), 0);
  EXPECT_EQ(g.find_i(-20.0001e3), -1);
  EXPECT_EQ(g.find_i(20e3), 4);
  EXPECT_EQ(g.find_j(24.9e3), 2);
  EXPECT_TRUE(g.is_uniform());
  EXPECT_DOUBLE_EQ(g.domain().area(), 40e3 * 15e3);
}

TEST(Grid, NorthPolarStereographicKnownPoints) {
  const ProjectionParams p = north();
  double lat, lon;
  plane_to_geographic(p, 0.0, 0.0, lat, lon);
  EXPECT_DOUBLE_EQ(lat, 90.0);
  // rho(70 N) = R (1 + sin 70) tan(10 deg): the true-scale circle.
  const double R = p.earth_radius;
  const double rho70 = R * (1 + std::sin(70 * kDeg)) * std::tan(10 * kDeg);
  plane_to_geographic(p, 0.0, -rho70, lat, lon);  // down -y is the central meridian
  EXPECT_NEAR(lat, 70.0, 1e-10);
  EXPECT_NEAR(lon, -45.0, 1e-10);
  plane_to_geographic(p, rho70, 0.0, lat, lon);  // +x is lon0 + 90
  EXPECT_NEAR(lat, 70.0, 1e-10);
  EXPECT_NEAR(lon, 45.0, 1e-10);
  plane_to_geographic(p, 0.0, rho70, lat, lon);  // +y is lon0 + 180
  EXPECT_NEAR(lon, 135.0, 1e-10);
  // Scale is true at 70 N: a small step along the meridian has length R dphi.
  double x1, y1, x2, y2;
  geographic_to_plane(p, 70.0 - 1e-4, 10.0, x1, y1);
  geographic_to_plane(p, 70.0 + 1e-4, 10.0, x2, y2);
  EXPECT_NEAR(std::hypot(x2 - x1, y2 - y1) / (R * 2e-4 * kDeg), 1.0, 1e-8);
}

TEST(Grid, SouthPolarStereographicKnownPoints) {
  const ProjectionParams p = south();
  const double R = p.earth_radius;
  const double rho70 = R * (1 + std::sin(70 * kDeg)) * std::tan(10 * kDeg);
  double lat, lon;
  plane_to_geographic(p, 0.0, rho70, lat, lon);  // +y is the central meridian in the south
  EXPECT_NEAR(lat, -70.0, 1e-10);
  EXPECT_NEAR(lon, 0.0, 1e-10);
  plane_to_geographic(p, rho70, 0.0, lat, lon);
  EXPECT_NEAR(lon, 90.0, 1e-10);
  plane_to_geographic(p, 0.0, 0.0, lat, lon);
  EXPECT_DOUBLE_EQ(lat, -90.0);
}

TEST(Grid, ProjectionRoundTrip) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-4e6, 4e6);
  for (auto p : {north(), south()}) {
    p.pole_x = 1.5e6;
    p.pole_y = -2e5;
    for (int k = 0; k < 200; ++k) {
      const double x = u(rng), y = u(rng);
      double lat, lon, x2, y2;
      plane_to_geographic(p, x, y, lat, lon);
      geographic_to_plane(p, lat, lon, x2, y2);
      EXPECT_NEAR(x2, x, 1e-6);
      EXPECT_NEAR(y2, y, 1e-6);
    }
  }
  ProjectionParams plane;
  plane.kind = Projection::Plane;
  double lat, lon;
  plane_to_geographic(plane, 0.0, 111.195e3, lat, lon);
  EXPECT_NEAR(lat, 76.0, 1e-4);  // 1 degree of latitude north of 75 N
}

TEST(Grid, NetcdfRoundTrip) {
  const std::string path = "test_grid_roundtrip.nc";
  Grid g = Grid::uniform(6, 5, -30e3, -25e3, 10e3, 10e3, north());
  BasinIslandParams b;
  b.basin_radius = 24e3;
  b.island_radius = 6e3;
  g.set_mask(make_basin_island_mask(g, b));
  g.write_netcdf(path);
  ASSERT_TRUE(std::filesystem::exists(path));
  ASSERT_FALSE(std::filesystem::exists(path + ".tmp"));
  Grid r = Grid::from_netcdf(path, north());
  ASSERT_EQ(r.nx(), 6);
  ASSERT_EQ(r.ny(), 5);
  EXPECT_EQ(r.x_edges(), g.x_edges());
  EXPECT_EQ(r.y_edges(), g.y_edges());
  EXPECT_EQ(r.mask(), g.mask());
  EXPECT_EQ(r.mask()[r.index(3, 2)], 0);  // island cell at the centre
  EXPECT_EQ(r.mask()[r.index(0, 0)], 0);  // corner outside the basin
  EXPECT_EQ(r.mask()[r.index(1, 2)], 1);
  for (std::size_t c = 0; c < g.size(); ++c) EXPECT_DOUBLE_EQ(r.lat()[c], g.lat()[c]);
}

TEST(Grid, NetcdfLatLonOnlyFile) {
  // A file with only 2D lat/lon centres: projected back into the plane, it must be
  // rectilinear; edges come from midpoints.
  const std::string path = "test_grid_latlon.nc";
  Grid g = Grid::uniform(4, 3, 100e3, 200e3, 25e3, 25e3, north());
  int ncid, dx, dy, vlat, vlon;
  ASSERT_EQ(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &ncid), NC_NOERR);
  nc_def_dim(ncid, "x", 4, &dx);
  nc_def_dim(ncid, "y", 3, &dy);
  int d2[2] = {dy, dx};
  nc_def_var(ncid, "lat", NC_DOUBLE, 2, d2, &vlat);
  nc_def_var(ncid, "lon", NC_DOUBLE, 2, d2, &vlon);
  nc_enddef(ncid);
  nc_put_var_double(ncid, vlat, g.lat().data());
  nc_put_var_double(ncid, vlon, g.lon().data());
  nc_close(ncid);
  Grid r = Grid::from_netcdf(path, north());
  ASSERT_EQ(r.nx(), 4);
  for (int i = 0; i <= 4; ++i) EXPECT_NEAR(r.x_edges()[i], g.x_edges()[i], 1e-5);
  for (int j = 0; j <= 3; ++j) EXPECT_NEAR(r.y_edges()[j], g.y_edges()[j], 1e-5);
  // With the wrong central longitude the centres are not rectilinear: a clear error.
  ProjectionParams wrong = north();
  wrong.central_lon_deg = 0.0;
  try {
    Grid::from_netcdf(path, wrong);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rectilinear"), std::string::npos) << e.what();
  }
}

TEST(Grid, MissingFileNamesIt) {
  try {
    Grid::from_netcdf("no_such_grid.nc", north());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_grid.nc"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("grid.file"), std::string::npos);
  }
}

TEST(Grid, FromConfigBasinIsland) {
  Schema s;
  Grid::declare_config(s);
  Config c = Config::from_yaml(s,
                               "grid:\n  nx: 50\n  ny: 40\n  dx: 20 km\n  dy: 20 km\n"
                               "  land: basin_island\n  basin:\n    radius: 380 km\n"
                               "    island_radius: 80 km\n",
                               "scene.yaml");
  Grid g = Grid::from_config(c);
  EXPECT_EQ(g.nx(), 50);
  EXPECT_DOUBLE_EQ(g.dx(0), 20e3);
  EXPECT_EQ(g.mask()[g.index(25, 20)], 0);  // island at the centre
  EXPECT_EQ(g.mask()[g.index(0, 0)], 0);    // outside the basin
  EXPECT_EQ(g.mask()[g.index(25, 32)], 1);  // 250 km north of the centre
  // Ocean area close to the annulus pi (R^2 - r^2) (cell-centre rule, 20 km cells).
  double ocean = 0;
  for (std::size_t k = 0; k < g.size(); ++k) ocean += g.is_ocean(k) ? g.cell_area(k) : 0;
  const double annulus = constants::kPi * (380e3 * 380e3 - 80e3 * 80e3);
  EXPECT_NEAR(ocean / annulus, 1.0, 0.03);
}

TEST(Grid, ChannelMask) {
  Grid g = Grid::uniform(10, 10, 0, 0, 1, 1);
  auto m = make_channel_mask(g, 5.0, 4.0);
  int ocean_rows = 0;
  for (int j = 0; j < 10; ++j) ocean_rows += m[g.index(0, j)];
  EXPECT_EQ(ocean_rows, 4);
}
