/* SPDX-License-Identifier: MIT */
/* elfric's C API (C99): laws from the registry, the tangential law with memory, and
 * caller-owned, trivially copyable contact states. docs/c_api.md is the guide.
 *
 * Conventions. Every function that can fail returns an int status (ELFRIC_OK = 0) and
 * writes its results through pointers; on failure nothing is written and
 * elfric_last_error() holds one line naming the parameter and the value. No exception,
 * abort or output ever crosses this boundary. Units are the caller's (any consistent
 * set); angles are in radians. Handles (pair, law, engine) are immutable once created:
 * one handle may be shared by threads; each thread steps its own states. */
#ifndef ELFRIC_H
#define ELFRIC_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(__GNUC__)
#define ELFRIC_API __attribute__((visibility("default")))
#else
#define ELFRIC_API
#endif

/* The layout of a state block; elfric_state_check refuses blocks of another version.
   3: the band count before the bands, the dissipation after them (issue 15). */
#define ELFRIC_STATE_LAYOUT_VERSION 3
/* The layout of a two-component (vector) state block, versioned on its own (2: as 3 above). */
#define ELFRIC_VECTOR_STATE_LAYOUT_VERSION 2

typedef enum elfric_status {
  ELFRIC_OK = 0,
  ELFRIC_INVALID_ARGUMENT = 1, /* a parameter outside its domain, malformed text, a NULL pointer */
  ELFRIC_MODEL_ERROR = 2,      /* the model cannot answer: force control at or beyond sliding */
  ELFRIC_BAD_STATE = 3,        /* not a state of this engine: uninitialised, other layout, other engine */
  ELFRIC_UNSUPPORTED = 4,      /* displacement control for a law without a finite approach; the vector form
                                  for a law that is not 3D with a finite approach, or a merging or
                                  force-relative engine */
  ELFRIC_OUT_OF_MEMORY = 5,
  ELFRIC_INTERNAL_ERROR = 6
} elfric_status;

typedef enum elfric_regime {
  ELFRIC_STUCK = 0,        /* no point slipped */
  ELFRIC_PARTIAL_SLIP = 1, /* a slip front moved into the memory */
  ELFRIC_GROSS_SLIP = 2,   /* the whole contact slid (displacement control) */
  ELFRIC_SEPARATED = 3     /* no contact: memory cleared */
} elfric_regime;

typedef enum elfric_control {
  ELFRIC_DISPLACEMENT = 0, /* inputs (zeta, xi) */
  ELFRIC_FORCE = 1         /* inputs (Fz, Fx) */
} elfric_control;

typedef struct elfric_pair elfric_pair;
typedef struct elfric_law elfric_law;
typedef struct elfric_engine elfric_engine;

/* The message of the last failed call on this thread ("" before any failure). */
ELFRIC_API const char* elfric_last_error(void);
/* The library version, "major.minor.patch". */
ELFRIC_API const char* elfric_version(void);

/* ---- contact pairs (Johnson 1985 §7.2; Dundurs 1969) ---- */
ELFRIC_API int elfric_pair_equal(double E, double nu, elfric_pair** out);
ELFRIC_API int elfric_pair_dissimilar(double E1, double nu1, double E2, double nu2, elfric_pair** out);
ELFRIC_API int elfric_pair_rigid(double E, double nu, elfric_pair** out); /* one elastic body on a rigid one */
ELFRIC_API void elfric_pair_destroy(elfric_pair* pair);                   /* NULL is a no-op */

typedef struct elfric_pair_constants {
  double effective_modulus;       /* E*: 1/E* = sum (1 - nu_i^2)/E_i */
  double effective_shear_modulus; /* G*: 1/G* = sum (2 - nu_i)/G_i */
  double compliance_ratio;        /* kappa = E* / (4 G*) */
  double dundurs_alpha;
  double dundurs_beta;            /* the reduction is exact for beta = 0 */
  double lateral_compliance;      /* chi = sum nu_i (1 + nu_i)/E_i (2D laws with a reference depth) */
} elfric_pair_constants;
ELFRIC_API int elfric_pair_get(const elfric_pair* pair, elfric_pair_constants* out);

/* ---- normal laws, from the registry (the names and parameters of `elfric --help`) ---- */
/* parameters: "key=value,key=value" as the CLI's --param (e.g. "R=0.01"); pair: the bodies
 * (NULL for the local laws winkler and brush, which bring their own stiffness). */
ELFRIC_API int elfric_law_create(const char* name, const char* parameters, const elfric_pair* pair, elfric_law** out);
ELFRIC_API void elfric_law_destroy(elfric_law* law);
ELFRIC_API const char* elfric_law_name(const elfric_law* law); /* NULL for a NULL law */
/* 1 when the load parameter is an approach zeta (displacement control possible), 0 for
 * 2D laws parametrised by the half-width, -1 for a NULL law. */
