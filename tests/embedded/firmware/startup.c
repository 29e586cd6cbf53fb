// SPDX-License-Identifier: MIT
// Minimal Cortex-M4F startup for the firmware check (linked with -nostartfiles): vector table,
// Reset_Handler (FPU on, .data copied, .bss zeroed, static constructors run, main called) and a
// SysTick handler that paces the control loop. No C library start-up code, no heap.
// With AUG_FW_SEMIHOSTING (the QEMU image, semihosting.c) the SysTick runs free as a counter,
// without interrupts, and a fault ends the emulation with a failure.

#include <stdint.h>

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
typedef void (*InitFunction)(void);
extern InitFunction __init_array_start[], __init_array_end[];

int main(void);
void Reset_Handler(void);
void Default_Handler(void);
void SysTick_Handler(void);

volatile uint32_t aug_fw_ticks = 0; /* read by main: one control sample per tick */

#define SCB_CPACR (*(volatile uint32_t*)0xE000ED88u) /* coprocessor access control */
#define SYST_CSR (*(volatile uint32_t*)0xE000E010u)  /* SysTick control and status */
#define SYST_RVR (*(volatile uint32_t*)0xE000E014u)  /* SysTick reload value */
#define CORE_CLOCK_HZ 168000000u                     /* e.g. an STM32F4 at 168 MHz */
#define SAMPLE_RATE_HZ 100u                          /* Ts = 10 ms */

void Reset_Handler(void) {
  // CP10/CP11 full access before the first floating-point instruction (hard-float ABI).
  SCB_CPACR |= (0xFu << 20);
  __asm volatile("dsb\n\tisb" ::: "memory");
  for (uint32_t *src = &_sidata, *dst = &_sdata; dst < &_edata;)
    *dst++ = *src++;
  for (uint32_t* dst = &_sbss; dst < &_ebss;)
    *dst++ = 0u;
  for (InitFunction* f = __init_array_start; f < __init_array_end; ++f)
    (*f)();
#ifdef AUG_FW_SEMIHOSTING
  SYST_RVR = 0xFFFFFFu;  // the whole 24-bit range: aug_fw_counter() differences modulo 2^24
  SYST_CSR = 0x5u;       // core clock, no interrupt, enable
#else
  SYST_RVR = CORE_CLOCK_HZ / SAMPLE_RATE_HZ - 1u;
  SYST_CSR = 0x7u;  // core clock, interrupt, enable
#endif
  main();
  for (;;) {
  }
}

#ifdef AUG_FW_SEMIHOSTING
void aug_fw_print(const char* line);
void aug_fw_exit(int failed);
void Default_Handler(void) {
  aug_fw_print("fault: an exception other than SysTick was taken\n");
  aug_fw_exit(1);
}
#else
void Default_Handler(void) {
  for (;;) {
  }
}
#endif

void SysTick_Handler(void) {
  aug_fw_ticks = aug_fw_ticks + 1u;
}

// Cortex-M vector table: initial stack pointer, then the 15 system exceptions (interrupts of a
// real part would follow).
typedef void (*Vector)(void);
__attribute__((section(".isr_vector"), used)) const Vector aug_fw_vectors[16] = {
    (Vector)(uintptr_t)&_estack,
    Reset_Handler,
    Default_Handler,  // NMI
    Default_Handler,  // HardFault
    Default_Handler,  // MemManage
    Default_Handler,  // BusFault
    Default_Handler,  // UsageFault
    0,
    0,
    0,
    0,
    Default_Handler,  // SVCall
    Default_Handler,  // DebugMonitor
    0,
    Default_Handler,  // PendSV
    SysTick_Handler,
};
