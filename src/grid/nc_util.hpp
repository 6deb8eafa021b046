#pragma once
// Small helpers over the netCDF C API shared by the grid reader and the io writers: every
// failure becomes a floes error that names the file and the variable, and files are
// written under a temporary name and renamed only when complete.
#include <netcdf.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace floes::nc {

/// Throw InputError "<path>: <what>: <netCDF message>" when status is not NC_NOERR.
inline void check(int status, const std::string& path, const std::string& what) {
  if (status != NC_NOERR) throw InputError(path + ": " + what + ": " + nc_strerror(status));
}

inline void put_text(int ncid, int varid, const std::string& name, const std::string& value,
                     const std::string& path) {
  check(nc_put_att_text(ncid, varid, name.c_str(), value.size(), value.c_str()), path,
        "writing attribute '" + name + "'");
}

inline void put_double(int ncid, int varid, const std::string& name, double value,
                       const std::string& path) {
  check(nc_put_att_double(ncid, varid, name.c_str(), NC_DOUBLE, 1, &value), path,
        "writing attribute '" + name + "'");
}

/// Text attribute of a variable (or NC_GLOBAL); empty when absent.
inline std::string get_text(int ncid, int varid, const std::string& name) {
  nc_type t;
  size_t len = 0;
  if (nc_inq_att(ncid, varid, name.c_str(), &t, &len) != NC_NOERR || t != NC_CHAR) return "";
  std::string s(len, '\0');
  if (nc_get_att_text(ncid, varid, name.c_str(), s.data()) != NC_NOERR) return "";
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

/// Temporary name used while a file is written: "<path>.tmp". An interrupted run leaves only
/// this name behind, never a file under the final name.
inline std::string temporary_name(const std::string& path) {
  return path + ".tmp";
}

/// Rename the finished temporary file onto its final name (atomic on one file system).
inline void commit_file(const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(temporary_name(path), path, ec);
  if (ec)
    throw Error(path + ": cannot rename the finished file from '" + temporary_name(path) +
                "': " + ec.message());
}

/// Create a netCDF-4 file at the temporary name of `path` (creating parent folders).
inline int create_temporary(const std::string& path) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(p.parent_path(), ec);
    if (ec)
      throw Error(path + ": cannot create the output folder '" + p.parent_path().string() +
                  "': " + ec.message());
  }
  int ncid = -1;
  const std::string tmp = temporary_name(path);
  const int st = nc_create(tmp.c_str(), NC_CLOBBER | NC_NETCDF4, &ncid);
  if (st != NC_NOERR)
    throw Error(tmp + ": cannot create the file (" + std::string(nc_strerror(st)) +
                "); check that the output folder is writable");
  return ncid;
}

}  // namespace floes::nc