ELFRIC_API int elfric_law_has_finite_approach(const elfric_law* law);
/* lambda: the law's load parameter (zeta, or the half-width of 2D laws). */
ELFRIC_API int elfric_law_force(const elfric_law* law, double lambda, double* fz);
ELFRIC_API int elfric_law_contact_radius(const elfric_law* law, double lambda, double* a);
ELFRIC_API int elfric_law_stiffness(const elfric_law* law, double lambda, double* dfz_dlambda);
ELFRIC_API int elfric_law_pressure(const elfric_law* law, double x, double lambda, double* p);
ELFRIC_API int elfric_law_approach(const elfric_law* law, double fz, double* lambda); /* the inverse of force */
/* F(lambda1) - F(lambda0) without cancellation. */
ELFRIC_API int elfric_law_force_difference(const elfric_law* law, double lambda1, double lambda0, double* difference);

/* ---- the tangential law with memory ---- */
/* Which pair a full fixed-capacity block merges (docs/history.md, "Accuracy against speed: merging"). */
typedef enum elfric_merge_rule {
  ELFRIC_MERGE_LEAST_BOUND = 0,   /* the least bound on the change of F_x, during the step (the default) */
  ELFRIC_MERGE_FORCE_RELATIVE = 1 /* the least error relative to the force at the pair's level, when a step
                                     starts: for impacts (error small against the current f Fz) */
} elfric_merge_rule;

typedef struct elfric_engine_options {
  double merge_tolerance; /* merge bands whose weights differ by <= tol*f (0: never) */
  int track_dissipation;  /* nonzero: exact dissipation per step (about 2x a step's cost) */
  int full_stack_merge;   /* an elfric_merge_rule: ELFRIC_MERGE_LEAST_BOUND (default) or ELFRIC_MERGE_FORCE_RELATIVE */
} elfric_engine_options;
/* {0, 1, ELFRIC_MERGE_LEAST_BOUND}: fill a struct with this, then set the fields you need. */
ELFRIC_API void elfric_engine_options_default(elfric_engine_options* options);

/* f >= 0 the Coulomb coefficient, kappa > 0 the compliance ratio (elfric_pair_get's, or the
 * local law's kz/kx); options NULL for the defaults (a full_stack_merge other than the two
 * rules: ELFRIC_INVALID_ARGUMENT). The engine copies the law. */
ELFRIC_API int elfric_engine_create(const elfric_law* law, double f, double kappa, const elfric_engine_options* options,
                         elfric_engine** out);
ELFRIC_API void elfric_engine_destroy(elfric_engine* engine);

/* States are blocks of bytes owned by the caller: a small header (magic, layout version,
 * capacity, size, the engine's tag) and the engine's fixed-capacity memory. A block holds
 * no pointer: copy it, move it between MPI ranks with memcpy, write it to a restart file.
 * capacity: the number of bands kept, one of 4, 8, 16, 32, 64 (beyond it the cheapest
 * bands merge, with a rigorous error bound). The block must be 8-byte aligned.
 * elfric_state_size returns 0 (and sets the message) for any other capacity. */
ELFRIC_API size_t elfric_state_size(const elfric_engine* engine, int capacity);
/* A virgin contact (lambda = 0, xi = 0, no memory); size: the bytes available at state. */
ELFRIC_API int elfric_state_init(const elfric_engine* engine, int capacity, void* state, size_t size);
/* ELFRIC_OK when state is a valid block of this engine's configuration (same law,
 * parameters, f, kappa, options, merge rule included: a restart file written by another
 * process is accepted). */
ELFRIC_API int elfric_state_check(const elfric_engine* engine, const void* state);

typedef struct elfric_step_result {
  int regime;     /* an elfric_regime */
  double sliding; /* rigid sliding of the whole contact in the step (gross slip only) */
} elfric_step_result;

/* A straight segment to (zeta, xi): the exact end state (out may be NULL). */
ELFRIC_API int elfric_step(const elfric_engine* engine, void* state, double zeta, double xi, elfric_step_result* out);
ELFRIC_API int elfric_step_normal(const elfric_engine* engine, void* state, double zeta, elfric_step_result* out);
ELFRIC_API int elfric_step_tangential(const elfric_engine* engine, void* state, double xi, elfric_step_result* out);
/* Force control to (Fz, Fx): ELFRIC_MODEL_ERROR (state unchanged) when |Fx| >= f Fz. */
ELFRIC_API int elfric_step_force(const elfric_engine* engine, void* state, double fz, double fx, elfric_step_result* out);

typedef struct elfric_contact {
  double lambda;           /* the load parameter (zeta for 3D laws) */
  double xi;               /* rigid tangential displacement */
  double normal_force;     /* F_z */
  double tangential_force; /* F_x */
  double dissipation;      /* cumulative (when tracked) */
  double error_bound;      /* bound on |F_x - exact| from merging */
  double stick_level;      /* zeta* (lambda when fully stuck, 0 in gross slip) */
  double stick_radius;     /* c = a(zeta*) */
  double contact_radius;   /* a = a(lambda) */
  int slip_direction;      /* sign of the slip traction (0 when fully stuck) */
  int bands;               /* bands in memory */
  double dfx_dxi_forward, dfx_dxi_backward;       /* tangent stiffness, increasing/decreasing xi */
  double dfx_dzeta_loading, dfx_dzeta_unloading;  /* at fixed xi, increasing/decreasing zeta */
} elfric_contact;
ELFRIC_API int elfric_contact_get(const elfric_engine* engine, const void* state, elfric_contact* out);
/* q(x_i) and p(x_i) at n points (r for 3D laws). */
ELFRIC_API int elfric_traction(const elfric_engine* engine, const void* state, size_t n, const double* x, double* q);
ELFRIC_API int elfric_pressure(const elfric_engine* engine, const void* state, size_t n, const double* x, double* p);

