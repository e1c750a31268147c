#include "hw/link/heartbeat.h"

#include <cmath>

#include <nlohmann/json.hpp>

namespace needlesteer::link {

StatusBody toStatus(const Heartbeat& heartbeat) {
    StatusBody status;
    status.code = static_cast<int>(StatusCode::Ok);
    status.subcode = static_cast<std::int64_t>(heartbeat.seq);
    status.error_name = "HEARTBEAT";
    status.text = nlohmann::json{{"echo", heartbeat.echo}, {"hold_s", heartbeat.hold_s}}.dump();
    return status;
}

std::optional<Heartbeat> heartbeatFromStatus(const StatusBody& status) {
    if (status.code != static_cast<int>(StatusCode::Ok) || status.subcode < 0) {
        return std::nullopt;
    }
    const nlohmann::json body = nlohmann::json::parse(status.text, nullptr, false);
    if (body.is_discarded() || !body.is_object() || !body.contains("echo") ||
        !body["echo"].is_number_integer() || !body.contains("hold_s") ||
        !body["hold_s"].is_number()) {
        return std::nullopt;
    }
    Heartbeat h;
    h.seq = static_cast<std::uint64_t>(status.subcode);
    h.echo = body["echo"].get<std::int64_t>();
    h.hold_s = body["hold_s"].get<double>();
    if (!std::isfinite(h.hold_s) || h.hold_s < 0.0 || h.echo < -1) {
        return std::nullopt;
    }
    return h;
}

Heartbeat HeartbeatTracker::makeNext(double now) {
    Heartbeat h;
    h.seq = next_seq_++;
    h.echo = peer_seq_;
    h.hold_s = peer_seq_ >= 0 ? std::max(0.0, now - peer_heard_at_) : 0.0;
    sent_at_[h.seq % kRemembered] = now;
    sent_any_ = true;
    last_sent_ = now;
    return h;
}

std::optional<double> HeartbeatTracker::onPeerHeartbeat(const Heartbeat& peer, double now) {
    peer_seq_ = static_cast<std::int64_t>(peer.seq);
    peer_heard_at_ = now;
    // Only an echo of one of our recent heartbeats measures anything.
    if (peer.echo < 1 || static_cast<std::uint64_t>(peer.echo) >= next_seq_ ||
        next_seq_ - static_cast<std::uint64_t>(peer.echo) > kRemembered) {
        return std::nullopt;
    }
    const double rtt =
        now - sent_at_[static_cast<std::uint64_t>(peer.echo) % kRemembered] - peer.hold_s;
    if (rtt < 0.0) {
        return std::nullopt;  // clocks are per side; a negative round trip is a bad echo
    }
    round_trip_ = rtt;
    return rtt;
}

}  // namespace needlesteer::link
