/* floes.h from a C compiler: the header is plain C, and a C host can run a coupling step and
 * read an error message.   test_c_header SCENE.yaml   (exit code 0: every check passed) */
#include <stdio.h>
#include <string.h>

#include "floes.h"

static int failures = 0;

static void expect(int ok, const char* what) {
  if (!ok) {
    ++failures;
    fprintf(stderr, "FAILED: %s\n", what);
  }
}

int main(int argc, char** argv) {
  double sst[128], wind[128], t = -1.0, dt = 0.0;
  double* ifrac = NULL;
  char units[FLOES_MAX_NAME];
  int k, n = 0;
  floes_t* h;
  if (argc != 2) return 2;
  h = floes_create();
  expect(h != NULL, "floes_create");
  expect(floes_initialize(h, argv[1]) == FLOES_OK, floes_last_error(h));
  expect(floes_get_grid_size(h, 0, &n) == FLOES_OK && n == 128, "grid size 128");
  expect(
      floes_get_var_units(h, "So_t", units, FLOES_MAX_NAME) == FLOES_OK && strcmp(units, "K") == 0,
      "So_t in K");
  for (k = 0; k < 128; ++k) {
    sst[k] = 271.5;
    wind[k] = 10.0;
  }
  expect(floes_set_value(h, "So_t", sst) == FLOES_OK, "set So_t");
  expect(floes_set_value(h, "Sa_u", wind) == FLOES_OK, "set Sa_u");
  expect(floes_get_value_ptr(h, "Si_ifrac", &ifrac) == FLOES_OK && ifrac != NULL, "ptr");
  expect(floes_update(h) == FLOES_OK, "update");
  expect(floes_get_current_time(h, &t) == FLOES_OK && floes_get_time_step(h, &dt) == FLOES_OK &&
             t == dt && dt == 3600.0,
         "one interval");
  expect(ifrac[0] == 0.0 && ifrac[16 * 3 + 2] > 0.5, "ice in the western channel, none on land");
  expect(floes_update_until(h, 1.5 * dt) == FLOES_EARGUMENT &&
             strstr(floes_last_error(h), "whole number") != NULL,
         "half interval error");
  expect(floes_get_value(h, "Si_ifrc", sst) == FLOES_EARGUMENT &&
             strstr(floes_last_error(h), "did you mean 'Si_ifrac'") != NULL,
         "unknown name");
  expect(floes_finalize(h) == FLOES_OK, "finalize");
  floes_destroy(h);
  if (failures) {
    fprintf(stderr, "%d check(s) failed\n", failures);
    return 1;
  }
  printf("test_c_header: all checks passed\n");
  return 0;
}