/* One step of n contacts, one call per time step. Every stride is in bytes (0: packed),
 * so the inputs may be separate arrays (SoA) or fields of the host's structs (AoS).
 * control: ELFRIC_DISPLACEMENT, inputs u = zeta, v = xi; ELFRIC_FORCE, u = Fz, v = Fx.
 * fx: F_x after the step (may be NULL). All states must share one capacity. On failure
 * at contact i, contacts 0..i-1 are stepped, i.. are not, *done = i (done may be NULL)
 * and the message names i. */
ELFRIC_API int elfric_step_batch(const elfric_engine* engine, int control, size_t n, void* states, size_t state_stride,
                      const double* u, size_t u_stride, const double* v, size_t v_stride, double* fx,
                      size_t fx_stride, size_t* done);

/* ---- two tangential components: xi and F_t in R^2 (docs/c_api.md, "Two tangential components") ----
 * The same engine handle, its two-component form: for axisymmetric (3D) laws with a finite
 * approach (else ELFRIC_UNSUPPORTED, naming the law) and an engine made with merge_tolerance = 0
 * and full_stack_merge = ELFRIC_MERGE_LEAST_BOUND (the vector engine has neither: else
 * ELFRIC_UNSUPPORTED). Displacement control only.
 * Vector blocks are their own kind: a scalar block given to these functions, or a vector block
 * to the scalar ones, is ELFRIC_BAD_STATE. Same capacities (4, 8, 16, 32, 64), same alignment. */
ELFRIC_API size_t elfric_vector_state_size(const elfric_engine* engine, int capacity); /* 0 on failure */
ELFRIC_API int elfric_vector_state_init(const elfric_engine* engine, int capacity, void* state, size_t size);
ELFRIC_API int elfric_vector_state_check(const elfric_engine* engine, const void* state);

typedef struct elfric_vector_step_result {
  int regime;                  /* an elfric_regime */
  double sliding_x, sliding_y; /* rigid sliding of the whole contact in the step (gross slip only) */
} elfric_vector_step_result;

/* A straight segment to (zeta, xi_x, xi_y) (out may be NULL). Non-finite inputs: ELFRIC_INVALID_ARGUMENT. */
ELFRIC_API int elfric_vector_step(const elfric_engine* engine, void* state, double zeta, double xi_x, double xi_y,
                                  elfric_vector_step_result* out);

typedef struct elfric_vector_contact {
  double lambda;                                 /* zeta (stored negative after a separation) */
  double xi_x, xi_y;                             /* rigid tangential displacement */
  double normal_force;                           /* F_z */
  double tangential_force_x, tangential_force_y; /* F_x, F_y */
  double dissipation;                            /* cumulative (when tracked) */
  int bands;                                     /* bands in memory */
} elfric_vector_contact;
ELFRIC_API int elfric_vector_contact_get(const elfric_engine* engine, const void* state, elfric_vector_contact* out);

/* The pair spun by angle (radians, from t1 towards t2) about the normal: xi, F and the whole
 * memory turn by angle in the tangent basis. */
ELFRIC_API int elfric_vector_twist(const elfric_engine* engine, void* state, double angle);
/* The normal moved: each frame is 9 doubles, the rows t1, t2, n (row-major: t1x t1y t1z t2x ... nz),
 * orthonormal and right-handed (n = t1 x t2) to 1e-12, else ELFRIC_INVALID_ARGUMENT. The memory is
 * re-expressed in `to` by the minimal rotation taking n to n'; ELFRIC_MODEL_ERROR when n' = -n. */
ELFRIC_API int elfric_vector_tilt(const elfric_engine* engine, void* state, const double from[9], const double to[9]);

/* One displacement step of n contacts, as elfric_step_batch: strides in bytes (0: packed), fx
 * and fy (F after the step) may each be NULL, all states of one capacity; on failure at contact
 * i, contacts 0..i-1 are stepped, i.. are not, *done = i and the message starts "contact i:". */
ELFRIC_API int elfric_vector_step_batch(const elfric_engine* engine, size_t n, void* states, size_t state_stride,
                                        const double* zeta, size_t zeta_stride, const double* xi_x,
                                        size_t xi_x_stride, const double* xi_y, size_t xi_y_stride, double* fx,
                                        size_t fx_stride, double* fy, size_t fy_stride, size_t* done);

#ifdef __cplusplus
}
#endif
#endif
