#include "hw/link/controller_state.h"

namespace needlesteer::link {

namespace {
constexpr ControllerState kAll[] = {ControllerState::Idle,     ControllerState::Ready,
                                    ControllerState::Running,  ControllerState::Paused,
                                    ControllerState::LinkLost, ControllerState::Stopped,
                                    ControllerState::Finished, ControllerState::Fault};
}

const char* toString(ControllerState state) {
    switch (state) {
        case ControllerState::Idle:
            return "IDLE";
        case ControllerState::Ready:
            return "READY";
        case ControllerState::Running:
            return "RUNNING";
        case ControllerState::Paused:
            return "PAUSED";
        case ControllerState::LinkLost:
            return "LINK_LOST";
        case ControllerState::Stopped:
            return "STOPPED";
        case ControllerState::Finished:
            return "FINISHED";
        case ControllerState::Fault:
            return "FAULT";
    }
    return "?";
}

std::optional<ControllerState> controllerStateFromString(const std::string& name) {
    for (const ControllerState s : kAll) {
        if (name == toString(s)) {
            return s;
        }
    }
    return std::nullopt;
}

StatusCode statusCodeOf(ControllerState state) {
    switch (state) {
        case ControllerState::Idle:
            return StatusCode::NotReady;
        case ControllerState::LinkLost:
            return StatusCode::TimeOut;
        case ControllerState::Fault:
            return StatusCode::HardwareFailure;
        default:
            return StatusCode::Ok;
    }
}

}  // namespace needlesteer::link
