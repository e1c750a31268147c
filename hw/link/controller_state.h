#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "hw/link/message_types.h"

// The controller's operating state as the link reports it (STATUS "Controller"). It wraps
// the duty-cycle state machine of Fig. 5: while Running the control thread cycles
// INIT -> ROT+INS -> INS; in every other state the FSM is in STOP and the robot holds.
namespace needlesteer::link {

enum class ControllerState : std::uint8_t {
    Idle,      // no schedule loaded
    Ready,     // a schedule is loaded; `start` begins the insertion
    Running,   // inserting along the schedule
    Paused,    // held by the operator; `resume` goes on
    LinkLost,  // held because the console went silent or away; only `resume` goes on
    Stopped,   // held by `stop`; only `reset` leaves it
    Finished,  // the schedule's end depth was reached; the robot holds
    Fault,     // held because the rig reported a fault; only `reset` leaves it
};

const char* toString(ControllerState state);  // "IDLE", "READY", ...
std::optional<ControllerState> controllerStateFromString(const std::string& name);

// The OpenIGTLink STATUS code that stands for the state: NOT_READY before a schedule,
// TIME_OUT when the link was lost, HARDWARE_FAILURE on a rig fault, OK otherwise.
StatusCode statusCodeOf(ControllerState state);

// True in the states where the robot may move.
inline bool isMoving(ControllerState state) {
    return state == ControllerState::Running;
}

}  // namespace needlesteer::link
