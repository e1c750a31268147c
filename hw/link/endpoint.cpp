#include "hw/link/endpoint.h"

#include <arpa/inet.h>
#include <netinet/in.h>

#include <cctype>
#include <cstring>

namespace needlesteer::link {

std::string Endpoint::toString() const {
    const bool ipv6 = host.find(':') != std::string::npos;
    return (ipv6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

namespace {

std::optional<int> parsePort(const std::string& text) {
    if (text.empty() || text.size() > 5) {
        return std::nullopt;
    }
    int value = 0;
    for (const char c : text) {
        if (!std::isdigit(static_cast<unsigned char>(c))) {
            return std::nullopt;
        }
        value = value * 10 + (c - '0');
    }
    if (value > 65535) {
        return std::nullopt;
    }
    return value;
}

bool isIpLiteral(const std::string& host) {
    in_addr v4{};
    in6_addr v6{};
    return inet_pton(AF_INET, host.c_str(), &v4) == 1 ||
           inet_pton(AF_INET6, host.c_str(), &v6) == 1;
}

}  // namespace

std::optional<Endpoint> parseEndpoint(const std::string& text, std::string& error) {
    const std::string expected = "expected ADDR:PORT such as 127.0.0.1:18944";
    Endpoint endpoint;
    std::string port_text;
    if (text.empty()) {
        error = "empty endpoint; " + expected;
        return std::nullopt;
    }
    if (text.front() == '[') {
        const auto close = text.find(']');
        if (close == std::string::npos) {
            error = "'" + text + "' opens '[' without ']'; " + expected;
            return std::nullopt;
        }
        endpoint.host = text.substr(1, close - 1);
        if (close + 1 < text.size()) {
            if (text[close + 1] != ':') {
                error = "'" + text + "' has text after ']' that is not ':PORT'; " + expected;
                return std::nullopt;
            }
            port_text = text.substr(close + 2);
        }
    } else {
        const auto colon = text.rfind(':');
        if (colon != std::string::npos && text.find(':') != colon) {
            error = "'" + text + "' looks like a bare IPv6 address; write [ADDR]:PORT";
            return std::nullopt;
        }
        endpoint.host = text.substr(0, colon);
        if (colon != std::string::npos) {
            port_text = text.substr(colon + 1);
        }
    }
    if (endpoint.host.empty()) {
        error = "'" + text + "' has no address; " + expected;
        return std::nullopt;
    }
    if (endpoint.host != "localhost" && !isIpLiteral(endpoint.host)) {
        error = "'" + endpoint.host + "' is not an IP address or 'localhost'; " + expected;
        return std::nullopt;
    }
    if (!port_text.empty() || text.back() == ':') {
        const auto port = parsePort(port_text);
        if (!port) {
            error = "'" + port_text + "' is not a port number in 0..65535; " + expected;
            return std::nullopt;
        }
        endpoint.port = *port;
    }
    return endpoint;
}

bool isLoopback(const std::string& host) {
    if (host == "localhost") {
        return true;
    }
    in_addr v4{};
    if (inet_pton(AF_INET, host.c_str(), &v4) == 1) {
        return (ntohl(v4.s_addr) >> 24) == 127U;
    }
    in6_addr v6{};
    if (inet_pton(AF_INET6, host.c_str(), &v6) == 1) {
        return IN6_IS_ADDR_LOOPBACK(&v6) != 0;
    }
    return false;
}

}  // namespace needlesteer::link
