#pragma once

// The device names of the controller link (docs/controller-protocol.md lists every
// message). Commands and their answers are named CMD_<id> and ACK_<id>, as OpenIGTLink
// robot systems do; the rest have one fixed name each.
namespace needlesteer::link::device {

inline constexpr const char* kCommandPrefix = "CMD_";
inline constexpr const char* kAckPrefix = "ACK_";
inline constexpr const char* kController = "Controller";    // STATUS: state and faults
inline constexpr const char* kHeartbeat = "Heartbeat";      // STATUS: liveness, both ways
inline constexpr const char* kRefused = "Refused";          // STATUS: a message was refused
inline constexpr const char* kTelemetry = "Telemetry";      // SENSOR: decimated samples
inline constexpr const char* kNeedleTip = "NeedleTip";      // TRANSFORM: model tip, plane frame
inline constexpr const char* kEndEffector = "EndEffector";  // TRANSFORM: base to end effector
inline constexpr const char* kTarget = "Target";            // POINT: planned target (Slicer)
inline constexpr const char* kFrame = "Frame";              // IMAGE: rectified frame (Slicer)

}  // namespace needlesteer::link::device
