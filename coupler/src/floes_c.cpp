// The C interface (floes.h) over floes::Bmi: every entry point catches every exception and
// turns it into an error code plus the message of floes_last_error.
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "floes.h"
#include "floes/bmi.hpp"

struct floes_t {
  floes::Bmi bmi;
  std::string error;
};

namespace {

const char* const kNullHandle = "floes: the floes_t handle is NULL; create one with floes_create()";

int record(floes_t* h, int code, const char* message) noexcept {
  try {
    h->error = message;
  } catch (...) {
    h->error.clear();  // no memory for the message: the code still tells what went wrong
  }
  return code;
}

// Run f() for the C function `function`, mapping exceptions to codes.
template <class F>
int guarded(floes_t* h, const char* function, F&& f) noexcept {
  if (!h) return FLOES_EARGUMENT;
  try {
    h->error.clear();
    return f();
  } catch (const floes::ConfigError& e) {
    return record(h, FLOES_ECONFIG, e.what());
  } catch (const floes::InputError& e) {
    return record(h, FLOES_EINPUT, e.what());
  } catch (const floes::InstabilityError& e) {
    return record(h, FLOES_EINSTABILITY, e.what());
  } catch (const floes::StateError& e) {
    return record(h, FLOES_ESTATE, e.what());
  } catch (const floes::ArgumentError& e) {
    return record(h, FLOES_EARGUMENT, e.what());
  } catch (const floes::Error& e) {
    return record(h, FLOES_ERROR, e.what());
  } catch (const std::bad_alloc&) {
    try {
      return record(h, FLOES_EINTERNAL, (std::string(function) + ": out of memory").c_str());
    } catch (...) {
      return FLOES_EINTERNAL;
    }
  } catch (const std::exception& e) {
    try {
      return record(h, FLOES_EINTERNAL,
                    (std::string(function) + ": internal error: " + e.what()).c_str());
    } catch (...) {
      return FLOES_EINTERNAL;
    }
  } catch (...) {
    try {
      return record(h, FLOES_EINTERNAL,
                    (std::string(function) + ": unknown internal error").c_str());
    } catch (...) {
      return FLOES_EINTERNAL;
    }
  }
}

// A NULL pointer argument: an ArgumentError naming the function and the argument.
void need(const void* p, const char* function, const char* argument) {
  if (!p) {
    throw floes::ArgumentError(std::string(function) + ": argument '" + argument + "' is NULL");
  }
}

std::string name_arg(const char* name, const char* function) {
  need(name, function, "name");
  return name;
}

// Copy s into buf[0 .. len-1] with the NUL, or fail when it does not fit.
int copy_out(const std::string& s, char* buf, int len, const char* function) {
  need(buf, function, "buffer");
  if (len < static_cast<int>(s.size()) + 1) {
    throw floes::ArgumentError(std::string(function) + ": the buffer of " + std::to_string(len) +
                               " characters is too short for '" + s + "' (needs " +
                               std::to_string(s.size() + 1) + "; FLOES_MAX_NAME is " +
                               std::to_string(FLOES_MAX_NAME) + ")");
  }
  std::memcpy(buf, s.c_str(), s.size() + 1);
  return FLOES_OK;
}

std::string indexed_name(const std::vector<std::string>& names, int index, const char* function,
                         const char* kind) {
  if (index < 0 || index >= static_cast<int>(names.size())) {
    throw floes::ArgumentError(std::string(function) + ": index " + std::to_string(index) +
                               " is outside 0 .. " + std::to_string(names.size() - 1) + " (" +
                               std::to_string(names.size()) + " " + kind + " variables)");
  }
  return names[static_cast<std::size_t>(index)];
}

}  // namespace

