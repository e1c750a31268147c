#include "hw/robot/robot.h"

namespace needlesteer {

Robot::Robot(RobotHardware& hardware) : hardware_(hardware) {}

bool Robot::transition(LifecycleState from, LifecycleState to, bool (RobotHardware::*callback)()) {
    if (state() != from) {
        return false;
    }
    if (!(hardware_.*callback)()) {
        enterError();
        return false;
    }
    state_.store(to, std::memory_order_release);
    return true;
}

bool Robot::configure() {
    if (!initialised_) {
        if (state() != LifecycleState::Unconfigured || !hardware_.onInit()) {
            return false;
        }
        initialised_ = true;
    }
    return transition(LifecycleState::Unconfigured, LifecycleState::Inactive,
                      &RobotHardware::onConfigure);
}

bool Robot::activate() {
    if (state() != LifecycleState::Inactive) {
        return false;
    }
    hardware_.commands() = RobotHardware::notCommanded();
    return transition(LifecycleState::Inactive, LifecycleState::Active, &RobotHardware::onActivate);
}

bool Robot::deactivate() {
    return transition(LifecycleState::Active, LifecycleState::Inactive,
                      &RobotHardware::onDeactivate);
}

bool Robot::recover() {
    if (state() != LifecycleState::Error) {
        return false;
    }
    if (hardware_.faults() != 0 || !hardware_.onError()) {
        return false;  // the cause is still there
    }
    state_.store(LifecycleState::Unconfigured, std::memory_order_release);
    return true;
}

void Robot::enterError() {
    if (state() != LifecycleState::Error) {
        state_.store(LifecycleState::Error, std::memory_order_release);
        hardware_.onError();
    }
}

bool Robot::read(double t, double dt) {
    const LifecycleState s = state();
    if (s != LifecycleState::Inactive && s != LifecycleState::Active &&
        s != LifecycleState::Error) {
        return false;
    }
    const bool ok = hardware_.read(t, dt);
    if ((!ok || hardware_.faults() != 0) && s != LifecycleState::Error) {
        enterError();
    }
    return ok;
}

bool Robot::write(double t, double dt) {
    if (state() != LifecycleState::Active) {
        return false;
    }
    return hardware_.write(t, dt);
}

bool Robot::setCommand(const JointVector& command) {
    if (state() != LifecycleState::Active) {
        return false;
    }
    hardware_.commands() = command;
    return true;
}

std::uint32_t Robot::faults() const {
    return hardware_.faults() |
           (state() == LifecycleState::Active ? 0U : robotFaultBit(RobotFault::NotActive));
}

void Robot::emergencyStop() noexcept {
    hardware_.emergencyStop();
    // The transition to Error happens on the control thread's next read(), which sees the
    // fault; here only the atomic hardware latch, safe from any thread.
}

}  // namespace needlesteer
