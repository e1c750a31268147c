#include "hw/link/slicer_server.h"

#include <poll.h>

#include <algorithm>
#include <array>
#include <chrono>

#include "hw/link/device_names.h"
#include "hw/link/message_reader.h"
#include "hw/link/message_writer.h"

namespace needlesteer::link {

struct SlicerServer::Client {
    TcpConnection connection;
    MessageReader reader;
    std::uint64_t tip_sent = 0, target_sent = 0, frame_sent = 0;
    double last_frame_s = -1e9;

    explicit Client(TcpConnection c, ReaderPolicy policy)
        : connection(std::move(c)), reader(std::move(policy)) {}
};

namespace {

// Slicer may speak OpenIGTLink 3 (header version 2) and send what it likes; the server
// reads it only to keep the stream framed.
ReaderPolicy skipEverything() {
    ReaderPolicy policy;
    policy.allow_header_version_2 = true;
    policy.max_skipped_body = 1024 * 1024;
    return policy;
}

}  // namespace

SlicerServer::SlicerServer(SlicerServerConfig config) : config_(std::move(config)) {}

SlicerServer::~SlicerServer() {
    stop();
}

bool SlicerServer::start(std::string& error) {
    if (thread_.joinable()) {
        error = "the Slicer server already runs on port " + std::to_string(port_);
        return false;
    }
    if (!listener_.listen(config_.listen, error)) {
        return false;
    }
    port_ = listener_.port();
    stop_ = false;
    thread_ = std::thread([this] { loop(); });
    return true;
}

void SlicerServer::stop() {
    stop_ = true;
    if (thread_.joinable()) {
        thread_.join();
    }
    listener_.close();
}

void SlicerServer::publishTip(const Configuration& tip) {
    Bytes bytes = encodeTransform(device::kNeedleTip, tipPoseRas(tip));
    std::lock_guard<std::mutex> lock(mutex_);
    tip_bytes_ = std::move(bytes);
    ++tip_version_;
}

void SlicerServer::publishTarget(const Eigen::Vector2d& target_mm, double radius_mm) {
    PointElement target;
    target.name = "Target";
    target.group = "Planning";
    target.rgba = {255, 64, 64, 255};
    target.position = pointRas(target_mm).cast<float>();
    target.radius = static_cast<float>(radius_mm);
    Bytes bytes = encodePoints(device::kTarget, {target});
    std::lock_guard<std::mutex> lock(mutex_);
    target_bytes_ = std::move(bytes);
    ++target_version_;
}

void SlicerServer::publishFrame(const PlaneFrame& frame) {
    Bytes bytes = encodeImage(device::kFrame, toImage(frame));
    std::lock_guard<std::mutex> lock(mutex_);
    frame_bytes_ = std::move(bytes);
    ++frame_version_;
}

void SlicerServer::sendNews(Client& client, double now) {
    // Copies of the newest messages, taken under the lock and sent outside it.
    Bytes tip, target, frame;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (tip_version_ != client.tip_sent) {
            tip = tip_bytes_;
            client.tip_sent = tip_version_;
        }
        if (target_version_ != client.target_sent) {
            target = target_bytes_;
            client.target_sent = target_version_;
        }
        if (frame_version_ != client.frame_sent &&
            now - client.last_frame_s >= 1.0 / config_.max_frame_rate_hz) {
            frame = frame_bytes_;
            client.frame_sent = frame_version_;
            client.last_frame_s = now;
        }
    }
    for (const Bytes* bytes : {&target, &tip, &frame}) {
        if (!bytes->empty() &&
            !client.connection.sendAll(bytes->data(), bytes->size(), config_.send_timeout_ms)) {
            client.connection.close();
            return;
        }
    }
}

void SlicerServer::loop() {
    std::vector<std::unique_ptr<Client>> clients;
    std::array<std::uint8_t, 16 * 1024> buffer{};
    const auto epoch = std::chrono::steady_clock::now();
    while (!stop_.load()) {
        std::vector<pollfd> fds;
        fds.push_back({listener_.fd(), POLLIN, 0});
        for (const auto& c : clients) {
            fds.push_back({c->connection.fd(), POLLIN, 0});
        }
        ::poll(fds.data(), fds.size(), 10);
        if (fds[0].revents & POLLIN) {
            while (auto incoming = listener_.accept()) {
                if (static_cast<int>(clients.size()) < config_.max_clients) {
                    clients.push_back(
                        std::make_unique<Client>(std::move(*incoming), skipEverything()));
                }
            }
        }
        for (std::size_t i = 0; i < clients.size(); ++i) {
            Client& c = *clients[i];
            if (i + 1 < fds.size() && (fds[i + 1].revents & (POLLIN | POLLHUP | POLLERR))) {
                std::size_t n = 0;
                const auto status = c.connection.receiveSome(buffer.data(), buffer.size(), n);
                if (status == TcpConnection::ReadStatus::Data) {
                    c.reader.feed(buffer.data(), n);
                    for (ReadResult r = c.reader.next(); r.kind != ReadResult::Kind::None;
                         r = c.reader.next()) {
                        if (r.kind == ReadResult::Kind::Fatal) {
                            c.connection.close();
                            break;
                        }
                    }
                } else if (status != TcpConnection::ReadStatus::WouldBlock) {
                    c.connection.close();
                }
            }
            if (c.connection.isOpen()) {
                sendNews(c, std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch)
                                .count());
            }
        }
        clients.erase(std::remove_if(clients.begin(), clients.end(),
                                     [](const auto& c) { return !c->connection.isOpen(); }),
                      clients.end());
        clients_ = static_cast<int>(clients.size());
    }
    clients_ = 0;
}

}  // namespace needlesteer::link