extern "C" {

floes_t* floes_create(void) {
  return new (std::nothrow) floes_t;
}

void floes_destroy(floes_t* h) {
  delete h;
}

const char* floes_last_error(const floes_t* h) {
  return h ? h->error.c_str() : kNullHandle;
}

int floes_set_error(floes_t* h, int code, const char* message) {
  if (!h) return code;
  // Not through guarded(): message may be floes_last_error(h) itself.
  if (message != h->error.c_str()) record(h, code, message ? message : "");
  return code;
}

// ---- Initialize, run, finalize ----------------------------------------------------------

int floes_initialize(floes_t* h, const char* config_file) {
  return guarded(h, "floes_initialize", [&] {
    need(config_file, "floes_initialize", "config_file");
    h->bmi.initialize(config_file);
    return FLOES_OK;
  });
}

int floes_update(floes_t* h) {
  return guarded(h, "floes_update", [&] {
    h->bmi.update();
    return FLOES_OK;
  });
}

int floes_update_until(floes_t* h, double time) {
  return guarded(h, "floes_update_until", [&] {
    h->bmi.update_until(time);
    return FLOES_OK;
  });
}

int floes_finalize(floes_t* h) {
  return guarded(h, "floes_finalize", [&] {
    h->bmi.finalize();
    return FLOES_OK;
  });
}

// ---- Model information ------------------------------------------------------------------

int floes_get_component_name(floes_t* h, char* name, int len) {
  return guarded(h, "floes_get_component_name", [&] {
    return copy_out(h->bmi.get_component_name(), name, len, "floes_get_component_name");
  });
}

int floes_get_input_item_count(floes_t* h, int* count) {
  return guarded(h, "floes_get_input_item_count", [&] {
    need(count, "floes_get_input_item_count", "count");
    *count = h->bmi.get_input_item_count();
    return FLOES_OK;
  });
}

int floes_get_output_item_count(floes_t* h, int* count) {
  return guarded(h, "floes_get_output_item_count", [&] {
    need(count, "floes_get_output_item_count", "count");
    *count = h->bmi.get_output_item_count();
    return FLOES_OK;
  });
}

int floes_get_input_var_name(floes_t* h, int index, char* name, int len) {
  const char* fn = "floes_get_input_var_name";
  return guarded(h, fn, [&] {
    return copy_out(indexed_name(h->bmi.get_input_var_names(), index, fn, "input"), name, len, fn);
  });
}

int floes_get_output_var_name(floes_t* h, int index, char* name, int len) {
  const char* fn = "floes_get_output_var_name";
  return guarded(h, fn, [&] {
    return copy_out(indexed_name(h->bmi.get_output_var_names(), index, fn, "output"), name, len,
                    fn);
  });
}

// ---- Variable information ---------------------------------------------------------------

int floes_get_var_grid(floes_t* h, const char* name, int* grid) {
  const char* fn = "floes_get_var_grid";
  return guarded(h, fn, [&] {
    const std::string n = name_arg(name, fn);
    need(grid, fn, "grid");
    *grid = h->bmi.get_var_grid(n);
    return FLOES_OK;
  });
}

int floes_get_var_type(floes_t* h, const char* name, char* type, int len) {
  const char* fn = "floes_get_var_type";
  return guarded(h, fn,
                 [&] { return copy_out(h->bmi.get_var_type(name_arg(name, fn)), type, len, fn); });
}

int floes_get_var_units(floes_t* h, const char* name, char* units, int len) {
  const char* fn = "floes_get_var_units";
  return guarded(
      h, fn, [&] { return copy_out(h->bmi.get_var_units(name_arg(name, fn)), units, len, fn); });
}

int floes_get_var_itemsize(floes_t* h, const char* name, int* size) {
  const char* fn = "floes_get_var_itemsize";
  return guarded(h, fn, [&] {
    const std::string n = name_arg(name, fn);
    need(size, fn, "size");
    *size = h->bmi.get_var_itemsize(n);
    return FLOES_OK;
  });
}

int floes_get_var_nbytes(floes_t* h, const char* name, int* nbytes) {
  const char* fn = "floes_get_var_nbytes";
  return guarded(h, fn, [&] {
    const std::string n = name_arg(name, fn);
    need(nbytes, fn, "nbytes");
    *nbytes = h->bmi.get_var_nbytes(n);
    return FLOES_OK;
  });
}

int floes_get_var_location(floes_t* h, const char* name, char* location, int len) {
  const char* fn = "floes_get_var_location";
  return guarded(h, fn, [&] {
    return copy_out(h->bmi.get_var_location(name_arg(name, fn)), location, len, fn);
  });
}

// ---- Time -------------------------------------------------------------------------------

#define FLOES_TIME_GETTER(cname, method) \
  int cname(floes_t* h, double* time) {  \
    return guarded(h, #cname, [&] {      \
      need(time, #cname, "time");        \
      *time = h->bmi.method();           \
      return FLOES_OK;                   \
    });                                  \
  }
FLOES_TIME_GETTER(floes_get_current_time, get_current_time)
FLOES_TIME_GETTER(floes_get_start_time, get_start_time)
FLOES_TIME_GETTER(floes_get_end_time, get_end_time)
FLOES_TIME_GETTER(floes_get_time_step, get_time_step)
#undef FLOES_TIME_GETTER

int floes_get_time_units(floes_t* h, char* units, int len) {
  return guarded(h, "floes_get_time_units", [&] {
    return copy_out(h->bmi.get_time_units(), units, len, "floes_get_time_units");
  });
}

// ---- Getters and setters ----------------------------------------------------------------

int floes_get_value(floes_t* h, const char* name, double* dest) {
  const char* fn = "floes_get_value";
  return guarded(h, fn, [&] {
    const std::string n = name_arg(name, fn);
    need(dest, fn, "dest");
    h->bmi.get_value(n, dest);
    return FLOES_OK;
  });
}

int floes_get_value_ptr(floes_t* h, const char* name, double** ptr) {
  const char* fn = "floes_get_value_ptr";
  return guarded(h, fn, [&] {
    const std::string n = name_arg(name, fn);
    need(ptr, fn, "ptr");
    *ptr = h->bmi.get_value_ptr(n);
    return FLOES_OK;
  });
}

int floes_get_value_at_indices(floes_t* h, const char* name, double* dest, const int* inds,
                               int count) {
  const char* fn = "floes_get_value_at_indices";
  return guarded(h, fn, [&] {
    const std::string n = name_arg(name, fn);
    if (count > 0) need(dest, fn, "dest");
    h->bmi.get_value_at_indices(n, dest, inds, count);
    return FLOES_OK;
  });
}

int floes_set_value(floes_t* h, const char* name, const double* src) {
  const char* fn = "floes_set_value";
  return guarded(h, fn, [&] {
    const std::string n = name_arg(name, fn);
    need(src, fn, "src");
    h->bmi.set_value(n, src);
    return FLOES_OK;
  });
}

int floes_set_value_at_indices(floes_t* h, const char* name, const int* inds, int count,
                               const double* src) {
  const char* fn = "floes_set_value_at_indices";
  return guarded(h, fn, [&] {
    const std::string n = name_arg(name, fn);
    if (count > 0) need(src, fn, "src");
    h->bmi.set_value_at_indices(n, inds, count, src);
    return FLOES_OK;
  });
}

// ---- Grid -------------------------------------------------------------------------------

#define FLOES_GRID_INT(cname, method, arg)    \
  int cname(floes_t* h, int grid, int* arg) { \
    return guarded(h, #cname, [&] {           \
      need(arg, #cname, #arg);                \
      *arg = h->bmi.method(grid);             \
      return FLOES_OK;                        \
    });                                       \
  }
FLOES_GRID_INT(floes_get_grid_rank, get_grid_rank, rank)
FLOES_GRID_INT(floes_get_grid_size, get_grid_size, size)
FLOES_GRID_INT(floes_get_grid_node_count, get_grid_node_count, count)
FLOES_GRID_INT(floes_get_grid_edge_count, get_grid_edge_count, count)
FLOES_GRID_INT(floes_get_grid_face_count, get_grid_face_count, count)
#undef FLOES_GRID_INT

#define FLOES_GRID_ARRAY(cname, method, type, arg) \
  int cname(floes_t* h, int grid, type* arg) {     \
    return guarded(h, #cname, [&] {                \
      need(arg, #cname, #arg);                     \
      h->bmi.method(grid, arg);                    \
      return FLOES_OK;                             \
    });                                            \
  }
FLOES_GRID_ARRAY(floes_get_grid_shape, get_grid_shape, int, shape)
FLOES_GRID_ARRAY(floes_get_grid_spacing, get_grid_spacing, double, spacing)
FLOES_GRID_ARRAY(floes_get_grid_origin, get_grid_origin, double, origin)
FLOES_GRID_ARRAY(floes_get_grid_x, get_grid_x, double, x)
FLOES_GRID_ARRAY(floes_get_grid_y, get_grid_y, double, y)
FLOES_GRID_ARRAY(floes_get_grid_z, get_grid_z, double, z)
FLOES_GRID_ARRAY(floes_get_grid_cell_area, get_grid_cell_area, double, area)
FLOES_GRID_ARRAY(floes_get_grid_mask, get_grid_mask, int, mask)
#undef FLOES_GRID_ARRAY

int floes_get_grid_type(floes_t* h, int grid, char* type, int len) {
  return guarded(h, "floes_get_grid_type", [&] {
    return copy_out(h->bmi.get_grid_type(grid), type, len, "floes_get_grid_type");
  });
}

}  // extern "C"
