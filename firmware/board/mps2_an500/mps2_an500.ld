/* QEMU mps2-an500 (Cortex-M7): 4 MiB at 0x0 for code and constant tables, 4 MiB RAM at
   0x20000000 for data, bss and the stack. No heap: the assertion below fails the link if
   anything pulls in an allocator. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 4M
}
ENTRY(Reset_Handler)
STACK_SIZE = 64K;

SECTIONS
{
  .vectors : { KEEP(*(.vectors)) } > FLASH
  .text : { *(.text*) *(.rodata*) *(.ARM.extab*) . = ALIGN(4); } > FLASH
  .ARM.exidx : { __exidx_start = .; *(.ARM.exidx*) __exidx_end = .; } > FLASH
  .init_array : {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH
  .data : {
    __data_start = .;
    *(.data*)
    . = ALIGN(8);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);
  .bss (NOLOAD) : {
    __bss_start = .;
    *(.bss*) *(COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } > RAM
  .stack (NOLOAD) : {
    . = ALIGN(8);
    . = . + STACK_SIZE;
    __stack_top = .;
  } > RAM
}
/* Only the target's test image (its fixtures build tables at run time) may define
   TANDEM_TEST_HEAP. */
ASSERT(DEFINED(TANDEM_TEST_HEAP) || (!DEFINED(malloc) && !DEFINED(_malloc_r) && !DEFINED(_sbrk)),
       "the firmware must not use a heap")
