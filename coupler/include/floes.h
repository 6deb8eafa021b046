/* floes.h — the C interface of floes, the discrete-element sea-ice component.
 *
 * The same operations as the C++ class floes::Bmi (floes/bmi.hpp), which follows the CSDMS
 * Basic Model Interface 2.0, behind an opaque handle. Every function but floes_create,
 * floes_destroy and floes_last_error returns FLOES_OK (0) on success or a FLOES_E* code;
 * floes_last_error(handle) then holds one message naming the function, the variable, grid
 * or time at fault and the fix. No C++ exception crosses this interface.
 *
 * Variables are cell-centred doubles on grid 0 (floes' Eulerian grid), nx * ny values in
 * the order index = j * nx + i (a Fortran array dimensioned (nx, ny) has the same layout).
 * Names and units are those of CICE's NUOPC cap: inputs So_t [K], So_u [m s-1], Sa_u,
 * Faxa_swdn [W m-2], ...; outputs Si_ifrac [1], Fioi_melth [W m-2], Fioi_meltw
 * [kg m-2 s-1], Fioi_taux [N m-2], ... (fluxes per unit ice area, positive into the ocean).
 *
 * Typical host loop, one coupling interval (get_time_step) per update:
 *   floes_t* h = floes_create();
 *   if (floes_initialize(h, "scene.yaml") != FLOES_OK) puts(floes_last_error(h));
 *   while (t < t_end) {
 *     floes_set_value(h, "So_t", sst);  ...            ocean and atmosphere state at t
 *     floes_update(h);                                 floes advances to t + dt
 *     floes_get_value(h, "Fioi_melth", melth); ...     fluxes over [t, t + dt]
 *   }
 *   floes_finalize(h);
 *   floes_destroy(h);
 */
#ifndef FLOES_H
#define FLOES_H

#ifdef __cplusplus
extern "C" {
#endif

/* Error codes. */
#define FLOES_OK 0
#define FLOES_ERROR 1        /* a floes error not covered below */
#define FLOES_ECONFIG 2      /* the config file: unknown key, bad value, wrong units */
#define FLOES_EINPUT 3       /* an input file is missing or malformed */
#define FLOES_EINSTABILITY 4 /* the model state became unphysical; the run must stop */
#define FLOES_EARGUMENT                                                             \
  5                       /* bad argument: null pointer, unknown name, index, grid, \
                             time, buffer too short */
#define FLOES_ESTATE 6    /* not initialized, or already initialized */
#define FLOES_EINTERNAL 7 /* an unexpected failure inside floes (please report) */

/* Longest name, units or type string returned, including the terminating NUL. */
#define FLOES_MAX_NAME 256

typedef struct floes_t floes_t;

/* Handle life cycle. floes_create returns NULL only when memory is exhausted. */
floes_t* floes_create(void);
void floes_destroy(floes_t* h); /* finalizes when needed; NULL is ignored */
/* The message of the last failed call on h ("" when none); valid until the next call on
 * h. With h == NULL: the message for a NULL handle. */
const char* floes_last_error(const floes_t* h);
/* For language bindings: record an error the binding found itself; returns code. */
int floes_set_error(floes_t* h, int code, const char* message);

/* Initialize, run, finalize. */
int floes_initialize(floes_t* h, const char* config_file);
int floes_update(floes_t* h);
int floes_update_until(floes_t* h, double time);
int floes_finalize(floes_t* h);

/* Model information. Strings are copied into name[0 .. len-1], NUL-terminated. */
int floes_get_component_name(floes_t* h, char* name, int len);
int floes_get_input_item_count(floes_t* h, int* count);
int floes_get_output_item_count(floes_t* h, int* count);
/* The index-th name, 0 <= index < item count. */
int floes_get_input_var_name(floes_t* h, int index, char* name, int len);
int floes_get_output_var_name(floes_t* h, int index, char* name, int len);

/* Variable information. */
int floes_get_var_grid(floes_t* h, const char* name, int* grid);
int floes_get_var_type(floes_t* h, const char* name, char* type, int len);
int floes_get_var_units(floes_t* h, const char* name, char* units, int len);
int floes_get_var_itemsize(floes_t* h, const char* name, int* size);
int floes_get_var_nbytes(floes_t* h, const char* name, int* nbytes);
int floes_get_var_location(floes_t* h, const char* name, char* location, int len);

/* Time, in get_time_units ("s") since run.start. */
int floes_get_current_time(floes_t* h, double* time);
int floes_get_start_time(floes_t* h, double* time);
int floes_get_end_time(floes_t* h, double* time);
int floes_get_time_units(floes_t* h, char* units, int len);
int floes_get_time_step(floes_t* h, double* time_step);

/* Getters and setters; dest and src hold grid-size doubles (or count for *_at_indices).
 * floes_get_value_ptr gives the model's own storage, valid until floes_finalize: an input
 * variable's may be written (asking for it counts as setting it), an output variable's is
 * read-only and overwritten by each update. */
int floes_get_value(floes_t* h, const char* name, double* dest);
int floes_get_value_ptr(floes_t* h, const char* name, double** ptr);
int floes_get_value_at_indices(floes_t* h, const char* name, double* dest, const int* inds,
                               int count);
int floes_set_value(floes_t* h, const char* name, const double* src);
int floes_set_value_at_indices(floes_t* h, const char* name, const int* inds, int count,
                               const double* src);

/* Grid information (grid 0). shape, spacing and origin have rank (2) entries in the order
 * (y, x); x has nx and y has ny cell-centre coordinates, m. */
int floes_get_grid_rank(floes_t* h, int grid, int* rank);
int floes_get_grid_size(floes_t* h, int grid, int* size);
int floes_get_grid_type(floes_t* h, int grid, char* type, int len);
int floes_get_grid_shape(floes_t* h, int grid, int* shape);
int floes_get_grid_spacing(floes_t* h, int grid, double* spacing);
int floes_get_grid_origin(floes_t* h, int grid, double* origin);
int floes_get_grid_x(floes_t* h, int grid, double* x);
int floes_get_grid_y(floes_t* h, int grid, double* y);
int floes_get_grid_z(floes_t* h, int grid, double* z);
int floes_get_grid_node_count(floes_t* h, int grid, int* count);
int floes_get_grid_edge_count(floes_t* h, int grid, int* count);
int floes_get_grid_face_count(floes_t* h, int grid, int* count);
/* floes extensions: cell areas (m2) and land mask (1 ocean, 0 land), grid-size values. */
int floes_get_grid_cell_area(floes_t* h, int grid, double* area);
int floes_get_grid_mask(floes_t* h, int grid, int* mask);

#ifdef __cplusplus
}
#endif

#endif /* FLOES_H */
