/* SPDX-License-Identifier: MIT */
/* Minimal Cortex-M4F memory map for the aug firmware check: 256 KiB flash, 64 KiB RAM
   (STM32F4-like addresses). The stack grows down from the top of RAM; no heap. */
ENTRY(Reset_Handler)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 256K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 64K
}

_estack = ORIGIN(RAM) + LENGTH(RAM);
_min_stack_size = 8K;   /* reserved below _estack; checked against .data + .bss below */

INCLUDE sections.ld
