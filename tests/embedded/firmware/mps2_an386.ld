/* SPDX-License-Identifier: MIT */
/* Memory map of QEMU's mps2-an386 (Arm MPS2 + AN386, Cortex-M4F) for the emulated closed-loop
   image (run_qemu.py): code and read-only data in ZBT SSRAM1 at 0 (where the core reads its
   vector table; QEMU's -kernel loads the ELF there), data, bss and stack in SSRAM2/3. */
ENTRY(Reset_Handler)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

_estack = ORIGIN(RAM) + LENGTH(RAM);
_min_stack_size = 64K;

INCLUDE sections.ld
