/* The one linker script of the rv32 images, for the ECU board and for QEMU virt alike: the board's
 * ROM and RAM (fw::board::rom_base, ram_base in board_map.h) both lie inside QEMU virt's DRAM
 * (0x80000000, 128 MiB), so the same image runs on both unchanged.
 *
 * The numbers come from the link command (cmake/CpsdriveRv32.cmake reads them from board_map.h):
 *   __cpsdrive_rom_base, __cpsdrive_ram_base    where ROM and RAM start
 *   __cpsdrive_text_budget                      ROM bytes the image may use (code, constants, .data image)
 *   __cpsdrive_ram_budget                       RAM bytes the image may use, the stack included
 *   __cpsdrive_stack_size                       the fixed stack reservation at the top of the budget
 * The regions are sized to the budgets, so an image over budget does not link ("region `ROM'
 * overflowed by N bytes", which firmware/rv32/rv32_link.cmake names as the budget). RAM holds
 * .data and .bss, STACK the stack above them: their sum is the RAM budget. */
OUTPUT_ARCH(riscv)
ENTRY(_start)

MEMORY {
  ROM (rx) : ORIGIN = __cpsdrive_rom_base, LENGTH = __cpsdrive_text_budget
  RAM (rw) : ORIGIN = __cpsdrive_ram_base, LENGTH = __cpsdrive_ram_budget - __cpsdrive_stack_size
  STACK (rw) : ORIGIN = __cpsdrive_ram_base + __cpsdrive_ram_budget - __cpsdrive_stack_size,
               LENGTH = __cpsdrive_stack_size
}

/* Explicit segments: left to itself, ld puts .bss in the segment of .data, whose load address is in
 * ROM, and an ELF loader then zero-fills .bss's size in ROM past the .data image. */
PHDRS {
  rom PT_LOAD;
  data PT_LOAD;
  ram PT_LOAD;
}

SECTIONS {
  /* The reset entry (start.S) is the first byte of ROM: the ECU's core and QEMU both start there. */
  .text : {
    KEEP(*(.text.start))
    *(.text .text.*)
  } > ROM :rom

  .rodata : {
    *(.rodata .rodata.* .srodata .srodata.*)
  } > ROM

  /* The firmware has no static constructors (start.S runs none): anything here is a mistake that
   * would silently not run, so the link refuses it (and rv32_link.cmake checks again). */
  .init_array : {
    KEEP(*(.preinit_array .init_array .init_array.*))
  } > ROM
  .ctors : {
    KEEP(*(.ctors .ctors.*))
  } > ROM
  ASSERT(SIZEOF(.init_array) == 0 && SIZEOF(.ctors) == 0,
         "static constructors in the image (.init_array/.ctors not empty): the firmware runs none")

  /* Initialised data lives in RAM and is loaded into ROM right after the constants; start.S copies
   * it word by word, hence the 4-byte alignment of both ends. */
  .data : ALIGN(4) {
    __data_start = .;
    *(.data .data.*)
    /* gp points 2 KiB into the small data, so the linker can reach +-2 KiB of it in one instruction. */
    __global_pointer$ = . + 0x800;
    *(.sdata .sdata.* .sdata2 .sdata2.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > ROM :data
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(4) {
    __bss_start = .;
    *(.sbss .sbss.* .bss .bss.* COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM AT > RAM :ram

  .stack (NOLOAD) : {
    __stack_bottom = .;
    . += __cpsdrive_stack_size;
    __stack_top = .;
  } > STACK AT > STACK :ram

  /* No unwinding (-fno-exceptions) and nothing reads notes on the board. */
  /DISCARD/ : {
    *(.eh_frame .eh_frame_hdr .gcc_except_table .note .note.*)
  }
}
