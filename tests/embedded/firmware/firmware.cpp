// A bare-metal autopilot loop around the float controllers: both structures are created once
// at start-up with the nominal glider model (Table 3 gains for the paper's single loop, the
// nominal scenario's VGSTW gains for the cascade), then updated once per SysTick on inputs read
// from volatile "sensor" variables; the commands go to volatile "actuator" variables, so nothing
// is optimised away. Built by tests/embedded/CMakeLists.txt (embedded_firmware test), never run.

#include <cstdint>

#include "aug/control/cascade_controller.hpp"
#include "aug/control/cascade_presets.hpp"
#include "aug/control/paper_gains.hpp"
#include "aug/control/single_loop_controller.hpp"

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
}

namespace {

using S = float;

SingleLoopParams<S> single_loop_params() {
  return table3_single_loop<S>(PaperScenario::nominal, Algorithm::generalized);
}

// data/scenarios/nominal.toml [cascade.vgstw] with its [actuators] limits.
CascadeParams<S> cascade_params() {
  return designed_cascade<S>(Algorithm::generalized);
}

// Static storage: constructed before main, never destroyed, no heap.
SingleLoopController<S> g_single;
CascadeController<S> g_cascade;

GliderState<S> read_state() {
  GliderState<S> x;
  for (int i = 0; i < state::size; ++i)
    x[i] = aug_fw_state[i];
  return x;
}

GliderReference<S> read_reference() {
  GliderReference<S> r;
  r.pitch.theta_d = aug_fw_theta_d;
  r.buoyancy.m_b_d = aug_fw_m_b_d;
  return r;
}

}  // namespace

// One control sample of each structure; not inlined so that -fstack-usage reports them.
extern "C" __attribute__((noinline)) void aug_fw_single_loop_step() {
  const ControlSample<S> out = g_single.update(read_state(), read_reference(), aug_fw_dt);
  aug_fw_w1 = out.u[input::w1];
  aug_fw_u_b = out.u[input::u_b];
  if (out.fault) aug_fw_fault = true;
}

extern "C" __attribute__((noinline)) void aug_fw_cascade_step() {
  const ControlSample<S> out = g_cascade.update(read_state(), read_reference(), aug_fw_dt);
  aug_fw_w1 = out.u[input::w1];
  aug_fw_u_b = out.u[input::u_b];
  if (g_cascade.fault()) aug_fw_fault = true;
}

// Start-up: each controller is created in its own (not inlined) function, so the large
// Result<> objects and parameter sets of the two never share the stack at the same time.
__attribute__((noinline)) bool start_single_loop() {
  const auto created = SingleLoopController<S>::create(single_loop_params());
  if (!created) return false;  // a real autopilot reports error().field / error().reason
  g_single = created.value();
  return true;
}

__attribute__((noinline)) bool start_cascade() {
  const auto created = CascadeController<S>::create(cascade_params());
  if (!created) return false;
  g_cascade = created.value();
  return true;
}

int main() {
  if (!start_single_loop() || !start_cascade()) {
    aug_fw_fault = true;
    for (;;) {
    }
  }
  std::uint32_t seen = aug_fw_ticks;
  for (;;) {
    while (aug_fw_ticks == seen)
      __asm volatile("wfi");
    seen = aug_fw_ticks;
    aug_fw_cascade_step();      // the structure that flies
    aug_fw_single_loop_step();  // the paper's, for the size comparison
  }
}
