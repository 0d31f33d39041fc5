/* Sections of a bare-metal Cortex-M program (included by the board scripts, which define the
   FLASH and RAM regions and __stack_size). The vector table comes first, at address 0 of FLASH
   (word 0 the initial SP, word 1 the reset handler). .data is copied from FLASH to RAM and .bss
   zeroed by the reset handler (startup.cpp); the stack is at the top of RAM. There is no heap
   section: nothing may allocate (see the --wrap list in CMakeLists.txt). */
ENTRY(rtire_reset_handler)

SECTIONS
{
  .text :
  {
    KEEP(*(.vectors))
    *(.text .text.*)
    *(.rodata .rodata.*)
    KEEP(*(.init))
    KEEP(*(.fini))
    . = ALIGN(4);
  } > FLASH

  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  .init_array :
  {
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  .data :
  {
    . = ALIGN(4);
    __data_start = .;
    *(.data .data.*)
    *(.got .got.*)   /* only position-independent code has one; copied with .data */
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    __bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM

  __stack_top = ORIGIN(RAM) + LENGTH(RAM);
  __stack_bottom = __stack_top - __stack_size;
  ASSERT(__bss_end <= __stack_bottom, "RAM overflow: .data + .bss run into the stack")
  /* Neither libc's heap start nor any heap: _sbrk is never provided. */
}
