// SPDX-License-Identifier: MIT
// The closed loop on the target: a float glider plant (GliderModel<float>, held commands,
// integrated by the host's Rk4) flown by each float structure in turn, from the -25 deg dive
// trim to the +25 deg climb trim (shaped pitch reference, ballast step), Ts = 10 ms for 30 s.
// Every 50th sample prints the commands and the plant state as exact float bits, so the
// emulated image (semihosting.c) and the host build of this same file (closed_loop_host.cpp) can
// be compared by tests/embedded/run_qemu.py; each update is timed with aug_fw_counter() (the
// SysTick on the target, counted per instruction under QEMU -icount; 0 on the host).
//
// Output lines (hex = the IEEE-754 bits of a float):
//   S <structure> <sample> <w1> <u_b> <theta> <omega2> <r_p1> <m_b> <fault>
//   T <structure> <updates> <ticks total> <ticks max>
//   E <structure> <error field>            (start-up refused; the program then fails)

#include <cstdint>

#include "aug/control/cascade_controller.hpp"
#include "aug/control/cascade_presets.hpp"
#include "aug/control/paper_gains.hpp"
#include "aug/control/pitch_reference_shaper.hpp"
#include "aug/control/single_loop_controller.hpp"
#include "aug/model/glider.hpp"
#include "aug/sim/rk4.hpp"

extern "C" {
void aug_fw_print(const char* line);  // one line, '\n' included
std::uint32_t aug_fw_counter();       // up-counting, modulo 2^24
int aug_closed_loop();                // 0: ran to the end without a fault
}

namespace {

using namespace aug;
using namespace aug::control;
using S = float;

// Each structure at its sample time: the cascade at 10 ms (docs/embedding.md "Sample time"), the
// paper's single loop at 1 ms (at 10 ms its unlimited law chatters the mass past its rail).
struct Timing {
  S Ts;
  int samples;      // 30 s
  int print_every;  // 0.5 s
  int substeps;     // plant RK4 step <= 2 ms
};
constexpr Timing kCascadeTiming{S(0.01), 3000, 50, 5};
constexpr Timing kSingleLoopTiming{S(0.001), 30000, 500, 1};
constexpr std::uint32_t kCounterMask = 0xFFFFFFu;

// The state of the dive trim and the climb trim's references (aug_trim_f, nominal glider).
GliderState<S> dive_trim() {
  GliderState<S> x;
  x << S(-0.40103), S(0), S(0.29981), S(0.010588), S(0.019830), S(0), S(1.04735), S(0), S(0);
  return x;
}
constexpr S kThetaClimb = S(0.40103);
constexpr S kMbClimb = S(0.95265);

// A line buffer without printf (newlib-nano's has no float, and may allocate).
class Line {
 public:
  Line& text(const char* s) {
    while (*s && n_ + 2 < sizeof(buf_))
      buf_[n_++] = *s++;
    return *this;
  }
  Line& uint(std::uint32_t v) {
    char d[11];
    int k = 0;
    do {
      d[k++] = char('0' + v % 10u);
      v /= 10u;
    } while (v != 0u);
    while (k > 0 && n_ + 2 < sizeof(buf_))
      buf_[n_++] = d[--k];
    return *this;
  }
  Line& hex(S f) {
    std::uint32_t b = 0;
    static_assert(sizeof(b) == sizeof(f), "float is 32 bits");
    __builtin_memcpy(&b, &f, sizeof(b));
    text(" ");
    for (int i = 7; i >= 0; --i) {
      const unsigned nib = (b >> (4 * i)) & 0xFu;
      if (n_ + 2 < sizeof(buf_)) buf_[n_++] = char(nib < 10 ? '0' + nib : 'a' + nib - 10);
    }
    return *this;
  }
  void print() {
    buf_[n_++] = '\n';
    buf_[n_] = '\0';
    aug_fw_print(buf_);
    n_ = 0;
  }

 private:
  char buf_[160] = {};
  unsigned n_ = 0;
};

// The plant over one sample with the commands held (zero-order hold), as aug_sim's RK4 mode.
struct Plant {
  GliderModel<S> model{};
  GliderInput<S> u = GliderInput<S>::Zero();
  void operator()(const GliderState<S>& x, GliderState<S>& dxdt, S t) const noexcept {
    dxdt = model.derivative(t, x, u);
  }
};

// Both structures' storage and parameters are static: start-up as a real autopilot does it.
SingleLoopController<S> g_single;
CascadeController<S> g_cascade;
Plant g_plant;

template <class Controller>
bool fly(Controller& c, const char* name, const Timing& tm) {
  PitchReferenceShaper<S> shaper;  // defaults: 1 rad/s, 8 deg/s, 4 deg/s^2
  GliderState<S> x = dive_trim();
  shaper.reset(x[state::theta]);
  GliderReference<S> ref;
  ref.buoyancy.m_b_d = kMbClimb;
  const sim::Rk4<GliderState<S>> rk4;
  std::uint32_t total = 0, worst = 0;
  bool fault = false;
  for (int k = 0; k < tm.samples; ++k) {
    ref.pitch = shaper.reference();
    const std::uint32_t t0 = aug_fw_counter();
    const ControlSample<S> out = c.update(x, ref, tm.Ts);
    const std::uint32_t ticks = (aug_fw_counter() - t0) & kCounterMask;
    total += ticks;
    if (ticks > worst) worst = ticks;
    fault = fault || out.fault;
    if (k % tm.print_every == 0 || k == tm.samples - 1) {
      Line l;
      l.text("S ").text(name).text(" ").uint(std::uint32_t(k));
      l.hex(out.u[input::w1]).hex(out.u[input::u_b]);
      l.hex(x[state::theta]).hex(x[state::omega2]).hex(x[state::r_p1]).hex(x[state::m_b]);
      l.text(out.fault ? " 1" : " 0").print();
    }
    g_plant.u = out.u;
    const S h = tm.Ts / S(tm.substeps);
    const S t = S(k) * tm.Ts;
    for (int i = 0; i < tm.substeps; ++i)
      rk4.do_step(g_plant, x, t + S(i) * h, h);
    (void)shaper.step(kThetaClimb, tm.Ts);
  }
  Line l;
  l.text("T ").text(name).text(" ").uint(std::uint32_t(tm.samples)).text(" ").uint(total);
  l.text(" ").uint(worst).print();
  return !fault;
}

template <class Controller, class Params>
bool start(Controller& c, const Params& p, const char* name) {
  const Status st = c.init(p);
  if (!st) Line().text("E ").text(name).text(" ").text(st.error().field).print();
  return st.ok();
}

}  // namespace

extern "C" int aug_closed_loop() {
  static const SingleLoopParams<S> single =
      table3_single_loop<S>(PaperScenario::nominal, Algorithm::generalized);
  static const CascadeParams<S> cascade = designed_cascade<S>(Algorithm::generalized);
  bool ok = start(g_single, single, "single_loop") && start(g_cascade, cascade, "cascade");
  ok = ok && fly(g_cascade, "cascade", kCascadeTiming);
  ok = fly(g_single, "single_loop", kSingleLoopTiming) && ok;
  return ok ? 0 : 1;
}
