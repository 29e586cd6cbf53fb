// SPDX-License-Identifier: MIT
/* A C99 autopilot's view of the aug C interface: trim, init errors, the first commands from a
 * pitch below the reference, held outputs on a NaN state and a bad dt, fault latch and reset.
 * Exit 0 when every check passes; each failure is printed. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "aug/aug_c.h"

static int failures = 0;

#define CHECK(cond)                                                            \
  do {                                                                         \
    if (!(cond)) {                                                             \
      fprintf(stderr, "%s:%d: CHECK(%s) failed\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                              \
    }                                                                          \
  } while (0)

static const double kDeg = 3.14159265358979323846 / 180.0;

static int finite2(const float u[2]) {
  return isfinite(u[0]) && isfinite(u[1]);
}

/* Both trims of the paper's manoeuvre: start in the -25 deg dive, references of the +25 deg climb.
 */
static void manoeuvre(float x0[AUG_STATE_SIZE], aug_reference* ref) {
  float xr[AUG_STATE_SIZE];
  aug_error err;
  CHECK(aug_trim_f((float)(-25.0 * kDeg), 0.3f, x0, &err) == AUG_OK);
  CHECK(aug_trim_f((float)(25.0 * kDeg), 0.3f, xr, &err) == AUG_OK);
  memset(ref, 0, sizeof *ref);
  ref->theta_d = xr[AUG_THETA];
  ref->m_b_d = xr[AUG_M_B];
}

static void test_trim(void) {
  float x[AUG_STATE_SIZE];
  aug_error err;
  int i;
  CHECK(aug_trim_f((float)(-25.0 * kDeg), 0.3f, x, &err) == AUG_OK);
  /* README: theta = -0.40103, r_p1 = 0.01983, m_b = 1.04734 */
  CHECK(fabs(x[AUG_THETA] - (-0.40103)) < 1e-4);
  CHECK(fabs(x[AUG_R_P1] - 0.01983) < 1e-4);
  CHECK(fabs(x[AUG_M_B] - 1.04734) < 1e-4);
  CHECK(x[AUG_OMEGA2] == 0.0f && x[AUG_R_P1_DOT] == 0.0f);
  for (i = 0; i < AUG_STATE_SIZE; ++i)
    CHECK(isfinite(x[i]));

  memset(&err, 0, sizeof err);
  CHECK(aug_trim_f((float)(-5.0 * kDeg), 0.3f, x, &err) == AUG_ERR_PARAM);
  CHECK(strcmp(err.field, "xi_d") == 0);
  CHECK(err.has_limit);
  CHECK(fabs(err.limit / kDeg - (-6.31484)) < 1e-3);
  CHECK(aug_trim_f(0.3f, -1.0f, x, &err) == AUG_ERR_PARAM && strcmp(err.field, "V_d") == 0);
  CHECK(aug_trim_f(0.3f, 0.3f, NULL, &err) == AUG_ERR_NULL);
  CHECK(aug_trim_f((float)(-5.0 * kDeg), 0.3f, x, NULL) == AUG_ERR_PARAM); /* err optional */
}

