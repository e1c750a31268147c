#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <thread>

#include "hw/link/controller_server.h"
#include "tests/hw/link/fake_backend.h"

// A controller server on 127.0.0.1 with an ephemeral port, polled on its own thread, for
// the link's socket tests. Every wait is bounded.
namespace needlesteer::link::testing {

inline bool waitFor(const std::function<bool()>& condition, double timeout_s) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < deadline) {
        if (condition()) {
            return true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return condition();
}

class ServerThread {
  public:
    explicit ServerThread(std::string token = "") {
        backend.simulate = true;
        ControllerServerConfig config;
        config.listen = Endpoint{"127.0.0.1", 0};
        config.service.token = std::move(token);
        server = std::make_unique<ControllerServer>(backend, config);
        std::string error;
        opened = server->open(error);
        port = server->port();
        thread = std::thread([this] {
            while (!stop.load()) {
                if (paused.load()) {
                    std::this_thread::sleep_for(std::chrono::milliseconds(5));
                    continue;
                }
                server->poll(5);
            }
            server->shutdown();
        });
    }
    ~ServerThread() {
        stop = true;
        thread.join();
    }
    Endpoint endpoint() const { return Endpoint{"127.0.0.1", port}; }

    FakeBackend backend;
    std::unique_ptr<ControllerServer> server;
    bool opened = false;
    int port = 0;
    std::atomic<bool> stop{false};
    std::atomic<bool> paused{false};  // a hung controller: nothing read, nothing sent
    std::thread thread;
};

}  // namespace needlesteer::link::testing
