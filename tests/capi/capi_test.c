/* The C API from C (compiled by cc, not c++): a small bonded specimen built, stepped,
 * read back, tested in UCS and checkpointed; every error path returns its code and a
 * message. Prints "N passed, M failed" and exits non-zero on any failure. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bpm2d.h"

static int passed = 0, failed = 0;

static void check(int ok, const char* what) {
  if (ok) {
    ++passed;
  } else {
    ++failed;
    printf("FAIL %s (last error: %s)\n", what, bpm_last_error());
  }
}

/* The call returned `want` and left a message containing `fragment`. */
static void check_error(bpm_status got, bpm_status want, const char* fragment, const char* what) {
  const int ok = got == want && strstr(bpm_last_error(), fragment) != NULL;
  if (!ok) printf("  %s: status %d (wanted %d), message: %s\n", what, (int)got, (int)want, bpm_last_error());
  check(ok, what);
}

int main(void) {
  bpm_sim* sim = NULL;
  bpm_settings s = bpm_settings_default();
  s.threads = 2;
  s.seed = 3;
  check(bpm_create(&s, &sim) == BPM_OK && sim != NULL, "create");
  int mat = -1;
  check(bpm_add_material(sim, "linear", &mat) == BPM_OK && mat == 0, "add material");
  check(bpm_set_material(sim, mat, "pb_tensile_mean", 40e6) == BPM_OK, "set a bond strength by name");
  check(strstr(bpm_contact_models(), "none") != NULL && strstr(bpm_contact_models(), "hertz") != NULL,
        "the contact laws listed");
  check(strstr(bpm_bond_models(), "parallel") != NULL && strstr(bpm_bond_models(), "flatjoint") != NULL,
        "the bonded laws listed");
  check(bpm_set_material_law(sim, mat, "bond_model", "parallel") == BPM_OK, "set the bonded law by name");
  check_error(bpm_set_material_law(sim, mat, "bond_model", "glue"), BPM_ERROR_INPUT, "bond_model",
              "an unknown bonded law is refused, naming the key");
  check(bpm_build_rectangle(sim, 0.003, 0.006, 0.27e-3, 3) == BPM_OK, "build a 3 x 6 mm bonded specimen");
  size_t n = 0;
  check(bpm_count(sim, BPM_PARTICLES, &n) == BPM_OK && n > 20, "disc count");
  check(bpm_step(sim, 200) == BPM_OK, "step");

  /* Positions: borrowed (zero-copy) and copied agree; all finite, inside the specimen. */
  const void* data = NULL;
  bpm_type type;
  size_t rows = 0;
  check(bpm_column_borrow(sim, BPM_PARTICLES, "x", &data, &type, &rows) == BPM_OK && rows == n, "borrow x");
  check(type == BPM_FLOAT64 || type == BPM_FLOAT32, "x is a real column");
  double x[4096], y[4096];
  check(n < 4096, "buffer large enough");
  check(bpm_column_copy(sim, BPM_PARTICLES, "x", x, 4096, &rows) == BPM_OK && rows == n, "copy x");
  check(bpm_column_copy(sim, BPM_PARTICLES, "y", y, 4096, &rows) == BPM_OK && rows == n, "copy y");
  int same = 1, inside = 1;
  for (size_t k = 0; k < n; ++k) {
    const double b = type == BPM_FLOAT64 ? ((const double*)data)[k] : ((const float*)data)[k];
    same = same && b == x[k];
    inside = inside && isfinite(x[k]) && isfinite(y[k]) && x[k] > -1e-3 && x[k] < 4e-3 && y[k] > -1e-3 && y[k] < 7e-3;
  }
  check(same, "borrowed and copied positions agree");
  check(inside, "positions finite and inside the specimen");
  size_t columns = 0;
  const char* name = NULL;
  check(bpm_column_count(sim, BPM_CONTACTS, &columns) == BPM_OK && columns > 5, "contact columns listed");
  check(bpm_column_name(sim, BPM_CONTACTS, 0, &name, &type) == BPM_OK && strcmp(name, "i") == 0, "first contact column");

  /* A lab test on the specimen, and a checkpoint round trip. */
  bpm_result* r = NULL;
  double peak = 0, cracks = 0;
  check(bpm_run_test(sim, "ucs", 0.05, &r) == BPM_OK && r != NULL, "UCS test");
  check(bpm_result_value(r, "peak_stress_pa", &peak) == BPM_OK && peak > 1e6, "UCS peak stress");
  check(bpm_result_value(r, "cracks_tensile", &cracks) == BPM_OK && cracks >= 1, "UCS cracks");
  check(bpm_result_size(r) > 10 && bpm_result_key(r, 0) != NULL, "result keys");
  check_error(bpm_result_value(r, "no_such_key", &peak), BPM_ERROR_INPUT, "no_such_key", "unknown result key");
  bpm_result_destroy(r);
  check(bpm_save_checkpoint(sim, "capi_test_checkpoint.h5") == BPM_OK, "save checkpoint");
  bpm_sim* back = NULL;
  check(bpm_load_checkpoint("capi_test_checkpoint.h5", &back) == BPM_OK && back != NULL, "load checkpoint");
  double xb[4096];
  check(bpm_column_copy(back, BPM_PARTICLES, "x", xb, 4096, &rows) == BPM_OK, "copy x after restart");
  check(bpm_column_copy(sim, BPM_PARTICLES, "x", x, 4096, &rows) == BPM_OK && memcmp(x, xb, rows * sizeof(double)) == 0,
        "restart keeps the positions");
  bpm_destroy(back);

  /* External forces. */
  int64_t id = 0;
  double fx = 1.0, fy = 0.0;
  check(bpm_set_external_forces(sim, 1, &id, &fx, &fy, NULL) == BPM_OK, "external force");

  /* Every error path: a code and a message. */
  check_error(bpm_step(NULL, 1), BPM_ERROR_NULL, "sim is NULL", "NULL handle");
  check_error(bpm_create(NULL, NULL), BPM_ERROR_NULL, "out is NULL", "NULL out");
  check_error(bpm_step(sim, -1), BPM_ERROR_INPUT, "steps = -1", "negative steps");
  check_error(bpm_set_material(sim, 0, "pb_modulus", -1), BPM_ERROR_INPUT, "pb_modulus = -1", "bad modulus");
  check_error(bpm_set_material(sim, 0, "no_such", 1), BPM_ERROR_INPUT, "no_such", "unknown parameter");
  check_error(bpm_set_material(sim, 7, "pb_modulus", 1), BPM_ERROR_INPUT, "names no material", "unknown material");
  check_error(bpm_add_material(sim, "hertzian", &mat), BPM_ERROR_INPUT, "hertzian", "unknown contact law");
  check_error(bpm_column_borrow(sim, BPM_PARTICLES, "no_such", &data, &type, &rows), BPM_ERROR_INPUT,
              "no such column", "unknown column");
  check_error(bpm_column_copy(sim, BPM_PARTICLES, "x", x, 2, &rows), BPM_ERROR_CAPACITY, "pass a buffer", "small buffer");
  check(rows == n, "small buffer returns the size needed");
  check_error(bpm_column_copy(sim, BPM_WALLS, "name", x, 4096, &rows), BPM_ERROR_TYPE, "holds text", "text column");
  check_error(bpm_count(sim, (bpm_store)9, &rows), BPM_ERROR_INPUT, "is not a bpm_store", "bad store");
  check_error(bpm_run_test(sim, "triaxial", 0, &r), BPM_ERROR_INPUT, "triaxial", "unknown test");
  check_error(bpm_save_checkpoint(sim, "/nonexistent/dir/x.h5"), BPM_ERROR_INPUT, "does not exist", "unwritable checkpoint");
  check_error(bpm_load_checkpoint("/nonexistent/x.h5", &back), BPM_ERROR_INPUT, "cannot be read", "missing checkpoint");
  check_error(bpm_add_discs(sim, 1, x, y, NULL, NULL, NULL), BPM_ERROR_NULL, "radius", "NULL radius");
  double bad_r = -1;
  check_error(bpm_add_discs(sim, 1, x, y, &bad_r, NULL, NULL), BPM_ERROR_INPUT, "radius = -1", "negative radius");
  check_error(bpm_add_wall(sim, "w", 0, 0, 0, 0, 0, 0, NULL), BPM_ERROR_INPUT, "length = 0", "zero-length wall");
  check_error(bpm_build_rectangle(sim, 0.003, 0.006, 0.27e-3, 1), BPM_ERROR_INPUT, "already present",
              "genesis into a full simulation");
  bpm_destroy(sim);
  bpm_destroy(NULL);

  /* A bonded hexagonal lattice of 4 x 4 discs in a periodic cell, shortened along y with
     x held at zero stress: the cell shrinks and carries a compressive sigma_yy. */
  bpm_sim* cell = NULL;
  check(bpm_create(NULL, &cell) == BPM_OK, "create a periodic simulation");
  check(bpm_add_material(cell, "linear", &mat) == BPM_OK, "its material");
  const double R = 1e-3, h = sqrt(3.0) * R;
  double cx[16], cy[16], cr[16];
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      cx[4 * j + i] = (i + 0.25 + 0.5 * (j % 2)) * 2 * R;
      cy[4 * j + i] = (j + 0.5) * h;
      cr[4 * j + i] = R;
    }
  check(bpm_set_periodic_cell(cell, 8 * R, 4 * h) == BPM_OK, "a periodic cell");
  check(bpm_add_discs(cell, 16, cx, cy, cr, NULL, NULL) == BPM_OK, "its lattice");
  int64_t bonds = 0;
  check(bpm_install_bonds(cell, 1e-9, &bonds) == BPM_OK && bonds == 48, "every lattice pair bonded, across the sides too");
  check(bpm_set_cell_control(cell, 1, 0, -1.0, 0, 0) == BPM_OK, "y at a strain rate");
  check(bpm_set_cell_control(cell, 0, 1, 0, 0, 10.0) == BPM_OK, "x servo-held at zero stress");
  check(bpm_step(cell, 2000) == BPM_OK, "step the cell");
  double lx = 0, ly = 0, sxx = 0, syy = 0;
  check(bpm_periodic_cell(cell, &lx, &ly, &sxx, &syy, NULL) == BPM_OK, "read the cell");
  check(ly < 4 * h && syy > 0 && fabs(sxx) < 0.05 * syy, "the cell shortened and carries sigma_yy, sigma_xx held near 0");
  check_error(bpm_set_cell_control(cell, 5, 0, 0, 0, 0), BPM_ERROR_INPUT, "axis", "bad cell axis");
  check_error(bpm_set_periodic_cell(cell, -1, 1), BPM_ERROR_INPUT, "lx", "negative cell length");
  bpm_destroy(cell);
  printf("%s: %d passed, %d failed\n", bpm_version(), passed, failed);
  return failed == 0 ? 0 : 1;
}
