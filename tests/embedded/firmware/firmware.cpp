// SPDX-License-Identifier: MIT
// A bare-metal autopilot loop around the float controllers and the state estimator: both
// structures are created once at start-up with the nominal glider model (Table 3 gains for the
// paper's single loop, the nominal scenario's VGSTW gains for the cascade), the EKF with its
// default tuning; then, once per SysTick, the EKF predicts with the last commands and corrects
// with the measured quantities, and the controllers update, on inputs read from volatile
// "sensor" variables; commands and estimate go to volatile variables, so nothing is optimised
// away. Built by tests/embedded/CMakeLists.txt (embedded_firmware test) for its size and stack;
// run_qemu.py runs closed_loop.cpp instead. AUG_FW_ONLY_<none|single_loop|cascade> builds the
// image with one structure (or none) and no EKF: the flash of each structure by difference.

#if defined(AUG_FW_ONLY_none)
#define AUG_FW_SINGLE_LOOP 0
#define AUG_FW_CASCADE 0
#define AUG_FW_EKF 0
#elif defined(AUG_FW_ONLY_single_loop)
#define AUG_FW_SINGLE_LOOP 1
#define AUG_FW_CASCADE 0
#define AUG_FW_EKF 0
#elif defined(AUG_FW_ONLY_cascade)
#define AUG_FW_SINGLE_LOOP 0
#define AUG_FW_CASCADE 1
#define AUG_FW_EKF 0
#else
#define AUG_FW_SINGLE_LOOP 1
#define AUG_FW_CASCADE 1
#define AUG_FW_EKF 1
#endif

#include <cstdint>

#include "aug/control/cascade_controller.hpp"
#include "aug/control/cascade_presets.hpp"
#include "aug/control/paper_gains.hpp"
#include "aug/control/single_loop_controller.hpp"
#include "aug/estimation/glider_ekf.hpp"

using namespace aug;
using namespace aug::control;

extern "C" {
extern volatile std::uint32_t aug_fw_ticks;

// "Sensors" (written by drivers in a real autopilot): here the -25 deg, 0.3 m/s dive trim
// [theta, omega2, v1, v3, r_p1, r_p1_dot, m_b, x, z]; references: the +25 deg climb trim.
volatile float aug_fw_state[state::size] = {-0.40103f, 0.0f,     0.29981f, 0.010588f, 0.019830f,
                                            0.0f,      1.04735f, 0.0f,     0.0f};
volatile float aug_fw_theta_d = 0.40103f, aug_fw_m_b_d = 0.95265f;
volatile float aug_fw_dt = 0.01f;
// "Actuators" and health.
volatile float aug_fw_w1 = 0.0f, aug_fw_u_b = 0.0f;
volatile bool aug_fw_fault = false;
// The estimate of the EKF (v1, v3 are what it adds: no Doppler log here).
volatile float aug_fw_estimate[state::size] = {};
}

namespace {

using S = float;

#if AUG_FW_SINGLE_LOOP
SingleLoopParams<S> single_loop_params() {
  return table3_single_loop<S>(PaperScenario::nominal, Algorithm::generalized);
}
#endif
#if AUG_FW_CASCADE
// data/scenarios/nominal.toml [cascade.vgstw] with its [actuators] limits.
// Out of line: its temporaries stay out of aug_fw_start_cascade's frame on the init path.
__attribute__((noinline)) CascadeParams<S> cascade_params() {
  return designed_cascade<S>(Algorithm::generalized);
}
#endif
// Static storage: constructed before main, never destroyed, no heap.
#if AUG_FW_SINGLE_LOOP
SingleLoopController<S> g_single;
#endif
#if AUG_FW_CASCADE
CascadeController<S> g_cascade;
#endif
#if AUG_FW_EKF
estimation::GliderEkf<S> g_ekf;
#endif
// This sample's measurements, references and commands (static: off the steps' stack).
GliderState<S> g_x;
GliderReference<S> g_ref;
const KnownDisturbance<S> g_no_disturbance{};

#if AUG_FW_SINGLE_LOOP || AUG_FW_CASCADE
void send(const ControlSample<S>& out) {
  aug_fw_w1 = out.u[input::w1];
  aug_fw_u_b = out.u[input::u_b];
  if (out.fault) aug_fw_fault = true;
}
#endif

void read_inputs() {
  for (int i = 0; i < state::size; ++i)
    g_x[i] = aug_fw_state[i];
  g_ref.pitch.theta_d = aug_fw_theta_d;
  g_ref.buoyancy.m_b_d = aug_fw_m_b_d;
}

}  // namespace

