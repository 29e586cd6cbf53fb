// SPDX-License-Identifier: MIT
// The C interface (include/aug/aug_c.h): thin wrappers that placement-new the float C++
// controllers into caller-owned storage. Nothing allocates and nothing throws: every C++ call
// used here is noexcept.

#include "aug/aug_c.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <new>
#include <type_traits>

#include "aug/control/cascade_controller.hpp"
#include "aug/control/cascade_presets.hpp"
#include "aug/control/paper_gains.hpp"
#include "aug/control/single_loop_controller.hpp"
#include "aug/model/parameters.hpp"
#include "aug/model/trim.hpp"

namespace {

using aug::control::Algorithm;
using aug::control::AlgorithmParams;
using aug::control::CascadeController;
using aug::control::ControlSample;
using aug::control::Discretisation;
using aug::control::GliderReference;
using aug::control::SingleLoopController;
using F = float;

constexpr std::uint32_t kSingleLoopTag = 0x61756731u;  // "aug1"
constexpr std::uint32_t kCascadeTag = 0x61756732u;     // "aug2"
constexpr F kInf = std::numeric_limits<F>::infinity();

template <class Controller>
struct Box {
  Controller controller{};  ///< its fault() is the latched flag (sticky until reset)
  ControlSample<F> last{};  ///< the last accepted sample (diagnostics)
  F r_c = F(0), r_ref = F(0);
};

using SingleLoopBox = Box<SingleLoopController<F>>;
using CascadeBox = Box<CascadeController<F>>;

static_assert(std::is_trivially_destructible<SingleLoopBox>::value &&
                  std::is_trivially_destructible<CascadeBox>::value,
              "the C storage is never destroyed: the controllers must be trivially destructible");
// Storage layout: a 4-byte tag (read and written with memcpy, so reading never-initialised
// storage is well defined), then the C++ object at offset kOffset.
constexpr std::size_t kOffset = 8;
static_assert(alignof(aug_single_loop) >= kOffset && alignof(aug_cascade) >= kOffset,
              "the opaque unions must be 8-byte aligned");
static_assert(kOffset % alignof(SingleLoopBox) == 0 && kOffset % alignof(CascadeBox) == 0,
              "the C++ objects need more alignment than the opaque storage gives");
static_assert(kOffset + sizeof(SingleLoopBox) <= sizeof(aug_single_loop),
              "raise AUG_C_SINGLE_LOOP_SIZE in aug_c.h");
static_assert(kOffset + sizeof(CascadeBox) <= sizeof(aug_cascade),
              "raise AUG_C_CASCADE_SIZE in aug_c.h");

void copy_error(const aug::Error& e, aug_error* out) noexcept {
  if (!out) return;
  out->field = e.field ? e.field : "";
  out->reason = e.reason ? e.reason : "";
  out->value = e.value;
  out->has_limit = e.has_limit ? 1 : 0;
  out->limit = e.limit;
}

/// The value of a C enum as int, without loading it as the C++ enum type: C code may store any
/// int in it, and a C++ load of a value outside the enumerators' range is undefined.
template <class E>
int raw(const E& e) noexcept {
  static_assert(std::is_enum<E>::value && sizeof(E) == sizeof(int), "C enums are int-sized");
  int v;
  std::memcpy(&v, &e, sizeof v);
  return v;
}

int refuse(const char* field, const char* reason, double value, aug_error* err) noexcept {
  copy_error(aug::Error{field, reason, value}, err);
  return AUG_ERR_PARAM;
}

aug::GliderParameters<F> to_cpp(const aug_glider_params& p) noexcept {
  aug::GliderParameters<F> g;
  g.m_h = p.m_h;
  g.m_p = p.m_p;
  g.m_df = p.m_df;
  g.m_f1 = p.m_f1;
  g.m_f3 = p.m_f3;
  g.J2 = p.J2;
  g.r_p3 = p.r_p3;
  g.g = p.g;
  g.hydro.K_L0 = p.K_L0;
  g.hydro.K_L = p.K_L;
  g.hydro.K_D0 = p.K_D0;
  g.hydro.K_D = p.K_D;
  g.hydro.K_M0 = p.K_M0;
  g.hydro.K_M = p.K_M;
  g.hydro.K_q1 = p.K_q1;
  g.hydro.K_q2 = p.K_q2;
  return g;
}

bool known_algorithm(int a) noexcept {
  return a == AUG_ALGORITHM_STW || a == AUG_ALGORITHM_GENERALIZED;
}
bool known_discretisation(int d) noexcept {
  return d == AUG_DISCRETISATION_EXPLICIT || d == AUG_DISCRETISATION_IMPLICIT;
}

AlgorithmParams<F> to_cpp(int kind, int disc, const aug_loop_gains& g) noexcept {
  AlgorithmParams<F> a;
  const Discretisation d = disc == AUG_DISCRETISATION_IMPLICIT ? Discretisation::implicit
                                                               : Discretisation::explicit_euler;
  if (kind == AUG_ALGORITHM_GENERALIZED) {
    a.kind = Algorithm::generalized;
    a.generalized.k1 = g.k1;
    a.generalized.k2 = g.k2;
    a.generalized.k3 = g.k3;
    a.generalized.limits.z_max = g.z_max;
    a.generalized.discretisation = d;
  } else {
    a.kind = Algorithm::stw;
    a.stw.k1 = g.k1;
    a.stw.k2 = g.k2;
    a.stw.limits.z_max = g.z_max;
    a.stw.discretisation = d;
  }
  return a;
}

/// Field names of one loop's gains, so that an error says which loop ("pitch.k1", not "k1").
struct LoopNames {
  const char* k1;
  const char* k2;
  const char* k3;
  const char* z_max;
};
constexpr LoopNames kPitchNames{"pitch.k1", "pitch.k2", "pitch.k3", "pitch.z_max"};
constexpr LoopNames kBuoyancyNames{"buoyancy.k1", "buoyancy.k2", "buoyancy.k3", "buoyancy.z_max"};
constexpr LoopNames kOuterNames{"outer.k1", "outer.k2", "outer.k3", "outer.z_max"};
constexpr LoopNames kInnerNames{"inner.k1", "inner.k2", "inner.k3", "inner.z_max"};

bool same(const char* a, const char* b) noexcept {
  return a && std::strcmp(a, b) == 0;
}

/// Validates one loop's algorithm; on error fills *err with the loop-qualified field name.
bool check_loop(const AlgorithmParams<F>& a, const LoopNames& n, aug_error* err) noexcept {
  const aug::Status st = a.validate();
  if (st) return true;
  aug::Error e = st.error();
  e.field = same(e.field, "k1")      ? n.k1
            : same(e.field, "k2")    ? n.k2
            : same(e.field, "k3")    ? n.k3
            : same(e.field, "z_max") ? n.z_max
                                     : e.field;
  copy_error(e, err);
  return false;
}

aug_loop_gains loop(F k1, F k2, F k3) noexcept {
  return aug_loop_gains{k1, k2, k3, kInf};
}

GliderReference<F> to_cpp(const aug_reference& r) noexcept {
  GliderReference<F> g;
  g.pitch.theta_d = r.theta_d;
  g.pitch.theta_d_dot = r.theta_d_dot;
  g.pitch.theta_d_ddot = r.theta_d_ddot;
  g.buoyancy.m_b_d = r.m_b_d;
  g.buoyancy.m_b_d_dot = r.m_b_d_dot;
  return g;
}

aug::GliderState<F> to_state(const float* x) noexcept {
  aug::GliderState<F> s;
  for (int i = 0; i < aug::state::size; ++i)
    s[i] = x[i];
  return s;
}

void set_tag(unsigned char* bytes, std::uint32_t tag) noexcept {
  std::memcpy(bytes, &tag, sizeof tag);
}
std::uint32_t tag_of(const unsigned char* bytes) noexcept {
  std::uint32_t tag;
  std::memcpy(&tag, bytes, sizeof tag);
  return tag;
}

/// A fresh object in the storage (trivially destructible: the old one needs no destruction).
template <class B>
B* construct(unsigned char* bytes, std::uint32_t tag) noexcept {
  B* b = ::new (static_cast<void*>(bytes + kOffset)) B{};
  set_tag(bytes, tag);
  return b;
}
/// The object in the storage, or nullptr when it was never initialised with this tag.
template <class B>
B* box(unsigned char* bytes, std::uint32_t tag) noexcept {
  return tag_of(bytes) == tag ? std::launder(reinterpret_cast<B*>(bytes + kOffset)) : nullptr;
}
template <class B>
const B* box(const unsigned char* bytes, std::uint32_t tag) noexcept {
  return tag_of(bytes) == tag ? std::launder(reinterpret_cast<const B*>(bytes + kOffset)) : nullptr;
}

void fill_diagnostics(const ControlSample<F>& s, F r_c, F r_ref, aug_diagnostics* out) noexcept {
  out->s1 = s.s1;
  out->s2 = s.s2;
  out->z1 = s.z1;
  out->z2 = s.z2;
  out->r_c = r_c;
  out->r_ref = r_ref;
}

void write_u(const ControlSample<F>& s, float* u_out) noexcept {
  u_out[AUG_W1] = s.u[aug::input::w1];
  u_out[AUG_U_B] = s.u[aug::input::u_b];
}

/// The return code of an update: held (this sample), else computed with or without a fault.
int status_of(const ControlSample<F>& s) noexcept {
  return s.held ? AUG_HELD : s.fault ? AUG_FAULTED : AUG_OK;
}

// The loop gains of an algorithm preset (stw: k3 = 0).
aug_loop_gains gains_of(const aug::control::AlgorithmParams<float>& a) {
  return a.kind == aug::control::Algorithm::stw
             ? loop(a.stw.k1, a.stw.k2, F(0))
             : loop(a.generalized.k1, a.generalized.k2, a.generalized.k3);
}

}  // namespace

