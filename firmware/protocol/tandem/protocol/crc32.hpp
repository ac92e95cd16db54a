// CRC-32 (IEEE 802.3: reflected polynomial 0xEDB88320, initial value and final XOR
// 0xFFFFFFFF; check value of "123456789" is 0xCBF43926), table-free so that it costs no
// flash table and no start-up work. Incremental: pass the previous result as `crc`.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tandem::protocol {

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace tandem::protocol
