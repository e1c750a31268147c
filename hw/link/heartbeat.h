#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "hw/link/message_types.h"

// Liveness of the link: each side sends a STATUS "Heartbeat" at 4 Hz and treats
// the peer as silent when no valid message has arrived for 0.5 s. A heartbeat also echoes
// the last sequence number heard from the peer and how long ago it arrived, so that either
// side measures the round trip without an extra message (as NTP does):
//     round trip = (now - time our heartbeat `echo` left) - hold.
namespace needlesteer::link {

inline constexpr double kHeartbeatPeriodS = 0.25;  // 4 Hz
inline constexpr double kLinkTimeoutS = 0.5;

struct Heartbeat {
    std::uint64_t seq = 0;   // the sender's counter (STATUS subcode)
    std::int64_t echo = -1;  // the last seq heard from the peer, -1 before any
    double hold_s = 0.0;     // time between hearing `echo` and sending this
};

StatusBody toStatus(const Heartbeat& heartbeat);
// Nullopt when the STATUS is not a well-formed heartbeat.
std::optional<Heartbeat> heartbeatFromStatus(const StatusBody& status);

// One side's heartbeat bookkeeping; time is passed in (seconds, any monotonic origin), so
// tests step it deterministically.
class HeartbeatTracker {
  public:
    // Whether a heartbeat is due at `now` (first one at once, then every period).
    bool due(double now) const { return !sent_any_ || now - last_sent_ >= kHeartbeatPeriodS; }
    // Makes the next heartbeat and remembers when it left.
    Heartbeat makeNext(double now);
    // Takes the peer's heartbeat; returns the round trip it lets us measure, if any.
    std::optional<double> onPeerHeartbeat(const Heartbeat& peer, double now);

    std::optional<double> lastRoundTripS() const { return round_trip_; }

  private:
    static constexpr std::size_t kRemembered = 32;
    std::array<double, kRemembered> sent_at_{};
    std::uint64_t next_seq_ = 1;
    bool sent_any_ = false;
    double last_sent_ = 0.0;
    std::int64_t peer_seq_ = -1;
    double peer_heard_at_ = 0.0;
    std::optional<double> round_trip_;
};

}  // namespace needlesteer::link
