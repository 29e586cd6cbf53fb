/* SPDX-License-Identifier: MIT */
/* Output sections shared by cortex_m4.ld (the size/stack image) and mps2_an386.ld (the emulated
   image); each defines MEMORY (FLASH, RAM), _estack and _min_stack_size, then includes this. */
SECTIONS
{
  .isr_vector : ALIGN(4)
  {
    KEEP(*(.isr_vector))
  } > FLASH

  .text : ALIGN(4)
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > FLASH

  /* Exception-index tables: must stay empty of C++ unwinding (checked by the test with nm). */
  .ARM.exidx : ALIGN(4)
  {
    *(.ARM.exidx .ARM.exidx.* .gnu.linkonce.armexidx.*)
  } > FLASH

  .init_array : ALIGN(4)
  {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  _sidata = LOADADDR(.data);
  .data : ALIGN(4)
  {
    _sdata = .;
    *(.data .data.*)
    . = ALIGN(4);
    _edata = .;
  } > RAM AT > FLASH

  .bss (NOLOAD) : ALIGN(4)
  {
    _sbss = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    _ebss = .;
  } > RAM
  /* newlib's _sbrk (nosys) needs `end`; only linked when something allocates, which the test
     refuses. */
  end = _ebss;

  ASSERT(_ebss + _min_stack_size <= _estack, "RAM: .data + .bss + stack do not fit")
}
