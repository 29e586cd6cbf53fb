// SPDX-License-Identifier: MIT
// Target side of closed_loop.cpp under QEMU (mps2-an386, Cortex-M4F): output and exit through
// Arm semihosting (bkpt 0xAB: SYS_WRITE0, SYS_EXIT; QEMU -semihosting-config enable=on), the
// SysTick as the counter (free-running from the core clock, see startup.c), and a calibration of
// that counter against a loop of known instruction count.

#include <stdint.h>

int aug_closed_loop(void);

enum { SYS_WRITE0 = 0x04, SYS_EXIT = 0x18 };
enum { ADP_Stopped_ApplicationExit = 0x20026, ADP_Stopped_RunTimeErrorUnknown = 0x20023 };

static int semihost(int op, const void* arg) {
  register int r0 __asm("r0") = op;
  register const void* r1 __asm("r1") = arg;
  __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void aug_fw_print(const char* line) {
  (void)semihost(SYS_WRITE0, line);
}

#define SYST_CVR (*(volatile uint32_t*)0xE000E018u) /* SysTick current value (counts down) */

uint32_t aug_fw_counter(void) {
  return 0xFFFFFFu - (SYST_CVR & 0xFFFFFFu);
}

void aug_fw_exit(int failed) {
  for (;;)
    (void)semihost(SYS_EXIT, (const void*)(uintptr_t)(failed ? ADP_Stopped_RunTimeErrorUnknown
                                                             : ADP_Stopped_ApplicationExit));
}

// 2 + 2 n instructions (movw, movt; n times subs + bne) with n = 100000, timed like an update:
// "C <instructions> <ticks> <ticks of an empty measurement>".
static void calibrate(void) {
  const uint32_t t0 = aug_fw_counter();
  __asm volatile(
      "movw r0, #:lower16:100000\n\t"
      "movt r0, #:upper16:100000\n\t"
      "1: subs r0, r0, #1\n\t"
      "bne 1b" ::
          : "r0", "cc");
  const uint32_t ticks = (aug_fw_counter() - t0) & 0xFFFFFFu;
  const uint32_t empty0 = aug_fw_counter();
  const uint32_t empty = (aug_fw_counter() - empty0) & 0xFFFFFFu;
  char buf[48] = "C 200002 ";  // movw + movt + 2 n
  char* p = buf + 9;
  char d[11];
  int k = 0;
  uint32_t v = ticks;
  do {
    d[k++] = (char)('0' + v % 10u);
    v /= 10u;
  } while (v);
  while (k)
    *p++ = d[--k];
  *p++ = ' ';
  *p++ = (char)('0' + (empty > 9u ? 9u : empty));  // 0 or 1: a read costs a few instructions
  *p++ = '\n';
  *p = '\0';
  aug_fw_print(buf);
}

int main(void) {
  calibrate();
  aug_fw_exit(aug_closed_loop());
  return 0;
}
