#include "hw/link/remote_rig.h"

#include <array>
#include <cmath>

#include "hw/link/device_names.h"
#include "hw/link/message_writer.h"
#include "hw/link/telemetry_codec.h"

namespace needlesteer::link {

namespace {

constexpr std::size_t kMaxRefusalsKept = 100;
constexpr int kSendTimeoutMs = 200;

ReaderPolicy consolePolicy() {
    ReaderPolicy policy;
    policy.accepted = {MessageKind::String, MessageKind::Status, MessageKind::Transform,
                       MessageKind::Sensor};
    policy.max_string_bytes = 32 * 1024;
    return policy;
}

std::optional<ControllerStatus> parseControllerStatus(const StatusBody& body) {
    ControllerStatus s;
    s.code = body.code;
    s.fault_flags = static_cast<std::uint32_t>(body.subcode);
    s.shutting_down = body.code == static_cast<int>(StatusCode::ShutDown);
    const nlohmann::json text = nlohmann::json::parse(body.text, nullptr, false);
    if (text.is_discarded() || !text.is_object() || !text.contains("state") ||
        !text["state"].is_string()) {
        return std::nullopt;
    }
    const auto state = controllerStateFromString(text["state"].get<std::string>());
    if (!state) {
        return std::nullopt;
    }
    s.state = *state;
    if (text.contains("reason") && text["reason"].is_string()) {
        s.reason = text["reason"].get<std::string>();
    }
    if (text.contains("depth_mm") && text["depth_mm"].is_number()) {
        s.depth_mm = text["depth_mm"].get<double>();
    }
    if (text.contains("fault") && text["fault"].is_string()) {
        s.fault = text["fault"].get<std::string>();
    }
    if (text.contains("plan_id") && text["plan_id"].is_number_unsigned()) {
        s.plan_id = text["plan_id"].get<std::uint64_t>();
    }
    return s;
}

}  // namespace

const char* toString(LinkState state) {
    switch (state) {
        case LinkState::Disconnected:
            return "disconnected";
        case LinkState::Connected:
            return "connected";
        case LinkState::Silent:
            return "silent";
    }
    return "?";
}

RemoteRig::RemoteRig(RemoteRigConfig config)
    : config_(std::move(config)), epoch_(std::chrono::steady_clock::now()) {}

RemoteRig::~RemoteRig() {
    disconnect();
}

double RemoteRig::now() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_).count();
}

bool RemoteRig::connect(std::string& error) {
    if (io_.joinable() && !connected_) {
        io_.join();  // the link failed earlier; its thread has ended
    }
    if (io_.joinable()) {
        error = "already connected to " + config_.endpoint.toString();
        return false;
    }
    auto connection = connectTcp(config_.endpoint, config_.connect_timeout_ms, error);
    if (!connection) {
        return false;
    }
    connection_ = std::move(*connection);
    reader_ = std::make_unique<MessageReader>(consolePolicy());
    heartbeat_ = HeartbeatTracker{};
    {
        std::lock_guard<std::mutex> lock(mutex_);
        outgoing_.clear();
        replies_.clear();
        status_.reset();
        round_trip_s_.reset();
        last_error_.clear();
    }

    const std::string id = std::to_string(next_id_++);
    const Bytes auth = encodeString(
        commandDevice(id),
        formatCommand(CommandName::Auth, {{"token", config_.token}, {"client", config_.client}}));
    if (!connection_.sendAll(auth.data(), auth.size(), config_.connect_timeout_ms)) {
        error = "cannot send auth to " + config_.endpoint.toString();
        connection_.close();
        return false;
    }
    const double deadline = now() + config_.connect_timeout_ms / 1000.0;
    std::string refusal;
    std::array<std::uint8_t, 16 * 1024> buffer{};
    while (now() < deadline) {
        if (!connection_.waitReadable(10)) {
            continue;
        }
        std::size_t received = 0;
        const auto read = connection_.receiveSome(buffer.data(), buffer.size(), received);
        if (read == TcpConnection::ReadStatus::WouldBlock) {
            continue;
        }
        if (read != TcpConnection::ReadStatus::Data) {
            error = "the controller closed the connection" +
                    (refusal.empty() ? std::string() : ": " + refusal);
            connection_.close();
            return false;
        }
        reader_->feed(buffer.data(), received);
        for (ReadResult r = reader_->next(); r.kind != ReadResult::Kind::None;
             r = reader_->next()) {
            if (r.kind == ReadResult::Kind::Fatal) {
                error = "the controller's stream cannot be read: " + r.reason;
                connection_.close();
                return false;
            }
            if (r.kind != ReadResult::Kind::Message) {
                continue;
            }
            const DecodedMessage& m = r.message;
            if (m.kind == MessageKind::Status && m.device == device::kRefused) {
                refusal = m.status.text;
                continue;
            }
            const auto ack = m.kind == MessageKind::String ? ackId(m.device) : std::nullopt;
            if (!ack || *ack != id) {
                handle(m, now());  // e.g. the first Controller status right after the ACK
                continue;
            }
            std::string parse_error;
            const auto reply = parseReply(id, m.text, parse_error);
            if (!reply || !reply->ok) {
                error = "the controller refused auth: " + (reply ? reply->reason : parse_error);
                connection_.close();
                return false;
            }
            {
                std::lock_guard<std::mutex> lock(mutex_);
                info_ = reply->details;
                last_valid_ = now();
            }
            connected_ = true;
            stop_ = false;
            // Messages that arrived with the ACK are still in the reader; the I/O thread
            // takes them first.
            io_ = std::thread([this] { ioLoop(); });
            return true;
        }
    }
    error = "no auth reply from " + config_.endpoint.toString() + " within " +
            std::to_string(config_.connect_timeout_ms) + " ms" +
            (refusal.empty() ? std::string() : ": " + refusal);
    connection_.close();
    return false;
}

