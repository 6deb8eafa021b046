#pragma once
// Small netCDF forcing files written with the netCDF C API for the reader tests.
#include <netcdf.h>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace floes::test {

inline void ok(int st) {
  if (st != NC_NOERR) throw std::runtime_error(nc_strerror(st));
}

struct TestVar {
  std::string name;
  std::string units;  // empty: no units attribute
  std::function<double(int k, int j, int i)> value;
  bool has_fill = false;
  double fill = 1e20;
  double scale_factor = 0.0;  // 0: not packed
  double add_offset = 0.0;
};

struct TestFile {
  std::string time_units = "hours since 2000-01-01 00:00:00";
  std::string calendar = "noleap";  // empty: no calendar attribute
  std::vector<double> times;
  // Horizontal axes: on the grid (dims y, x) or lat/lon (1D coordinates).
  bool latlon = false;
  int ny = 0, nx = 0;
  std::vector<double> lat, lon;
  std::string ydim = "y", xdim = "x";
  std::vector<TestVar> vars;

  void write(const std::string& path) const {
    int nc = -1;
    ok(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &nc));
    int dt, dy, dx;
    ok(nc_def_dim(nc, "time", NC_UNLIMITED, &dt));
    const int ny_ = latlon ? static_cast<int>(lat.size()) : ny;
    const int nx_ = latlon ? static_cast<int>(lon.size()) : nx;
    const std::string yn = latlon ? "lat" : ydim, xn = latlon ? "lon" : xdim;
    ok(nc_def_dim(nc, yn.c_str(), ny_, &dy));
    ok(nc_def_dim(nc, xn.c_str(), nx_, &dx));
    int vt;
    ok(nc_def_var(nc, "time", NC_DOUBLE, 1, &dt, &vt));
    ok(nc_put_att_text(nc, vt, "units", time_units.size(), time_units.c_str()));
    if (!calendar.empty())
      ok(nc_put_att_text(nc, vt, "calendar", calendar.size(), calendar.c_str()));
    int vlat = -1, vlon = -1;
    if (latlon) {
      ok(nc_def_var(nc, "lat", NC_DOUBLE, 1, &dy, &vlat));
      ok(nc_put_att_text(nc, vlat, "units", 13, "degrees_north"));
      ok(nc_def_var(nc, "lon", NC_DOUBLE, 1, &dx, &vlon));
      ok(nc_put_att_text(nc, vlon, "units", 12, "degrees_east"));
    }
    std::vector<int> ids;
    for (const auto& v : vars) {
      int id;
      const int dims[3] = {dt, dy, dx};
      const bool packed = v.scale_factor != 0.0;
      ok(nc_def_var(nc, v.name.c_str(), packed ? NC_SHORT : NC_DOUBLE, 3, dims, &id));
      if (!v.units.empty()) ok(nc_put_att_text(nc, id, "units", v.units.size(), v.units.c_str()));
      if (v.has_fill) {
        if (packed) {
          const short f = static_cast<short>(v.fill);
          ok(nc_put_att_short(nc, id, "_FillValue", NC_SHORT, 1, &f));
        } else {
          ok(nc_put_att_double(nc, id, "_FillValue", NC_DOUBLE, 1, &v.fill));
        }
      }
      if (packed) {
        ok(nc_put_att_double(nc, id, "scale_factor", NC_DOUBLE, 1, &v.scale_factor));
        ok(nc_put_att_double(nc, id, "add_offset", NC_DOUBLE, 1, &v.add_offset));
      }
      ids.push_back(id);
    }
    ok(nc_enddef(nc));
    const size_t s0 = 0, nt = times.size();
    if (nt) ok(nc_put_vara_double(nc, vt, &s0, &nt, times.data()));
    if (latlon) {
      ok(nc_put_var_double(nc, vlat, lat.data()));
      ok(nc_put_var_double(nc, vlon, lon.data()));
    }
    for (std::size_t q = 0; q < vars.size(); ++q) {
      std::vector<double> buf(static_cast<std::size_t>(ny_) * nx_);
      for (std::size_t k = 0; k < nt; ++k) {
        for (int j = 0; j < ny_; ++j)
          for (int i = 0; i < nx_; ++i)
            buf[static_cast<std::size_t>(j) * nx_ + i] = vars[q].value(static_cast<int>(k), j, i);
        const size_t start[3] = {k, 0, 0};
        const size_t count[3] = {1, static_cast<size_t>(ny_), static_cast<size_t>(nx_)};
        ok(nc_put_vara_double(nc, ids[q], start, count, buf.data()));
      }
    }
    ok(nc_close(nc));
  }
};

}  // namespace floes::test
