#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "hw/link/endpoint.h"

// Plain POSIX TCP for the OpenIGTLink link. The library's igtl::ServerSocket binds every
// interface (INADDR_ANY) with no way to choose one, and the controller must listen on
// loopback only unless a token protects it; so the sockets are ours, and every byte on
// them is packed and unpacked by the library's message classes (message_codec.h).
namespace needlesteer::link {

// An owned, non-blocking, connected stream socket (TCP_NODELAY: heartbeats and commands
// are small and latency matters more than throughput).
class TcpConnection {
  public:
    TcpConnection() = default;
    explicit TcpConnection(int fd);
    ~TcpConnection();
    TcpConnection(TcpConnection&& other) noexcept;
    TcpConnection& operator=(TcpConnection&& other) noexcept;
    TcpConnection(const TcpConnection&) = delete;
    TcpConnection& operator=(const TcpConnection&) = delete;

    bool isOpen() const { return fd_ >= 0; }
    int fd() const { return fd_; }
    void close();

    // Sends all `size` bytes, waiting at most `timeout_ms` for the peer to make room.
    // False when the peer is gone or too slow: the caller then drops the connection.
    bool sendAll(const std::uint8_t* data, std::size_t size, int timeout_ms);

    enum class ReadStatus { Data, WouldBlock, Closed, Error };
    // Reads what is available without waiting; `received` is the byte count on Data.
    ReadStatus receiveSome(std::uint8_t* buffer, std::size_t capacity, std::size_t& received);

    // Waits until the socket is readable (or closed) for at most `timeout_ms`.
    bool waitReadable(int timeout_ms) const;

    std::string peer() const;  // "ADDR:PORT" of the other end, for the log

  private:
    int fd_ = -1;
};

// A listening socket bound to exactly the requested address.
class TcpListener {
  public:
    TcpListener() = default;
    ~TcpListener();
    TcpListener(TcpListener&& other) noexcept;
    TcpListener& operator=(TcpListener&& other) noexcept;
    TcpListener(const TcpListener&) = delete;
    TcpListener& operator=(const TcpListener&) = delete;

    // Binds and listens; on failure returns false and says why in `error`.
    bool listen(const Endpoint& endpoint, std::string& error);
    bool isOpen() const { return fd_ >= 0; }
    int fd() const { return fd_; }
    int port() const;  // the bound port (the ephemeral one when asked for 0)
    void close();

    // Accepts one pending connection without waiting; nullopt when none is pending.
    std::optional<TcpConnection> accept();

  private:
    int fd_ = -1;
};

// Connects within `timeout_ms`; on failure returns nullopt and says why in `error`.
std::optional<TcpConnection> connectTcp(const Endpoint& endpoint, int timeout_ms,
                                        std::string& error);

}  // namespace needlesteer::link
