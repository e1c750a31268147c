#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "hw/link/endpoint.h"
#include "hw/link/slicer_geometry.h"
#include "hw/link/tcp_socket.h"

// Serves the insertion to 3D Slicer's OpenIGTLinkIF module (a client connector), or to any
// OpenIGTLink client: TRANSFORM "NeedleTip" (the tip pose), POINT "Target" (the planned
// target) and IMAGE "Frame" (the rectified camera frame), in Slicer's RAS frame as
// slicer_geometry.h places the plane. The console publishes from any thread; a thread of
// the server's own sends the newest of each to every client (latest wins: a slow client
// skips frames, it never delays the console). Messages from clients are read and skipped.
namespace needlesteer::link {

inline constexpr int kDefaultSlicerPort = 18945;  // beside the controller's 18944

struct SlicerServerConfig {
    Endpoint listen{"127.0.0.1", kDefaultSlicerPort};
    int max_clients = 4;
    double max_frame_rate_hz = 10.0;  // frames are large; the tip and target are not limited
    int send_timeout_ms = 500;
};

class SlicerServer {
  public:
    explicit SlicerServer(SlicerServerConfig config);
    ~SlicerServer();  // stops and joins the thread
    SlicerServer(const SlicerServer&) = delete;
    SlicerServer& operator=(const SlicerServer&) = delete;

    // Binds and starts the thread; false with `error` when it cannot listen.
    bool start(std::string& error);
    void stop();
    int port() const { return port_; }
    int clientCount() const { return clients_.load(); }

    void publishTip(const Configuration& tip);
    void publishTarget(const Eigen::Vector2d& target_mm, double radius_mm = 2.0);
    // Throws std::invalid_argument when the frame does not match its buffer.
    void publishFrame(const PlaneFrame& frame);

  private:
    struct Client;
    void loop();
    void sendNews(Client& client, double now);

    SlicerServerConfig config_;
    TcpListener listener_;
    int port_ = -1;
    std::thread thread_;
    std::atomic<bool> stop_{false};
    std::atomic<int> clients_{0};

    std::mutex mutex_;
    std::uint64_t tip_version_ = 0, target_version_ = 0, frame_version_ = 0;
    Bytes tip_bytes_, target_bytes_, frame_bytes_;  // packed once, sent to every client
};

}  // namespace needlesteer::link
