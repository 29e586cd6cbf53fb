/* SPDX-License-Identifier: MIT */
/* aug C interface: the sliding-mode pitch/buoyancy controllers of the aug C++ library for C
 * autopilots (C99). Single precision, caller-owned storage: nothing here allocates, throws or
 * keeps global state. Units SI, angles in radians. Link the static library aug_c (CMake target
 * aug::c). Example: capi/README.md. */
#ifndef AUG_AUG_C_H
#define AUG_AUG_C_H

#ifdef __cplusplus
extern "C" {
#endif

/* ---- return codes --------------------------------------------------------------------------- */
/* An update returns exactly one of AUG_OK, AUG_HELD, AUG_FAULTED (or an AUG_ERR_*): whether THIS
 * sample was held, and, when it was not, whether a fault is latched. The latched flag itself is
 * always aug_*_fault() (sticky until *_reset()); after AUG_HELD it is 1. */
/* Success; update: the output was computed and no fault is latched. */
#define AUG_OK 0
/* update: this sample was refused (non-finite state or reference, dt not finite or <= 0, or a
 * non-finite internal result), whether or not a fault was already latched. The refusing
 * channel's command, or the whole output (cascade, refused inputs or pitch loops), is the last
 * accepted one (zero before the first), and the diagnostics are not updated. Latches the fault
 * flag. */
#define AUG_HELD 1
/* update: the output was computed (not held), but the fault flag is latched from an earlier
 * sample; *_reset() clears it. */
#define AUG_FAULTED 2
/* init / trim: a parameter is refused; the aug_error says which and why. */
#define AUG_ERR_PARAM (-1)
/* A required pointer argument is NULL. */
#define AUG_ERR_NULL (-2)
/* The controller storage was never initialised successfully (a failed init leaves it so). */
#define AUG_ERR_NOT_INIT (-3)

/* ---- state vector layout: x[9] = [theta, omega2, v1, v3, r_p1, r_p1_dot, m_b, x, z] -------- */
#define AUG_STATE_SIZE 9
#define AUG_THETA 0    /* pitch, nose-up positive [rad] */
#define AUG_OMEGA2 1   /* pitch rate [rad/s] */
#define AUG_V1 2       /* body-x velocity [m/s] */
#define AUG_V3 3       /* body-z velocity (down) [m/s] */
#define AUG_R_P1 4     /* moving-mass position, forward positive [m] */
#define AUG_R_P1_DOT 5 /* moving-mass speed [m/s] */
#define AUG_M_B 6      /* ballast mass [kg] */
#define AUG_X 7        /* horizontal position [m] (not used by the controllers) */
#define AUG_Z 8        /* depth, down positive [m] (not used by the controllers) */
/* u[2] = [w1 (moving-mass acceleration) [m/s^2], u_b (ballast rate) [kg/s]] */
#define AUG_INPUT_SIZE 2
#define AUG_W1 0
#define AUG_U_B 1

/* Storage sizes of the opaque controller objects [bytes]. The library checks at compile time
 * that the C++ objects fit (a static_assert names the size to raise). */
#define AUG_C_SINGLE_LOOP_SIZE 1024
#define AUG_C_CASCADE_SIZE 2048

/* Why a parameter was refused. Strings are static; never free them. */
typedef struct {
  const char* field;  /* parameter, e.g. "pitch.k1", "inner.k2", "c1", "r_p3", "xi_d" */
  const char* reason; /* what is wrong with it */
  double value;       /* the refused value */
  int has_limit;      /* non-zero when `limit` carries a bound */
  double limit;       /* e.g. the shallowest feasible glide angle [rad] */
} aug_error;

typedef enum {
  AUG_ALGORITHM_STW = 0,        /* classic super-twisting: k1, k2 */
  AUG_ALGORITHM_GENERALIZED = 1 /* generalised super-twisting (the paper's "VGSTW"): k1, k2, k3 */
} aug_algorithm;

typedef enum {
  AUG_DISCRETISATION_EXPLICIT = 0, /* explicit Euler for the super-twisting integral */
  AUG_DISCRETISATION_IMPLICIT = 1  /* implicit (Brogliato, Polyakov & Efimov 2020) */
} aug_discretisation;

typedef enum {
  AUG_INPUT_GAIN_UNNORMALISED = 0, /* pitch: u1_dis = -v (the paper's Table 3) */
  AUG_INPUT_GAIN_NORMALISED = 1    /* pitch: u1_dis = -v / g1 */
} aug_input_gain;

typedef enum {
  AUG_SCENARIO_NOMINAL = 0,
  AUG_SCENARIO_DISTURBANCE = 1,
  AUG_SCENARIO_PARAMETER_VARIATION = 2
} aug_scenario;

/* Gains of one super-twisting loop: v = -k1 phi1(s) + z, z_dot = -k2 phi2(s). */
typedef struct {
  float k1;    /* > 0 */
  float k2;    /* > 0 */
  float k3;    /* >= 0, generalised algorithm only (ignored by stw) */
  float z_max; /* bound on |z| (> 0; INFINITY for none) */
} aug_loop_gains;

/* The controller's own model of the glider (Graver's sample glider by default). */
typedef struct {
  float m_h, m_p, m_df, m_f1, m_f3, J2, r_p3, g;
  float K_L0, K_L, K_D0, K_D, K_M0, K_M, K_q1, K_q2;
} aug_glider_params;

/* The paper's structure: pitch loop commanding w1 directly, buoyancy loop commanding u_b. */
typedef struct {
  aug_algorithm algorithm;
  aug_discretisation discretisation;
  aug_input_gain input_gain;
  float c1;                /* pitch sliding-surface slope [1/s], > 0 */
  aug_loop_gains pitch;    /* output in m/s^2 (unnormalised) */
  aug_loop_gains buoyancy; /* output in kg/s */
  float w1_max;            /* |w1| limit [m/s^2] (INFINITY for none) */
  float u_b_max;           /* |u_b| limit [kg/s] (INFINITY for none) */
  float m_b_min, m_b_max;  /* ballast tank capacity [kg] (-INFINITY, INFINITY for none) */
  aug_glider_params nominal;
} aug_single_loop_params;

/* The cascade (docs/cascade.md): outer pitch loop commanding the mass position, command filter,
 * inner mass-position loop commanding w1, buoyancy loop commanding u_b. */
typedef struct {
  aug_algorithm algorithm;
  aug_discretisation discretisation;
  float c1;             /* outer sliding-surface slope [1/s], > 0 */
  float c_r;            /* inner sliding-surface slope [1/s], > 0 */
  float filter_omega;   /* command-filter natural frequency [rad/s] */
  float filter_zeta;    /* command-filter damping ratio */
  float r_p1_max;       /* |mass position command| limit [m], finite */
  float rate_max;       /* mass speed bound of the filtered reference [m/s] (INFINITY for none) */
  float w1_max;         /* |w1| limit [m/s^2] */
  aug_loop_gains outer; /* output in rad/s^2 */
  aug_loop_gains inner; /* output in m/s^2 */
  aug_loop_gains buoyancy; /* output in kg/s */
  float u_b_max;           /* |u_b| limit [kg/s] */
  float m_b_min, m_b_max;  /* ballast tank capacity [kg] */
  aug_glider_params nominal;
} aug_cascade_params;

/* References of both channels: theta_d and its derivatives, m_b_d and its rate. */
typedef struct {
  float theta_d, theta_d_dot, theta_d_ddot; /* [rad, rad/s, rad/s^2] */
  float m_b_d, m_b_d_dot;                   /* [kg, kg/s] */
} aug_reference;

/* What the last accepted (not held) sample computed, for telemetry. */
typedef struct {
  float s1, s2; /* pitch and buoyancy sliding variables [rad/s, kg] */
  float z1, z2; /* pitch (outer) and buoyancy super-twisting integrals used by that output */
  float r_c;    /* cascade: moving-mass position command [m] (0 for the single loop) */
  float r_ref;  /* cascade: filtered mass-position reference [m] (0 for the single loop) */
} aug_diagnostics;

/* Opaque controller objects: declare them anywhere (static, stack, inside your own structs),
 * then *_init. Trivially destructible: no cleanup call exists or is needed. */
typedef struct {
  union {
    double align_d;
    long long align_ll;
    void* align_p;
    unsigned char bytes[AUG_C_SINGLE_LOOP_SIZE];
  } opaque;
} aug_single_loop;

typedef struct {
  union {
    double align_d;
    long long align_ll;
    void* align_p;
    unsigned char bytes[AUG_C_CASCADE_SIZE];
  } opaque;
} aug_cascade;

/* ---- defaults -------------------------------------------------------------------------------- */
/* Graver's sample glider (the library's GliderParameters defaults). */
void aug_graver_params(aug_glider_params* out);
/* The paper's Table 3 for `scenario`: generalised = (c1, gamma_i1..3); stw = k1 = gamma_i1,
 * k2 = gamma_i2 / 2. Explicit, unnormalised, no limits (as the paper designed it), Graver model. */
void aug_table3_single_loop(aug_scenario scenario, aug_algorithm algorithm,
                            aug_single_loop_params* out);
/* The cascade gains and actuator limits of data/scenarios/nominal.toml (r_p1_max = 0.09 m, i.e.
 * 90 % of the 0.1 m rail; 0.05 m/s; 4 m/s^2; 0.025 kg/s; tank 0..2 kg), Graver model. */
void aug_cascade_defaults(aug_algorithm algorithm, aug_cascade_params* out);

/* ---- the paper's single-loop structure ------------------------------------------------------ */
/* 0, or AUG_ERR_PARAM with *err filled (err may be NULL), or AUG_ERR_NULL. */
int aug_single_loop_init(aug_single_loop* c, const aug_single_loop_params* p, aug_error* err);
/* One control sample: u_out = [w1, u_b] for state x and reference ref, advancing the integrals by
 * dt [s]. Returns AUG_OK, AUG_HELD, AUG_FAULTED, AUG_ERR_NULL or AUG_ERR_NOT_INIT. */
int aug_single_loop_update(aug_single_loop* c, const float x[AUG_STATE_SIZE],
                           const aug_reference* ref, float dt, float u_out[AUG_INPUT_SIZE]);
/* The latched fault flag: 1 when a sample was refused (AUG_HELD) since init / the last reset,
 * else 0 (also 0 for NULL). */
int aug_single_loop_fault(const aug_single_loop* c);
/* Integrals, held outputs and the fault flag back to zero; the parameters are kept. */
void aug_single_loop_reset(aug_single_loop* c);
/* 0, AUG_ERR_NULL or AUG_ERR_NOT_INIT. */
int aug_single_loop_diagnostics(const aug_single_loop* c, aug_diagnostics* out);

/* ---- the cascade ----------------------------------------------------------------------------- */
int aug_cascade_init(aug_cascade* c, const aug_cascade_params* p, aug_error* err);
/* As aug_single_loop_update. The command filter starts at the measured x[AUG_R_P1] on the first
 * accepted sample (and after a reset). */
int aug_cascade_update(aug_cascade* c, const float x[AUG_STATE_SIZE], const aug_reference* ref,
                       float dt, float u_out[AUG_INPUT_SIZE]);
int aug_cascade_fault(const aug_cascade* c);
void aug_cascade_reset(aug_cascade* c);
int aug_cascade_diagnostics(const aug_cascade* c, aug_diagnostics* out);

/* ---- steady glide ---------------------------------------------------------------------------- */
/* Trim state of Graver's glider for glide-path angle xi [rad] (< 0 dives) and speed V [m/s]:
 * x_out = [theta, 0, v1, v3, r_p1, 0, m_b, 0, 0]. 0, or AUG_ERR_PARAM with *err filled (e.g.
 * field "xi_d", has_limit, limit = the shallowest feasible angle), or AUG_ERR_NULL. */
int aug_trim_f(float xi, float V, float x_out[AUG_STATE_SIZE], aug_error* err);
/* The same for another glider (p NULL: Graver's). */
int aug_trim_params_f(const aug_glider_params* p, float xi, float V, float x_out[AUG_STATE_SIZE],
                      aug_error* err);

#ifdef __cplusplus
}
#endif

#endif /* AUG_AUG_C_H */