// One control sample of each structure; not inlined so that -fstack-usage reports them. The
// commands are returned to the caller (main), which holds them in its own frame: the step's
// frame is then little more than the update's, which it calls with the caller's return slot.
#if AUG_FW_SINGLE_LOOP
extern "C" __attribute__((noinline)) ControlSample<S> aug_fw_single_loop_step() {
  return g_single.update(g_x, g_ref, aug_fw_dt, g_no_disturbance);
}
#endif
#if AUG_FW_CASCADE
extern "C" __attribute__((noinline)) ControlSample<S> aug_fw_cascade_step() {
  return g_cascade.update(g_x, g_ref, aug_fw_dt, g_no_disturbance);
}
#endif
#if AUG_FW_EKF
// One estimator sample: predict over dt with the commands last sent, correct with the six
// measured quantities (pitch, pitch rate, depth, mass position and speed, ballast).
extern "C" __attribute__((noinline)) void aug_fw_ekf_step() {
  namespace m = estimation::measurement;
  bool ok = g_ekf.predict(GliderInput<S>(aug_fw_w1, aug_fw_u_b), aug_fw_dt);
  estimation::GliderMeasurement<S> y;
  y.set(m::theta, aug_fw_state[state::theta]);
  y.set(m::omega2, aug_fw_state[state::omega2]);
  y.set(m::z, aug_fw_state[state::z]);
  y.set(m::r_p1, aug_fw_state[state::r_p1]);
  y.set(m::r_p1_dot, aug_fw_state[state::r_p1_dot]);
  y.set(m::m_b, aug_fw_state[state::m_b]);
  ok = g_ekf.correct(y) && ok;
  const GliderState<S>& x = g_ekf.state();
  for (int i = 0; i < state::size; ++i)
    aug_fw_estimate[i] = x[i];
  if (!ok) aug_fw_fault = true;
}
#endif
// Start-up: each controller is initialised in place (init(Params) -> Status into its global
// storage: no Result<> copy of the ~1 KB object on the stack), in its own (not inlined)
// function, so the parameter sets of the two never share the stack at the same time.
// extern "C": the stack report (check_firmware.cmake) names them as entry points.
#if AUG_FW_SINGLE_LOOP
extern "C" __attribute__((noinline)) bool aug_fw_start_single_loop() {
  return g_single.init(single_loop_params()).ok();  // a real autopilot reports error().field
}
#endif
#if AUG_FW_CASCADE
extern "C" __attribute__((noinline)) bool aug_fw_start_cascade() {
  return g_cascade.init(cascade_params()).ok();
}
#endif
#if AUG_FW_EKF
extern "C" __attribute__((noinline)) bool aug_fw_start_ekf() {
  estimation::GliderEkfParams<S> p;
  p.initial_state = g_x;  // a real autopilot: the first fix, v1, v3 from the trim
  return g_ekf.init(p).ok();
}
#endif
int main() {
  read_inputs();
  bool ok = true;
#if AUG_FW_SINGLE_LOOP
  ok = aug_fw_start_single_loop() && ok;
#endif
#if AUG_FW_CASCADE
  ok = aug_fw_start_cascade() && ok;
#endif
#if AUG_FW_EKF
  ok = aug_fw_start_ekf() && ok;
#endif
  if (!ok) {
    aug_fw_fault = true;
    for (;;) {
    }
  }
  std::uint32_t seen = aug_fw_ticks;
  for (;;) {
    while (aug_fw_ticks == seen)
      __asm volatile("wfi");
    seen = aug_fw_ticks;
    read_inputs();
#if AUG_FW_EKF
    aug_fw_ekf_step();  // the estimate of this sample
#endif
#if AUG_FW_CASCADE
    send(aug_fw_cascade_step());  // the structure that flies
#endif
#if AUG_FW_SINGLE_LOOP
    send(aug_fw_single_loop_step());  // the paper's, for the size comparison
#endif
  }
}