void RemoteRig::disconnect() {
    stop_ = true;
    if (io_.joinable()) {
        io_.join();
    }
    connection_.close();
    connected_ = false;
    replied_.notify_all();
}

void RemoteRig::fail(const std::string& why) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        last_error_ = why;
    }
    connected_ = false;
    connection_.close();
    replied_.notify_all();
}

void RemoteRig::enqueue(std::vector<std::uint8_t> bytes) {
    std::lock_guard<std::mutex> lock(mutex_);
    outgoing_.push_back(std::move(bytes));
}

std::string RemoteRig::send(CommandName name, const nlohmann::json& arguments) {
    const std::string id = std::to_string(next_id_++);
    enqueue(encodeString(commandDevice(id), formatCommand(name, arguments)));
    return id;
}

std::string RemoteRig::sendSchedule(const DutyCycleSchedule& schedule) {
    return send(CommandName::SetSchedule, {{"schedule", scheduleToJson(schedule)}});
}

std::optional<CommandReply> RemoteRig::call(CommandName name, const nlohmann::json& arguments,
                                            double timeout_s) {
    const std::string id = send(name, arguments);
    std::unique_lock<std::mutex> lock(mutex_);
    std::optional<CommandReply> found;
    replied_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
        for (auto it = replies_.begin(); it != replies_.end(); ++it) {
            if (it->id == id) {
                found = *it;
                replies_.erase(it);
                return true;
            }
        }
        return !connected_.load();
    });
    return found;
}

bool RemoteRig::start(const DutyCycleSchedule& schedule, std::string& error, double timeout_s) {
    for (const bool loading : {true, false}) {
        const auto reply = loading ? call(CommandName::SetSchedule,
                                          {{"schedule", scheduleToJson(schedule)}}, timeout_s)
                                   : call(CommandName::Start, {}, timeout_s);
        if (!reply) {
            error = std::string("no answer from the controller to ") +
                    (loading ? "set_schedule" : "start") + " (link " + toString(linkState()) + ")";
            return false;
        }
        if (!reply->ok) {
            error = "the controller refused " + reply->name + ": " + reply->reason;
            return false;
        }
    }
    return true;
}

void RemoteRig::correctTip(const Configuration& tip, double depth_mm) {
    TipCorrection c;
    c.x_mm = tip.position.x();
    c.y_mm = tip.position.y();
    c.angle_rad = tip.angle_rad;
    c.depth_mm = depth_mm;
    send(CommandName::CorrectTip, tipCorrectionToJson(c));
}

bool RemoteRig::insertionComplete() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return status_ && status_->state == ControllerState::Finished;
}

std::vector<CommandReply> RemoteRig::takeReplies() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<CommandReply> out(replies_.begin(), replies_.end());
    replies_.clear();
    return out;
}

std::size_t RemoteRig::drainTelemetry(std::vector<TelemetrySample>& out) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::size_t n = telemetry_.size();
    out.insert(out.end(), telemetry_.begin(), telemetry_.end());
    telemetry_.clear();
    return n;
}

std::optional<ControllerStatus> RemoteRig::status() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return status_;
}

std::optional<Configuration> RemoteRig::needleTip() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return tip_;
}

std::optional<Eigen::Matrix4d> RemoteRig::endEffectorPose() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return end_effector_;
}

