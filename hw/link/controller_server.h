#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "hw/link/controller_service.h"
#include "hw/link/endpoint.h"
#include "hw/link/tcp_socket.h"

// The controller's OpenIGTLink server: one listening socket, at most one console at a
// time (a second one is told BUSY and closed), and a ControllerService that holds the
// protocol. It runs on the caller's thread: poll() does one round of accept, read, tick,
// write; run() loops until asked to stop. The control loop itself runs elsewhere (the
// backend's real-time thread), so a slow or silent console never delays a control cycle.
namespace needlesteer::link {

struct ControllerServerConfig {
    Endpoint listen;  // 127.0.0.1:18944 unless told otherwise
    ControllerServiceConfig service;
    int send_timeout_ms = 100;  // a console that takes no bytes for this long is dropped
};

class ControllerServer {
  public:
    ControllerServer(SteeringRig& backend, ControllerServerConfig config);

    // Binds the listening socket; false with `error` when it cannot.
    bool open(std::string& error);
    int port() const { return listener_.port(); }

    // One round; waits at most `timeout_ms` for something to read.
    void poll(int timeout_ms);
    // Polls until `stop` is set, then holds motion and says goodbye to the console.
    void run(const std::atomic<bool>& stop);
    void shutdown();

    ControllerService& service() { return service_; }
    // State changes and link events, one line each (forwarded from the service).
    void setEventSink(std::function<void(const std::string&)> sink);

  private:
    double now() const;
    void acceptPending();
    void readConsole();
    void flush();
    void dropConsole(const std::string& why);

    ControllerServerConfig config_;
    ControllerService service_;
    TcpListener listener_;
    TcpConnection console_;
    std::unique_ptr<MessageReader> reader_;
    std::chrono::steady_clock::time_point epoch_;
    std::function<void(const std::string&)> sink_;
};

}  // namespace needlesteer::link
