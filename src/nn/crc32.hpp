// CRC-32 (IEEE 802.3: reflected polynomial 0xEDB88320, initial and final
// xor 0xFFFFFFFF), the checksum of the model file. The engine's own, small
// copy: uno's io/crc32 lives with the tools, and the engine depends on
// nothing but the standard library.
#pragma once

#include <cstdint>
#include <span>

namespace uno::nn {

std::uint32_t crc32(std::span<const std::uint8_t> bytes);

}  // namespace uno::nn
