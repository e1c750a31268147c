#pragma once

#include <optional>
#include <string>

// The link's shared secret (docs/controller-protocol.md, "Security"): the first line of a
// file only its owner may read, at least kMinTokenLength characters. Both ends read it the
// same way: needlesteer-controller --token-file, the console's robot.controller_token_file.
namespace needlesteer::link {

inline constexpr std::size_t kMinTokenLength = 16;

// The token; nullopt with `error` naming what is wrong (missing file, readable by others,
// too short) and what is expected.
std::optional<std::string> readTokenFile(const std::string& path, std::string& error);

}  // namespace needlesteer::link
