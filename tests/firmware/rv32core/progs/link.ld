/* tests/firmware/rv32core: where the test images live. One 64 KiB RAM at 0x80000000, where QEMU's
   virt board has its RAM and jumps with -bios none -kernel; code and data in two PT_LOAD segments
   (RX and RW, so the loader handles more than one and zero-fills .bss); a results area at a fixed
   address that the Catch2 tests read; the stack at the top. */
OUTPUT_ARCH(riscv)
ENTRY(_start)
MEMORY { RAM (rwx) : ORIGIN = 0x80000000, LENGTH = 64K }
PHDRS { text PT_LOAD FLAGS(5); data PT_LOAD FLAGS(6); }
SECTIONS {
  .text : { KEEP(*(.text.start)) *(.text .text.*) } > RAM :text
  .rodata : { *(.rodata .rodata.* .srodata .srodata.*) } > RAM :text
  .data : ALIGN(16) { *(.data .data.* .sdata .sdata.*) } > RAM :data
  .bss : ALIGN(16) { __bss_start = .; *(.bss .bss.* .sbss .sbss.* COMMON) . = ALIGN(4); __bss_end = .; } > RAM :data
  /DISCARD/ : { *(.riscv.attributes) *(.comment) }
}
results = ORIGIN(RAM) + 0x8000;   /* 4 KiB of result words (rv32test.h RESULTS) */
_stack_top = ORIGIN(RAM) + LENGTH(RAM);
ASSERT(__bss_end <= results, "test image overlaps the results area")
