/* bpm2d C API: the engine as a compute backend for C, Fortran (bind(C)), Julia, ...
 *
 * Opaque handles; every call returns a bpm_status, BPM_OK (0) on success, and on
 * failure keeps a message naming the field, the value and the fix, read with
 * bpm_last_error() (per thread, until the next failing call). No C++ exception crosses
 * this interface. Units are SI (m, kg, s, N, Pa). Link with -lbpm2d_c.
 */
#ifndef BPM2D_H
#define BPM2D_H

#include <stddef.h>
#include <stdint.h>

#if defined(__GNUC__)
#define BPM_C_API __attribute__((visibility("default")))
#else
#define BPM_C_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  BPM_OK = 0,
  BPM_ERROR_INPUT = 1,     /* bad input: a value out of range, a missing file, a wrong name */
  BPM_ERROR_RUN = 2,       /* the run failed (an instability was detected and stopped) */
  BPM_ERROR_NULL = 3,      /* a required pointer argument was NULL */
  BPM_ERROR_TYPE = 4,      /* a column read as the wrong type */
  BPM_ERROR_CAPACITY = 5,  /* a caller buffer too small (the size needed is returned) */
  BPM_ERROR_INTERNAL = 6   /* anything else (out of memory, ...) */
} bpm_status;

/* The *_RANGE_MIN_ and *_RANGE_MAX_ members widen each enum to every int value, so a caller's out-of-range
   value is a defined value that the library can refuse (BPM_ERROR_INPUT) rather than
   undefined behaviour on the C++ side (found by UBSan, issue #16). */
typedef enum {
  BPM_PARTICLES = 0, BPM_CONTACTS = 1, BPM_WALL_CONTACTS = 2, BPM_WALLS = 3,
  BPM_STORE_RANGE_MIN_ = -0x7fffffff - 1, BPM_STORE_RANGE_MAX_ = 0x7fffffff
} bpm_store;
typedef enum {
  BPM_FLOAT32 = 0, BPM_FLOAT64 = 1, BPM_INT32 = 2, BPM_INT64 = 3, BPM_UINT8 = 4, BPM_STRING = 5,
  BPM_TYPE_RANGE_MIN_ = -0x7fffffff - 1, BPM_TYPE_RANGE_MAX_ = 0x7fffffff
} bpm_type;

typedef struct bpm_sim bpm_sim;        /* a simulation */
typedef struct bpm_result bpm_result;  /* the result of a lab test: named figures */

/* Run settings; bpm_settings_default() fills the engine's defaults. */
typedef struct {
  double thickness;        /* m (1, as PFC2D) */
  double damping;          /* local damping alpha (0.7) */
  double timestep_factor;  /* safety factor on the critical step (0.8) */
  double fixed_timestep;   /* s; 0 = automatic */
  double gravity_x, gravity_y;
  int threads;             /* 0: all cores */
  uint64_t seed;           /* keys the bond-strength draws */
} bpm_settings;

BPM_C_API const char* bpm_version(void);
BPM_C_API const char* bpm_last_error(void);
/* The laws this build has, as "linear, hertz, none": the names bpm_add_material and
 * bpm_set_material_law take (generated from the engine's list of laws). */
BPM_C_API const char* bpm_contact_models(void);
BPM_C_API const char* bpm_bond_models(void);
BPM_C_API bpm_settings bpm_settings_default(void);

BPM_C_API bpm_status bpm_create(const bpm_settings* settings /* NULL: defaults */, bpm_sim** out);
BPM_C_API void bpm_destroy(bpm_sim* sim); /* NULL is ignored */

/* Materials: Table 1 concrete of the study, then any parameter by its name (the scene
 * keys of docs/scene-format.md: "contact_modulus", "pb_tensile_mean", ...). */
BPM_C_API bpm_status bpm_add_material(bpm_sim* sim, const char* contact_model /* one of bpm_contact_models() */,
                                      int* index);
/* A material's law by its key: "contact_model" (bpm_contact_models()) or "bond_model"
 * (bpm_bond_models()). */
BPM_C_API bpm_status bpm_set_material_law(bpm_sim* sim, int material, const char* key, const char* name);
BPM_C_API bpm_status bpm_set_material(bpm_sim* sim, int material, const char* parameter, double value);

/* n discs at once; material may be NULL (all 0); ids (n) receives their ids, may be NULL. */
BPM_C_API bpm_status bpm_add_discs(bpm_sim* sim, size_t n, const double* x, const double* y,
                                   const double* radius, const int32_t* material, int64_t* ids);
