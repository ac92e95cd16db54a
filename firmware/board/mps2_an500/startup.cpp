// Reset and vector table of the mps2-an500 (Cortex-M7): enable the FPU before any float
// code, copy .data, clear .bss, run static constructors, check the FPU's mode (fpu_mode.hpp),
// then firmware_main(); its return value becomes QEMU's exit code through semihosting.
#include <cstdint>

#include "tandem/board/fpu_mode.hpp"
#include "tandem/board/semihosting.hpp"

extern "C" {
extern std::uint32_t __data_start, __data_end, __data_load, __bss_start, __bss_end, __stack_top;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int firmware_main();  // the application's entry
void Reset_Handler();
void Default_Handler();
void SysTick_Handler();   // clock.cpp
void Ethernet_Handler();  // lan9118.cpp
}

void Default_Handler() { tandem::board::semihostingExit(3); }

// The 16 system exceptions, then the mps2-an500's interrupts (IRQ 13: the Ethernet controller).
__attribute__((section(".vectors"), used)) void (*const kVectors[16 + 32])() = {
    reinterpret_cast<void (*)()>(&__stack_top),
    Reset_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    Default_Handler,
    Default_Handler,
    nullptr,
    Default_Handler,
    SysTick_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Ethernet_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler};

extern "C" __attribute__((optimize("no-tree-loop-distribute-patterns"))) void Reset_Handler() {
  // CPACR: full access to CP10 and CP11 (the FPU).
  volatile std::uint32_t* cpacr = reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
  *cpacr |= (0xFu << 20);
  __asm volatile("dsb\n isb" ::: "memory");
  for (std::uint32_t *src = &__data_load, *dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (std::uint32_t* dst = &__bss_start; dst < &__bss_end;) *dst++ = 0;
  for (void (**f)() = __init_array_start; f < __init_array_end; ++f) (*f)();
  tandem::board::checkFpuMode();
  tandem::board::semihostingExit(firmware_main());
}
