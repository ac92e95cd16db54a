// The SMSC LAN9118 Ethernet controller of the mps2-an500 (0xA0000000, IRQ 13): 32-bit
// access, frames received by interrupt into static buffers, transmitted from the caller's
// buffer. No heap; every wait on the chip is bounded.
#pragma once

#include <cstddef>
#include <cstdint>

#include "tandem/net/headers.hpp"
#include "tandem/net/net_counters.hpp"

namespace tandem::board {

// Soft reset, our MAC address (the controller then filters on it and on broadcast),
// receive and transmit on, the receive interrupt enabled. False if the chip does not
// answer (byte-order test, reset, MAC register access). Call after clockInit(): the waits
// on the chip are bounded by the timer.
bool ethernetInit(const net::MacAddress& mac);
// The oldest received frame (without its FCS) and the timer count when the receive
// interrupt took it, or nullptr; it stays valid until ethernetRelease().
const std::uint8_t* ethernetPeek(std::size_t& size, std::uint32_t& arrival);
void ethernetRelease();
// Writes one frame (14 .. 1514 bytes) to the transmit FIFO; false (and counted) if there
// is no room for it.
bool ethernetSend(const std::uint8_t* frame, std::size_t size);
// The counters; the PHY's link status as read at most 100 ms ago (call after clockInit()).
net::NicCounters ethernetCounters();
// Timer counts spent in the receive interrupt since the last call (call with interrupts masked).
std::uint32_t ethernetTakeInterruptCounts();

}  // namespace tandem::board