static void test_init_errors(void) {
  aug_single_loop c;
  aug_cascade k;
  aug_single_loop_params p;
  aug_cascade_params q;
  aug_error err;
  aug_reference ref;
  float x[AUG_STATE_SIZE], u[2];

  CHECK(sizeof(aug_single_loop) == AUG_C_SINGLE_LOOP_SIZE);
  CHECK(sizeof(aug_cascade) == AUG_C_CASCADE_SIZE);
  manoeuvre(x, &ref);

  /* Never initialised (zeroed storage): refused, not undefined. */
  memset(&c, 0, sizeof c);
  memset(&k, 0, sizeof k);
  CHECK(aug_single_loop_update(&c, x, &ref, 0.001f, u) == AUG_ERR_NOT_INIT);
  CHECK(aug_cascade_update(&k, x, &ref, 0.001f, u) == AUG_ERR_NOT_INIT);
  CHECK(aug_single_loop_fault(&c) == 0);

  aug_table3_single_loop(AUG_SCENARIO_NOMINAL, AUG_ALGORITHM_GENERALIZED, &p);
  p.pitch.k1 = -1.0f;
  memset(&err, 0, sizeof err);
  CHECK(aug_single_loop_init(&c, &p, &err) == AUG_ERR_PARAM);
  CHECK(strcmp(err.field, "pitch.k1") == 0);
  CHECK(err.value == -1.0);
  CHECK(err.reason != NULL && err.reason[0] != '\0');
  CHECK(aug_single_loop_update(&c, x, &ref, 0.001f, u) == AUG_ERR_NOT_INIT);

  aug_table3_single_loop(AUG_SCENARIO_NOMINAL, AUG_ALGORITHM_STW, &p);
  p.buoyancy.k2 = 0.0f;
  CHECK(aug_single_loop_init(&c, &p, &err) == AUG_ERR_PARAM);
  CHECK(strcmp(err.field, "buoyancy.k2") == 0);

  aug_table3_single_loop(AUG_SCENARIO_NOMINAL, AUG_ALGORITHM_STW, &p);
  p.nominal.r_p3 = 0.0f;
  CHECK(aug_single_loop_init(&c, &p, &err) == AUG_ERR_PARAM);
  CHECK(strcmp(err.field, "r_p3") == 0);

  aug_table3_single_loop(AUG_SCENARIO_NOMINAL, AUG_ALGORITHM_STW, &p);
  p.c1 = NAN;
  CHECK(aug_single_loop_init(&c, &p, &err) == AUG_ERR_PARAM);
  CHECK(strcmp(err.field, "c1") == 0);

  aug_table3_single_loop(AUG_SCENARIO_NOMINAL, AUG_ALGORITHM_STW, &p);
  p.algorithm = (aug_algorithm)7;
  CHECK(aug_single_loop_init(&c, &p, &err) == AUG_ERR_PARAM);
  CHECK(strcmp(err.field, "algorithm") == 0);
  CHECK(aug_single_loop_init(NULL, &p, &err) == AUG_ERR_NULL);
  CHECK(aug_single_loop_init(&c, NULL, &err) == AUG_ERR_NULL);

  aug_cascade_defaults(AUG_ALGORITHM_GENERALIZED, &q);
  q.inner.k3 = -0.5f;
  CHECK(aug_cascade_init(&k, &q, &err) == AUG_ERR_PARAM);
  CHECK(strcmp(err.field, "inner.k3") == 0);
  aug_cascade_defaults(AUG_ALGORITHM_STW, &q);
  q.c_r = -10.0f;
  CHECK(aug_cascade_init(&k, &q, &err) == AUG_ERR_PARAM);
  CHECK(strcmp(err.field, "c_r") == 0 && err.value == -10.0);
  aug_cascade_defaults(AUG_ALGORITHM_STW, &q);
  q.filter_omega = 0.0f;
  CHECK(aug_cascade_init(&k, &q, &err) == AUG_ERR_PARAM);
  CHECK(strcmp(err.field, "filter_omega") == 0);
  aug_cascade_defaults(AUG_ALGORITHM_STW, &q);
  q.outer.z_max = 0.0f;
  CHECK(aug_cascade_init(&k, &q, &err) == AUG_ERR_PARAM);
  CHECK(strcmp(err.field, "outer.z_max") == 0);
  /* err may be NULL */
  CHECK(aug_cascade_init(&k, &q, NULL) == AUG_ERR_PARAM);
}

/* One structure through the same checks: run, NaN, bad dt, latch, reset. */
typedef struct {
  const char* name;
  int (*update)(void*, const float*, const aug_reference*, float, float*);
  int (*fault)(const void*);
  void (*reset)(void*);
  int (*diagnostics)(const void*, aug_diagnostics*);
  void* obj;
} controller;

static int sl_update(void* c, const float* x, const aug_reference* r, float dt, float* u) {
  return aug_single_loop_update((aug_single_loop*)c, x, r, dt, u);
}
static int sl_fault(const void* c) {
  return aug_single_loop_fault((const aug_single_loop*)c);
}
static void sl_reset(void* c) {
  aug_single_loop_reset((aug_single_loop*)c);
}
static int sl_diag(const void* c, aug_diagnostics* d) {
  return aug_single_loop_diagnostics((const aug_single_loop*)c, d);
}
static int ca_update(void* c, const float* x, const aug_reference* r, float dt, float* u) {
  return aug_cascade_update((aug_cascade*)c, x, r, dt, u);
}
static int ca_fault(const void* c) {
  return aug_cascade_fault((const aug_cascade*)c);
}
static void ca_reset(void* c) {
  aug_cascade_reset((aug_cascade*)c);
}
static int ca_diag(const void* c, aug_diagnostics* d) {
  return aug_cascade_diagnostics((const aug_cascade*)c, d);
}

