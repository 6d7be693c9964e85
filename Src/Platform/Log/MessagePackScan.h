// The length of a MessagePack value found by walking its headers, without decoding it: how
// the log reader finds where a version-1 frame ends and how the NAO platform cuts LoLA's
// stream into messages.
#pragma once

#include "Platform/Log/LogError.h"

#include <cstddef>
#include <cstdint>
#include <optional>

namespace tessera
{
/**
 * The size in bytes of the MessagePack value that starts at data[0], or nullopt if the
 * value runs past `size` (a truncated value). Throws LogError on a byte that begins no
 * MessagePack value. Nesting deeper than `maxDepth` is treated as corruption.
 */
std::optional<std::size_t> messagePackValueSize(const std::uint8_t* data, std::size_t size, int maxDepth = 64);
} // namespace tessera
