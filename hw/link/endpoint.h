#pragma once

#include <optional>
#include <string>

// A TCP endpoint as the operator writes it: `ADDR:PORT` (IPv4 dotted quad or `localhost`;
// `[ADDR]:PORT` for IPv6). The controller's `--listen` and the console's `--controller`
// both take this form.
namespace needlesteer::link {

// The OpenIGTLink registered port (IANA 18944), the default of every endpoint here.
inline constexpr int kDefaultIgtlPort = 18944;

struct Endpoint {
    std::string host = "127.0.0.1";
    int port = kDefaultIgtlPort;  // 0 asks the system for an ephemeral port (tests)

    std::string toString() const;
};

// Parses `ADDR:PORT`, `ADDR` (default port) or `[ADDR]:PORT`. On failure returns nullopt
// and sets `error` to what was wrong and what was expected.
std::optional<Endpoint> parseEndpoint(const std::string& text, std::string& error);

// True when `host` names only this machine: 127.0.0.0/8, ::1 or `localhost`. Listening
// anywhere else exposes the robot to the network and needs a token (Security).
bool isLoopback(const std::string& host);

}  // namespace needlesteer::link