extern "C" {

void aug_graver_params(aug_glider_params* out) {
  if (!out) return;
  const aug::GliderParameters<F> g;
  *out = aug_glider_params{g.m_h,        g.m_p,       g.m_df,       g.m_f1,
                           g.m_f3,       g.J2,        g.r_p3,       g.g,
                           g.hydro.K_L0, g.hydro.K_L, g.hydro.K_D0, g.hydro.K_D,
                           g.hydro.K_M0, g.hydro.K_M, g.hydro.K_q1, g.hydro.K_q2};
}

void aug_table3_single_loop(aug_scenario scenario, aug_algorithm algorithm,
                            aug_single_loop_params* out) {
  if (!out) return;
  using aug::control::PaperScenario;
  const int sc = raw(scenario);
  const PaperScenario s = sc == AUG_SCENARIO_DISTURBANCE ? PaperScenario::disturbance
                          : sc == AUG_SCENARIO_PARAMETER_VARIATION
                              ? PaperScenario::parameter_variation
                              : PaperScenario::nominal;
  const auto t = aug::control::table3<F>(s);
  aug_single_loop_params p{};
  p.algorithm = raw(algorithm) == AUG_ALGORITHM_STW ? AUG_ALGORITHM_STW : AUG_ALGORITHM_GENERALIZED;
  p.discretisation = AUG_DISCRETISATION_EXPLICIT;
  p.input_gain = AUG_INPUT_GAIN_UNNORMALISED;
  p.c1 = t.c1;
  if (p.algorithm == AUG_ALGORITHM_STW) {
    // The library's rule (paper_gains.hpp, stw_gains): k1 = gamma_i1, k2 = gamma_i2 / 2.
    const auto pitch = aug::control::stw_gains(t.gamma11, t.gamma12).stw;
    const auto buoy = aug::control::stw_gains(t.gamma21, t.gamma22).stw;
    p.pitch = loop(pitch.k1, pitch.k2, F(0));
    p.buoyancy = loop(buoy.k1, buoy.k2, F(0));
  } else {
    p.pitch = loop(t.gamma11, t.gamma12, t.gamma13);
    p.buoyancy = loop(t.gamma21, t.gamma22, t.gamma23);
  }
  p.w1_max = kInf;
  p.u_b_max = kInf;
  p.m_b_min = -kInf;
  p.m_b_max = kInf;
  aug_graver_params(&p.nominal);
  *out = p;
}

void aug_cascade_defaults(aug_algorithm algorithm, aug_cascade_params* out) {
  if (!out) return;
  aug_cascade_params p{};
  p.algorithm = raw(algorithm) == AUG_ALGORITHM_STW ? AUG_ALGORITHM_STW : AUG_ALGORITHM_GENERALIZED;
  // The C++ preset (cascade_presets.hpp, designed_cascade), field by field.
  const auto d = aug::control::designed_cascade<float>(p.algorithm == AUG_ALGORITHM_STW
                                                           ? aug::control::Algorithm::stw
                                                           : aug::control::Algorithm::generalized);
  p.discretisation = AUG_DISCRETISATION_EXPLICIT;
  p.c1 = d.c1;
  p.c_r = d.c_r;
  p.filter_omega = d.filter.omega_f;
  p.filter_zeta = d.filter.zeta;
  p.r_p1_max = d.r_p1_max;
  p.rate_max = d.filter.rate_max;
  p.w1_max = d.w1_max;
  p.outer = gains_of(d.outer);
  p.inner = gains_of(d.inner);
  p.buoyancy = gains_of(d.buoyancy.algorithm);
  p.u_b_max = d.buoyancy.u_b_max;
  p.m_b_min = d.buoyancy.m_b_min;
  p.m_b_max = d.buoyancy.m_b_max;
  aug_graver_params(&p.nominal);
  *out = p;
}

int aug_single_loop_init(aug_single_loop* c, const aug_single_loop_params* p, aug_error* err) {
  if (!c || !p) return AUG_ERR_NULL;
  set_tag(c->opaque.bytes, 0);  // refused parameters leave the object uninitialised
  const int alg = raw(p->algorithm), disc = raw(p->discretisation);
  if (!known_algorithm(alg))
    return refuse("algorithm", "must be AUG_ALGORITHM_STW or AUG_ALGORITHM_GENERALIZED", alg, err);
  if (!known_discretisation(disc))
    return refuse("discretisation", "must be explicit or implicit", disc, err);
  const int gain = raw(p->input_gain);
  if (gain != AUG_INPUT_GAIN_UNNORMALISED && gain != AUG_INPUT_GAIN_NORMALISED)
    return refuse("input_gain", "must be unnormalised or normalised", gain, err);
  SingleLoopController<F>::Params q;
  q.pitch.c1 = p->c1;
  q.pitch.algorithm = to_cpp(alg, disc, p->pitch);
  q.pitch.input_gain = gain == AUG_INPUT_GAIN_NORMALISED ? aug::control::InputGain::normalised
                                                         : aug::control::InputGain::unnormalised;
  q.pitch.w1_max = p->w1_max;
  q.pitch.nominal = to_cpp(p->nominal);
  q.buoyancy.algorithm = to_cpp(alg, disc, p->buoyancy);
  q.buoyancy.u_b_max = p->u_b_max;
  q.buoyancy.m_b_min = p->m_b_min;
  q.buoyancy.m_b_max = p->m_b_max;
  if (!check_loop(q.pitch.algorithm, kPitchNames, err) ||
      !check_loop(q.buoyancy.algorithm, kBuoyancyNames, err))
    return AUG_ERR_PARAM;
  // In place (init, not create): no Result<> copy of the controller on the caller's stack.
  const aug::Status st =
      construct<SingleLoopBox>(c->opaque.bytes, kSingleLoopTag)->controller.init(q);
  if (!st) {
    set_tag(c->opaque.bytes, 0);  // refused parameters leave the object uninitialised
    copy_error(st.error(), err);
    return AUG_ERR_PARAM;
  }
  return AUG_OK;
}

int aug_single_loop_update(aug_single_loop* c, const float x[AUG_STATE_SIZE],
                           const aug_reference* ref, float dt, float u_out[AUG_INPUT_SIZE]) {
  if (!c || !x || !ref || !u_out) return AUG_ERR_NULL;
  SingleLoopBox* b = box<SingleLoopBox>(c->opaque.bytes, kSingleLoopTag);
  if (!b) return AUG_ERR_NOT_INIT;
  const ControlSample<F> s = b->controller.update(to_state(x), to_cpp(*ref), dt);
  write_u(s, u_out);
  if (!s.held) b->last = s;
  return status_of(s);
}

int aug_single_loop_fault(const aug_single_loop* c) {
  if (!c) return 0;
  const SingleLoopBox* b = box<SingleLoopBox>(c->opaque.bytes, kSingleLoopTag);
  return b && b->controller.fault() ? 1 : 0;
}

void aug_single_loop_reset(aug_single_loop* c) {
  if (!c) return;
  SingleLoopBox* b = box<SingleLoopBox>(c->opaque.bytes, kSingleLoopTag);
  if (!b) return;
  b->controller.reset();
  b->last = {};
}

int aug_single_loop_diagnostics(const aug_single_loop* c, aug_diagnostics* out) {
  if (!c || !out) return AUG_ERR_NULL;
  const SingleLoopBox* b = box<SingleLoopBox>(c->opaque.bytes, kSingleLoopTag);
  if (!b) return AUG_ERR_NOT_INIT;
  fill_diagnostics(b->last, F(0), F(0), out);
  return AUG_OK;
}

int aug_cascade_init(aug_cascade* c, const aug_cascade_params* p, aug_error* err) {
  if (!c || !p) return AUG_ERR_NULL;
  set_tag(c->opaque.bytes, 0);
  const int alg = raw(p->algorithm), disc = raw(p->discretisation);
  if (!known_algorithm(alg))
    return refuse("algorithm", "must be AUG_ALGORITHM_STW or AUG_ALGORITHM_GENERALIZED", alg, err);
  if (!known_discretisation(disc))
    return refuse("discretisation", "must be explicit or implicit", disc, err);
  CascadeController<F>::Params q;
  q.c1 = p->c1;
  q.c_r = p->c_r;
  q.filter.omega_f = p->filter_omega;
  q.filter.zeta = p->filter_zeta;
  q.filter.rate_max = p->rate_max;
  q.r_p1_max = p->r_p1_max;
  q.w1_max = p->w1_max;
  q.outer = to_cpp(alg, disc, p->outer);
  q.inner = to_cpp(alg, disc, p->inner);
  q.buoyancy.algorithm = to_cpp(alg, disc, p->buoyancy);
  q.buoyancy.u_b_max = p->u_b_max;
  q.buoyancy.m_b_min = p->m_b_min;
  q.buoyancy.m_b_max = p->m_b_max;
  q.nominal = to_cpp(p->nominal);
  if (!check_loop(q.outer, kOuterNames, err) || !check_loop(q.inner, kInnerNames, err) ||
      !check_loop(q.buoyancy.algorithm, kBuoyancyNames, err))
    return AUG_ERR_PARAM;
  // In place (init, not create): no Result<> copy of the ~1 KB controller on the stack.
  const aug::Status st = construct<CascadeBox>(c->opaque.bytes, kCascadeTag)->controller.init(q);
  if (!st) {
    set_tag(c->opaque.bytes, 0);  // refused parameters leave the object uninitialised
    aug::Error e = st.error();
    // The C names of the command-filter fields.
    if (same(e.field, "omega_f")) e.field = "filter_omega";
    if (same(e.field, "zeta")) e.field = "filter_zeta";
    copy_error(e, err);
    return AUG_ERR_PARAM;
  }
  return AUG_OK;
}

int aug_cascade_update(aug_cascade* c, const float x[AUG_STATE_SIZE], const aug_reference* ref,
                       float dt, float u_out[AUG_INPUT_SIZE]) {
  if (!c || !x || !ref || !u_out) return AUG_ERR_NULL;
  CascadeBox* b = box<CascadeBox>(c->opaque.bytes, kCascadeTag);
  if (!b) return AUG_ERR_NOT_INIT;
  const ControlSample<F> s = b->controller.update(to_state(x), to_cpp(*ref), dt);
  write_u(s, u_out);
  if (!s.held) {
    b->last = s;
    b->r_c = b->controller.mass_command();
    b->r_ref = b->controller.mass_reference().r;
  }
  return status_of(s);
}

int aug_cascade_fault(const aug_cascade* c) {
  if (!c) return 0;
  const CascadeBox* b = box<CascadeBox>(c->opaque.bytes, kCascadeTag);
  return b && b->controller.fault() ? 1 : 0;
}

void aug_cascade_reset(aug_cascade* c) {
  if (!c) return;
  CascadeBox* b = box<CascadeBox>(c->opaque.bytes, kCascadeTag);
  if (!b) return;
  b->controller.reset();
  b->last = {};
  b->r_c = b->r_ref = F(0);
}

int aug_cascade_diagnostics(const aug_cascade* c, aug_diagnostics* out) {
  if (!c || !out) return AUG_ERR_NULL;
  const CascadeBox* b = box<CascadeBox>(c->opaque.bytes, kCascadeTag);
  if (!b) return AUG_ERR_NOT_INIT;
  fill_diagnostics(b->last, b->r_c, b->r_ref, out);
  return AUG_OK;
}

int aug_trim_params_f(const aug_glider_params* p, float xi, float V, float x_out[AUG_STATE_SIZE],
                      aug_error* err) {
  if (!x_out) return AUG_ERR_NULL;
  const aug::GliderParameters<F> g = p ? to_cpp(*p) : aug::GliderParameters<F>{};
  const auto t = aug::compute_trim(g, F(xi), F(V));
  if (!t) {
    copy_error(t.error(), err);
    return AUG_ERR_PARAM;
  }
  const aug::GliderState<F> s = t.value().state();
  for (int i = 0; i < aug::state::size; ++i)
    x_out[i] = s[i];
  return AUG_OK;
}

int aug_trim_f(float xi, float V, float x_out[AUG_STATE_SIZE], aug_error* err) {
  return aug_trim_params_f(nullptr, xi, V, x_out, err);
}

}  // extern "C"
