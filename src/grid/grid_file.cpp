// CF grid files: read (Grid::from_netcdf) and write (Grid::write_netcdf).
// Layout (docs/user-guide-output.md "Grid files"):
//   dimensions y, x [, bnds = 2]
//   x(x), y(y): projection_x/y_coordinate of cell centres, units convertible to m
//   x_bnds(x, bnds), y_bnds(y, bnds): cell edges (optional; midpoints between centres
//     otherwise, the outer edges half a cell out)
//   mask(y, x): 1 = ocean, 0 = land (optional; all ocean otherwise)
//   areacello(y, x) or area(y, x): cell area in m2 (optional; must equal the plane area of
//     the bounds within 1e-6, since the model works in the projected plane)
//   or, without x/y: lat(y, x), lon(y, x) cell centres in degrees with grid.projection a
//     polar stereographic map in which the centres form a rectilinear grid.
#include <netcdf.h>

#include <cmath>

#include "core/units.hpp"
#include "grid/grid.hpp"
#include "grid/nc_util.hpp"

namespace floes {

namespace {

struct NcFile {
  int id = -1;
  ~NcFile() {
    if (id >= 0) nc_close(id);
  }
};

int find_var(int ncid, const char* name) {
  int v = -1;
  return nc_inq_varid(ncid, name, &v) == NC_NOERR ? v : -1;
}

std::vector<std::size_t> var_shape(int ncid, int varid) {
  int nd = 0;
  nc_inq_varndims(ncid, varid, &nd);
  std::vector<int> dims(nd);
  nc_inq_vardimid(ncid, varid, dims.data());
  std::vector<std::size_t> shape(nd);
  for (int k = 0; k < nd; ++k) nc_inq_dimlen(ncid, dims[k], &shape[k]);
  return shape;
}

std::vector<double> read_doubles(int ncid, int varid, const std::string& path,
                                 const std::string& name, std::vector<std::size_t> expect) {
  const auto shape = var_shape(ncid, varid);
  if (shape != expect) {
    std::string got, want;
    for (auto s : shape)
      got += (got.empty() ? std::string() : std::string(", ")) + std::to_string(s);
    for (auto s : expect)
      want += (want.empty() ? std::string() : std::string(", ")) + std::to_string(s);
    throw InputError(path + ": variable '" + name + "' has shape (" + got + "), expected (" + want +
                     ")");
  }
  std::size_t n = 1;
  for (auto s : shape) n *= s;
  std::vector<double> v(n);
  nc::check(nc_get_var_double(ncid, varid, v.data()), path, "reading variable '" + name + "'");
  for (double d : v)
    if (!std::isfinite(d))
      throw InputError(path + ": variable '" + name + "' holds NaN or infinite values");
  return v;
}

double to_metres(int ncid, int varid, const std::string& path, const std::string& name) {
  std::string u = nc::get_text(ncid, varid, "units");
  if (u.empty()) u = "m";
  return unit_conversion(u, "m", path + ": variable '" + name + "' units").scale;
}

std::vector<double> edges_from_centres(const std::vector<double>& c) {
  std::vector<double> e(c.size() + 1);
  if (c.size() == 1) throw InputError("one-cell axis needs bounds");
  for (std::size_t k = 1; k < c.size(); ++k) e[k] = 0.5 * (c[k - 1] + c[k]);
  e.front() = c.front() - (e[1] - c.front());
  e.back() = c.back() + (c.back() - e[c.size() - 1]);
  return e;
}

std::vector<double> edges_from_bounds(const std::vector<double>& b, const std::string& path,
                                      const std::string& name) {
  const std::size_t n = b.size() / 2;
  std::vector<double> e(n + 1);
  for (std::size_t k = 0; k < n; ++k) {
    const double lo = std::min(b[2 * k], b[2 * k + 1]);
    const double hi = std::max(b[2 * k], b[2 * k + 1]);
    if (k == 0) e[0] = lo;
    if (k > 0 && std::abs(lo - e[k]) > 1e-6 * (hi - lo))
      throw InputError(path + ": variable '" + name + "': cell " + std::to_string(k) +
                       " does not start where cell " + std::to_string(k - 1) +
                       " ends (the grid must be rectilinear without gaps)");
    e[k + 1] = hi;
  }
  return e;
}

}  // namespace

Grid Grid::from_netcdf(const std::string& path, const ProjectionParams& proj) {
  NcFile f;
  const int st = nc_open(path.c_str(), NC_NOWRITE, &f.id);
  if (st != NC_NOERR)
    throw InputError(path + ": cannot open the grid file (" + std::string(nc_strerror(st)) +
                     "); check grid.file");
  const int ncid = f.id;
  int vx = find_var(ncid, "x"), vy = find_var(ncid, "y");
  std::vector<double> xe, ye;
  std::size_t nx = 0, ny = 0;
  if (vx >= 0 && vy >= 0) {
    const auto sx = var_shape(ncid, vx), sy = var_shape(ncid, vy);
    if (sx.size() != 1 || sy.size() != 1)
      throw InputError(path + ": variables 'x' and 'y' must be 1D cell-centre coordinates");
    nx = sx[0];
    ny = sy[0];
    const double kx = to_metres(ncid, vx, path, "x"), ky = to_metres(ncid, vy, path, "y");
    auto xc = read_doubles(ncid, vx, path, "x", {nx});
    auto yc = read_doubles(ncid, vy, path, "y", {ny});
    for (auto& v : xc) v *= kx;
    for (auto& v : yc) v *= ky;
    const int vxb = find_var(ncid, "x_bnds"), vyb = find_var(ncid, "y_bnds");
    if (vxb >= 0) {
      auto b = read_doubles(ncid, vxb, path, "x_bnds", {nx, 2});
      for (auto& v : b) v *= kx;
      xe = edges_from_bounds(b, path, "x_bnds");
    } else {
      if (nx < 2) throw InputError(path + ": a one-column grid needs 'x_bnds'");
      xe = edges_from_centres(xc);
    }
    if (vyb >= 0) {
      auto b = read_doubles(ncid, vyb, path, "y_bnds", {ny, 2});
      for (auto& v : b) v *= ky;
      ye = edges_from_bounds(b, path, "y_bnds");
    } else {
      if (ny < 2) throw InputError(path + ": a one-row grid needs 'y_bnds'");
      ye = edges_from_centres(yc);
    }
  } else {
    const int vlat = find_var(ncid, "lat"), vlon = find_var(ncid, "lon");
    if (vlat < 0 || vlon < 0)
      throw InputError(path +
                       ": the grid file needs 1D 'x' and 'y' (projected metres) or 2D "
                       "'lat' and 'lon' (degrees) cell-centre variables");
    if (proj.kind == Projection::Plane)
      throw InputError(path +
                       ": a lat/lon grid file needs grid.projection = "
                       "north_polar_stereographic or south_polar_stereographic");
    const auto shape = var_shape(ncid, vlat);
    if (shape.size() != 2) throw InputError(path + ": variable 'lat' must be 2D (y, x)");
    ny = shape[0];
    nx = shape[1];
    if (nx < 2 || ny < 2) throw InputError(path + ": a lat/lon grid needs at least 2x2 cells");
    const auto lat = read_doubles(ncid, vlat, path, "lat", {ny, nx});
    const auto lon = read_doubles(ncid, vlon, path, "lon", {ny, nx});
    std::vector<double> px(nx * ny), py(nx * ny);
    for (std::size_t c = 0; c < nx * ny; ++c)
      geographic_to_plane(proj, lat[c], lon[c], px[c], py[c]);
    std::vector<double> xc(nx), yc(ny);
    for (std::size_t i = 0; i < nx; ++i) xc[i] = px[i];
    for (std::size_t j = 0; j < ny; ++j) yc[j] = py[j * nx];
    const double tol =
        1e-6 * std::max(std::abs(xc.back() - xc.front()), std::abs(yc.back() - yc.front()));
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i)
        if (std::abs(px[j * nx + i] - xc[i]) > tol || std::abs(py[j * nx + i] - yc[j]) > tol)
          throw InputError(path + ": the lat/lon centres are not a rectilinear grid in the " +
                           projection_name(proj.kind) + " plane (cell i=" + std::to_string(i) +
                           ", j=" + std::to_string(j) +
                           "); check grid.projection, grid.central_longitude and "
                           "grid.true_scale_latitude, or give x/y coordinates");
    xe = edges_from_centres(xc);
    ye = edges_from_centres(yc);
  }
  Grid g;
  try {
    g = rectilinear(xe, ye, proj);
  } catch (const Error& e) {
    throw InputError(path + ": " + e.what());
  }
  const int vm = find_var(ncid, "mask");
  if (vm >= 0) {
    const auto m = read_doubles(ncid, vm, path, "mask", {ny, nx});
    std::vector<std::uint8_t> mask(m.size());
    for (std::size_t c = 0; c < m.size(); ++c) {
      if (m[c] != 0.0 && m[c] != 1.0)
        throw InputError(path + ": variable 'mask' must hold 1 (ocean) or 0 (land), found " +
                         std::to_string(m[c]));
      mask[c] = m[c] != 0.0 ? 1 : 0;
    }
    g.set_mask(std::move(mask));
  }
  int va = find_var(ncid, "areacello");
  std::string aname = "areacello";
  if (va < 0) {
    va = find_var(ncid, "area");
    aname = "area";
  }
  if (va >= 0) {
    const auto a = read_doubles(ncid, va, path, aname, {ny, nx});
    std::string u = nc::get_text(ncid, va, "units");
    const double k = u.empty() ? 1.0 : unit_conversion(u, "m2", path + ": '" + aname + "'").scale;
    for (std::size_t c = 0; c < a.size(); ++c)
      if (std::abs(k * a[c] - g.cell_area(c)) > 1e-6 * g.cell_area(c))
        throw InputError(path + ": variable '" + aname + "' at cell " + std::to_string(c) + " is " +
                         std::to_string(k * a[c]) +
                         " m2 but the cell bounds give a plane area of " +
                         std::to_string(g.cell_area(c)) +
                         " m2; floes works in the projected plane: drop the variable or give "
                         "plane areas");
  }
  return g;
}