static void exercise(const controller* c) {
  float x[AUG_STATE_SIZE], bad[AUG_STATE_SIZE], u[2], held[2];
  aug_reference ref;
  aug_diagnostics d;
  int k, ok = 1;
  const float dt = 0.001f;

  fprintf(stderr, "%s\n", c->name);
  manoeuvre(x, &ref);
  /* Pitch below the reference, ballast heavier than the reference: the first command moves the
   * mass aft (w1 < 0, nose up) and pumps ballast out (u_b < 0). */
  CHECK(c->update(c->obj, x, &ref, dt, u) == AUG_OK);
  CHECK(finite2(u));
  CHECK(u[AUG_W1] < 0.0f);
  CHECK(u[AUG_U_B] < 0.0f);
  CHECK(c->diagnostics(c->obj, &d) == AUG_OK);
  CHECK(d.s1 < 0.0f && d.s2 > 0.0f);
  /* 2000 samples at the (frozen) start state: finite commands, no fault. */
  for (k = 0; k < 2000; ++k)
    ok = ok && c->update(c->obj, x, &ref, dt, u) == AUG_OK && finite2(u);
  CHECK(ok);
  CHECK(c->fault(c->obj) == 0);

  /* A NaN pitch: the sample is refused, the last output held, the fault latched. */
  held[0] = u[0];
  held[1] = u[1];
  memcpy(bad, x, sizeof bad);
  bad[AUG_THETA] = NAN;
  CHECK(c->update(c->obj, bad, &ref, dt, u) == AUG_HELD);
  CHECK(u[AUG_W1] == held[AUG_W1]);
  CHECK(c->fault(c->obj) == 1);
  /* A valid sample runs again but reports the latched fault. */
  CHECK(c->update(c->obj, x, &ref, dt, u) == AUG_FAULTED);
  CHECK(finite2(u));
  /* dt <= 0 or an infinite reference is refused too. */
  held[0] = u[0];
  held[1] = u[1];
  CHECK(c->update(c->obj, x, &ref, 0.0f, u) == AUG_HELD);
  CHECK(u[0] == held[0] && u[1] == held[1]);
  ref.m_b_d = INFINITY;
  CHECK(c->update(c->obj, x, &ref, dt, u) == AUG_HELD);
  CHECK(u[AUG_U_B] == held[AUG_U_B]);
  ref.m_b_d = 1.0f;
  /* Reset clears the latch; the next sample is clean again. */
  c->reset(c->obj);
  CHECK(c->fault(c->obj) == 0);
  CHECK(c->update(c->obj, x, &ref, dt, u) == AUG_OK);
  CHECK(finite2(u));
  CHECK(c->update(NULL, x, &ref, dt, u) == AUG_ERR_NULL);
  CHECK(c->update(c->obj, NULL, &ref, dt, u) == AUG_ERR_NULL);
  CHECK(c->update(c->obj, x, NULL, dt, u) == AUG_ERR_NULL);
  CHECK(c->update(c->obj, x, &ref, dt, NULL) == AUG_ERR_NULL);
}

int main(void) {
  static aug_single_loop single; /* caller-owned storage, no heap */
  static aug_cascade cascade;
  aug_single_loop_params p;
  aug_cascade_params q;
  aug_error err;
  int alg;

  test_trim();
  test_init_errors();
  for (alg = AUG_ALGORITHM_STW; alg <= AUG_ALGORITHM_GENERALIZED; ++alg) {
    controller c;
    aug_table3_single_loop(AUG_SCENARIO_NOMINAL, (aug_algorithm)alg, &p);
    CHECK(aug_single_loop_init(&single, &p, &err) == AUG_OK);
    c.name = alg == AUG_ALGORITHM_STW ? "single loop, stw" : "single loop, generalized";
    c.update = sl_update;
    c.fault = sl_fault;
    c.reset = sl_reset;
    c.diagnostics = sl_diag;
    c.obj = &single;
    exercise(&c);

    aug_cascade_defaults((aug_algorithm)alg, &q);
    CHECK(aug_cascade_init(&cascade, &q, &err) == AUG_OK);
    c.name = alg == AUG_ALGORITHM_STW ? "cascade, stw" : "cascade, generalized";
    c.update = ca_update;
    c.fault = ca_fault;
    c.reset = ca_reset;
    c.diagnostics = ca_diag;
    c.obj = &cascade;
    exercise(&c);
  }
  if (failures)
    fprintf(stderr, "%d check(s) failed\n", failures);
  else
    printf("aug C API: all checks passed\n");
  return failures ? 1 : 0;
}
