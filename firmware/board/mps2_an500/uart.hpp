// The CMSDK APB UART0 of the mps2-an500 (QEMU: the first -serial). Reception is interrupt
// driven into a 1 KiB ring buffer (IRQ 0), so the main loop can sleep (WFI) while no byte
// waits; transmission is polled. QEMU holds further input until a byte has been taken
// from the UART, so nothing overruns the hardware register; a full ring drops bytes
// (counted), which the frame parser then sees as a corrupted frame.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tandem::board {

void uartInit();
bool uartRead(std::uint8_t& byte);                           // true if a byte was waiting
void uartWrite(const std::uint8_t* data, std::size_t size);  // blocks until all are queued
std::uint32_t uartDropped();                                 // bytes lost to a full ring buffer
void waitForInterrupt();                                     // sleeps until the next interrupt (WFI)

}  // namespace tandem::board
