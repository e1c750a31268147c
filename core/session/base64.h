#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

// RFC 4648 base64 (standard alphabet, padded): how JSON-encoded MCAP messages carry the
// JPEG bytes of a frame (foxglove.CompressedImage's `data`).
namespace needlesteer {

std::string base64Encode(const std::uint8_t* data, std::size_t size);
// nullopt for text that is not padded standard base64.
std::optional<std::vector<std::uint8_t>> base64Decode(const std::string& text);

}  // namespace needlesteer