nlohmann::json RemoteRig::controllerInfo() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return info_;
}

std::vector<std::string> RemoteRig::takeRefusals() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> out;
    out.swap(refusals_);
    return out;
}

LinkState RemoteRig::linkState() const {
    if (!connected_) {
        return LinkState::Disconnected;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    return now() - last_valid_ > config_.link_timeout_s ? LinkState::Silent : LinkState::Connected;
}

std::optional<double> RemoteRig::latencyMs() const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!round_trip_s_) {
        return std::nullopt;
    }
    return *round_trip_s_ * 500.0;
}

std::string RemoteRig::lastError() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_error_;
}

void RemoteRig::handle(const DecodedMessage& m, double t) {
    bool valid = true;
    std::lock_guard<std::mutex> lock(mutex_);
    switch (m.kind) {
        case MessageKind::String: {
            const auto id = ackId(m.device);
            std::string error;
            const auto reply = id ? parseReply(*id, m.text, error) : std::nullopt;
            if (!reply) {
                valid = false;
                break;
            }
            replies_.push_back(*reply);
            replied_.notify_all();
            break;
        }
        case MessageKind::Status:
            if (m.device == device::kHeartbeat) {
                const auto beat = heartbeatFromStatus(m.status);
                valid = beat.has_value();
                if (beat) {
                    if (const auto rtt = heartbeat_.onPeerHeartbeat(*beat, t)) {
                        round_trip_s_ = rtt;
                    }
                }
            } else if (m.device == device::kController) {
                auto parsed = parseControllerStatus(m.status);
                valid = parsed.has_value();
                if (parsed) {
                    status_ = std::move(parsed);
                }
            } else if (m.device == device::kRefused) {
                if (refusals_.size() < kMaxRefusalsKept) {
                    refusals_.push_back(m.status.text);
                }
            } else {
                valid = false;
            }
            break;
        case MessageKind::Sensor: {
            std::string error;
            const auto sample =
                m.device == device::kTelemetry ? decodeTelemetry(m.values, error) : std::nullopt;
            valid = sample.has_value();
            if (sample) {
                if (telemetry_.size() >= config_.telemetry_capacity) {
                    telemetry_.pop_front();  // the GUI fell behind: the oldest goes
                }
                telemetry_.push_back(*sample);
            }
            break;
        }
        case MessageKind::Transform:
            if (m.device == device::kNeedleTip) {
                Configuration q;
                q.position = {m.transform(0, 3), m.transform(1, 3)};
                q.angle_rad = std::atan2(m.transform(1, 0), m.transform(0, 0));
                tip_ = q;
            } else if (m.device == device::kEndEffector) {
                end_effector_ = m.transform;
            } else {
                valid = false;
            }
            break;
        default:
            valid = false;
            break;
    }
    if (valid) {
        last_valid_ = t;
    }
}

void RemoteRig::ioLoop() {
    std::array<std::uint8_t, 16 * 1024> buffer{};
    while (!stop_.load()) {
        // Messages that arrived together with the auth reply come out first.
        for (ReadResult r = reader_->next(); r.kind != ReadResult::Kind::None;
             r = reader_->next()) {
            if (r.kind == ReadResult::Kind::Fatal) {
                fail("the controller's stream cannot be read: " + r.reason);
                return;
            }
            if (r.kind == ReadResult::Kind::Message) {
                handle(r.message, now());
            }
        }
        connection_.waitReadable(5);
        for (int round = 0; round < 16; ++round) {
            std::size_t received = 0;
            const auto read = connection_.receiveSome(buffer.data(), buffer.size(), received);
            if (read == TcpConnection::ReadStatus::WouldBlock) {
                break;
            }
            if (read != TcpConnection::ReadStatus::Data) {
                fail("the controller closed the connection");
                return;
            }
            reader_->feed(buffer.data(), received);
            break;  // decode before reading more
        }
        const double t = now();
        if (heartbeat_.due(t)) {
            Heartbeat beat;
            {
                std::lock_guard<std::mutex> lock(mutex_);
                beat = heartbeat_.makeNext(t);
            }
            enqueue(encodeStatus(device::kHeartbeat, toStatus(beat)));
        }
        std::deque<std::vector<std::uint8_t>> out;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            out.swap(outgoing_);
        }
        for (const auto& bytes : out) {
            if (!connection_.sendAll(bytes.data(), bytes.size(), kSendTimeoutMs)) {
                fail("the controller does not take messages");
                return;
            }
        }
    }
}

}  // namespace needlesteer::link
