#pragma once

#include <atomic>
#include <cstdint>

#include "hw/robot/robot_hardware.h"

// The lifecycle wrapper around a RobotHardware: it enforces the legal transitions
// (ros2_control's hardware component lifecycle) and refuses commands unless Active.
//
//   Unconfigured --configure--> Inactive --activate--> Active
//   Active --deactivate--> Inactive
//   any --fault or e-stop--> Error --recover--> Unconfigured
//
// A fault the hardware reports on read(), or an emergency stop, moves it to Error: writes are
// then refused, and only recover() (after the cause is gone) and configure/activate bring it
// back.
namespace needlesteer {

enum class LifecycleState : std::uint8_t { Unconfigured, Inactive, Active, Error };

inline const char* toString(LifecycleState s) {
    switch (s) {
        case LifecycleState::Unconfigured:
            return "unconfigured";
        case LifecycleState::Inactive:
            return "inactive";
        case LifecycleState::Active:
            return "active";
        case LifecycleState::Error:
            return "error";
    }
    return "?";
}

class Robot {
  public:
    explicit Robot(RobotHardware& hardware);

    // Owner thread. Each returns false (and leaves the state) when the transition is not legal
    // from the current state or the hardware refuses it (then Error).
    bool configure();
    bool activate();
    bool deactivate();
    bool recover();

    LifecycleState state() const { return state_.load(std::memory_order_acquire); }

    // Control thread. read() is allowed when Inactive or Active; write() and setCommand() only
    // when Active (false otherwise: nothing is sent).
    bool read(double t, double dt);
    bool write(double t, double dt);
    bool setCommand(const JointVector& command);
    const JointVector& positions() const { return hardware_.positions(); }
    // The hardware's faults, plus NotActive whenever the state is not Active.
    std::uint32_t faults() const;

    // Any thread.
    void emergencyStop() noexcept;
    RobotHardware& hardware() { return hardware_; }

  private:
    bool transition(LifecycleState from, LifecycleState to, bool (RobotHardware::*callback)());
    void enterError();

    RobotHardware& hardware_;
    std::atomic<LifecycleState> state_{LifecycleState::Unconfigured};
    bool initialised_ = false;
};

}  // namespace needlesteer