void Grid::write_netcdf(const std::string& path) const {
  int ncid = nc::create_temporary(path);
  const std::string tmp = nc::temporary_name(path);
  try {
    int dx_, dy_, db;
    nc::check(nc_def_dim(ncid, "x", nx_, &dx_), tmp, "defining dimension x");
    nc::check(nc_def_dim(ncid, "y", ny_, &dy_), tmp, "defining dimension y");
    nc::check(nc_def_dim(ncid, "bnds", 2, &db), tmp, "defining dimension bnds");
    int vx, vy, vxb, vyb, vlat, vlon, vm, va;
    int d1x[1] = {dx_}, d1y[1] = {dy_}, dxb[2] = {dx_, db}, dyb[2] = {dy_, db}, d2[2] = {dy_, dx_};
    nc::check(nc_def_var(ncid, "x", NC_DOUBLE, 1, d1x, &vx), tmp, "defining x");
    nc::check(nc_def_var(ncid, "y", NC_DOUBLE, 1, d1y, &vy), tmp, "defining y");
    nc::check(nc_def_var(ncid, "x_bnds", NC_DOUBLE, 2, dxb, &vxb), tmp, "defining x_bnds");
    nc::check(nc_def_var(ncid, "y_bnds", NC_DOUBLE, 2, dyb, &vyb), tmp, "defining y_bnds");
    nc::check(nc_def_var(ncid, "lat", NC_DOUBLE, 2, d2, &vlat), tmp, "defining lat");
    nc::check(nc_def_var(ncid, "lon", NC_DOUBLE, 2, d2, &vlon), tmp, "defining lon");
    nc::check(nc_def_var(ncid, "mask", NC_BYTE, 2, d2, &vm), tmp, "defining mask");
    nc::check(nc_def_var(ncid, "areacello", NC_DOUBLE, 2, d2, &va), tmp, "defining areacello");
    nc::put_text(ncid, vx, "standard_name", "projection_x_coordinate", tmp);
    nc::put_text(ncid, vx, "units", "m", tmp);
    nc::put_text(ncid, vx, "bounds", "x_bnds", tmp);
    nc::put_text(ncid, vy, "standard_name", "projection_y_coordinate", tmp);
    nc::put_text(ncid, vy, "units", "m", tmp);
    nc::put_text(ncid, vy, "bounds", "y_bnds", tmp);
    nc::put_text(ncid, vlat, "standard_name", "latitude", tmp);
    nc::put_text(ncid, vlat, "units", "degrees_north", tmp);
    nc::put_text(ncid, vlon, "standard_name", "longitude", tmp);
    nc::put_text(ncid, vlon, "units", "degrees_east", tmp);
    nc::put_text(ncid, vm, "long_name", "ocean mask (1 = ocean, 0 = land)", tmp);
    nc::put_text(ncid, vm, "flag_values", "0 1", tmp);
    nc::put_text(ncid, va, "standard_name", "cell_area", tmp);
    nc::put_text(ncid, va, "units", "m2", tmp);
    nc::put_text(ncid, NC_GLOBAL, "Conventions", "CF-1.8", tmp);
    nc::put_text(ncid, NC_GLOBAL, "projection", projection_name(proj_.kind), tmp);
    nc::check(nc_enddef(ncid), tmp, "leaving define mode");
    std::vector<double> xc(nx_), yc(ny_), xb(2 * nx_), yb(2 * ny_);
    for (int i = 0; i < nx_; ++i) {
      xc[i] = this->xc(i);
      xb[2 * i] = xe_[i];
      xb[2 * i + 1] = xe_[i + 1];
    }
    for (int j = 0; j < ny_; ++j) {
      yc[j] = this->yc(j);
      yb[2 * j] = ye_[j];
      yb[2 * j + 1] = ye_[j + 1];
    }
    std::vector<signed char> m(mask_.begin(), mask_.end());
    nc::check(nc_put_var_double(ncid, vx, xc.data()), tmp, "writing x");
    nc::check(nc_put_var_double(ncid, vy, yc.data()), tmp, "writing y");
    nc::check(nc_put_var_double(ncid, vxb, xb.data()), tmp, "writing x_bnds");
    nc::check(nc_put_var_double(ncid, vyb, yb.data()), tmp, "writing y_bnds");
    nc::check(nc_put_var_double(ncid, vlat, lat_.data()), tmp, "writing lat");
    nc::check(nc_put_var_double(ncid, vlon, lon_.data()), tmp, "writing lon");
    nc::check(nc_put_var_schar(ncid, vm, m.data()), tmp, "writing mask");
    nc::check(nc_put_var_double(ncid, va, area_.data()), tmp, "writing areacello");
    nc::check(nc_close(ncid), tmp, "closing");
  } catch (...) {
    nc_close(ncid);
    throw;
  }
  nc::commit_file(path);
}

}  // namespace floes