/* A wall segment, the specimen to the left of (x0, y0) -> (x1, y1), moving at (vx, vy). */
BPM_C_API bpm_status bpm_add_wall(bpm_sim* sim, const char* name, double x0, double y0, double x1,
                                  double y1, double vx, double vy, int* index);
/* A specimen by PFC2D genesis: a width x height rectangle (m) of discs of smallest
 * radius rmin, bonded, into an empty simulation holding material 0. */
BPM_C_API bpm_status bpm_build_rectangle(bpm_sim* sim, double width, double height, double rmin,
                                         uint64_t seed);
BPM_C_API bpm_status bpm_install_bonds(bpm_sim* sim, double max_gap, int64_t* made /* may be NULL */);

/* A periodic cell [0, lx) x [0, ly) (m; docs/physics.md "Periodic cell"): no walls, contacts
 * and bonds across its sides; (0, 0) removes it. Each axis (0: x, 1: y) moves at a strain
 * rate (1/s, > 0 extends), or, with stress_control set, is servo-held at `stress` (Pa,
 * compression positive) with |rate| <= max_strain_rate. bpm_periodic_cell reads the cell's
 * lengths and its Love-Weber stress of the last step (any pointer may be NULL). */
BPM_C_API bpm_status bpm_set_periodic_cell(bpm_sim* sim, double lx, double ly);
BPM_C_API bpm_status bpm_set_cell_control(bpm_sim* sim, int axis, int stress_control, double strain_rate,
                                          double stress, double max_strain_rate);
BPM_C_API bpm_status bpm_periodic_cell(const bpm_sim* sim, double* lx, double* ly, double* stress_xx,
                                       double* stress_yy, double* stress_xy);

BPM_C_API bpm_status bpm_step(bpm_sim* sim, int64_t steps);
BPM_C_API bpm_status bpm_count(const bpm_sim* sim, bpm_store store, size_t* rows);

/* Columns by name (docs/engine-design.md; bpm_column_name lists them). Borrowed: the
 * pointer into the engine's storage, rows in the store's current order, valid until the
 * store changes shape (particles: until discs are added or removed; contacts: until
 * the next step). Copied: into the caller's buffer, converted to double, capacity in
 * values; on BPM_ERROR_CAPACITY *rows holds the size needed. */
BPM_C_API bpm_status bpm_column_count(const bpm_sim* sim, bpm_store store, size_t* count);
BPM_C_API bpm_status bpm_column_name(const bpm_sim* sim, bpm_store store, size_t k, const char** name,
                                     bpm_type* type);
BPM_C_API bpm_status bpm_column_borrow(const bpm_sim* sim, bpm_store store, const char* name,
                                       const void** data, bpm_type* type, size_t* rows);
BPM_C_API bpm_status bpm_column_copy(const bpm_sim* sim, bpm_store store, const char* name, double* out,
                                     size_t capacity, size_t* rows);

/* Coupling: a force and torque added to a disc every step until changed. */
BPM_C_API bpm_status bpm_set_external_forces(bpm_sim* sim, size_t n, const int64_t* ids, const double* fx,
                                             const double* fy, const double* torque /* may be NULL */);

/* Lab tests on the specimen in sim (docs/physics.md "Lab tests"): "ucs", "brazilian" or
 * "direct_shear", platens at velocity (m/s each; 0: the paper's 0.016). "ucs" and
 * "brazilian" load quasi-statically (faster while elastic, velocity from the first cracks:
 * docs/physics.md "Loading control"); "ucs_constant" and "brazilian_constant" keep velocity
 * from the first step, as the paper. The result's figures are the fields of summary.json
 * (peak_stress_pa, youngs_modulus_pa, ...). */
BPM_C_API bpm_status bpm_run_test(bpm_sim* sim, const char* test, double velocity, bpm_result** out);
BPM_C_API bpm_status bpm_result_value(const bpm_result* r, const char* key, double* value);
BPM_C_API size_t bpm_result_size(const bpm_result* r);
BPM_C_API const char* bpm_result_key(const bpm_result* r, size_t k);
BPM_C_API void bpm_result_destroy(bpm_result* r); /* NULL is ignored */

/* Checkpoints: the full state, restarted bit for bit. */
BPM_C_API bpm_status bpm_save_checkpoint(const bpm_sim* sim, const char* path);
BPM_C_API bpm_status bpm_load_checkpoint(const char* path, bpm_sim** out);

#ifdef __cplusplus
}
#endif
#endif /* BPM2D_H */
