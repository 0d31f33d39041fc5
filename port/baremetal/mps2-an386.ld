/* QEMU mps2-an386 (Cortex-M4): ZBT SSRAM1 at 0x00000000 holds the code, SSRAM2/3 at 0x20000000
   the data and the stack (4 MiB each). */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
__stack_size = 64K;
INCLUDE cortex-m.ld
