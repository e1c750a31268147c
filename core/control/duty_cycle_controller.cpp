#include "core/control/duty_cycle_controller.h"

#include <algorithm>
#include <cmath>

#include "core/common/angles.h"

namespace needlesteer {
namespace {

constexpr double kTwoPi = 2.0 * kPi;
// A DC at or below this is pure insertion (a period T_rot / DC beyond any insertion).
constexpr double kPureInsertionDc = 1e-9;

// x mod 2 pi, in [0, 2 pi).
double positiveAngle(double x) {
    double a = std::fmod(x, kTwoPi);
    if (a < 0.0) {
        a += kTwoPi;
    }
    return a;
}

}  // namespace

DutyCycleController::DutyCycleController(const DutyCycleConfig& config) : config_(config) {}

double DutyCycleController::fullTurnPeriodS() const {
    return kTwoPi * std::max(1, config_.turns_per_cycle) / config_.omega_ref_rad_s;
}

void DutyCycleController::reset(double joint6_measured, int direction) {
    direction_ = direction < 0 ? -1 : 1;
    joint6_command_ = joint6_measured;
    joint6_plus_ = joint6_measured - (direction_ < 0 ? kPi : 0.0) + config_.bevel_roll_rad;
    // The first turn, to the rolled bevel, goes the short way: a negative roll spins back.
    spin_sign_ = config_.bevel_roll_rad < 0.0 ? -1 : 1;
    roll_pending_ = config_.bevel_roll_rad != 0.0;
    running_ = false;
    faults_ = 0;
    complete_ = false;
    state_ = DutyCycleState::Stop;
    transition_count_ = 0;
}

void DutyCycleController::resync(double joint6_measured) {
    joint6_command_ = joint6_measured;
    direction_ = std::cos(joint6_measured - joint6_plus_) >= 0.0 ? 1 : -1;
    running_ = false;
    faults_ = 0;
    state_ = DutyCycleState::Stop;
    transition_count_ = 0;
}

void DutyCycleController::setSchedule(const DutyCycleSchedule& schedule) {
    schedule_ = schedule;
}

void DutyCycleController::stop() {
    running_ = false;
    transition_count_ = 0;
    if (state_ != DutyCycleState::Stop) {
        enter(DutyCycleState::Stop, 0.0);
    }
}

void DutyCycleController::enter(DutyCycleState next, double offset_s) {
    if (transition_count_ < kMaxTransitionsPerUpdate) {
        transitions_[static_cast<std::size_t>(transition_count_++)] = {state_, next, offset_s};
    }
    state_ = next;
}

double DutyCycleController::bevelAngle(int direction) const {
    return joint6_plus_ + (direction < 0 ? kPi : 0.0);
}

bool DutyCycleController::beginCycle(double depth_mm) {
    const DutyCycleSegment* segment = schedule_.at(depth_mm);
    if (segment == nullptr || depth_mm >= schedule_.endDepthMm()) {
        complete_ = segment != nullptr;
        return false;
    }
    double dc = std::clamp(segment->duty_cycle, 0.0, 1.0);
    if (dc < config_.min_spinning_dc) {
        dc = 0.0;  // see DutyCycleConfig::min_spinning_dc
    }
    const int direction = segment->direction < 0 ? -1 : 1;
    const bool spins = dc > kPureInsertionDc;
    const double full_turn = kTwoPi * std::max(1, config_.turns_per_cycle);

    // The turn of this cycle, spinning with `sign`: first to the bevel angle of the wanted
    // side (none when already there, a half turn when the side inverts), then the remaining
    // whole turns of the 2 pi n a spinning cycle makes.
    const double target_bevel = bevelAngle(direction);
    const auto turnFor = [&](int sign) {
        double to_bevel = positiveAngle(sign * (target_bevel - joint6_command_));
        // Within the tolerance joint 6 is at the bevel angle already -- unless this is the
        // first turn to a rolled bevel, however small the roll.
        if (!roll_pending_ && (to_bevel < config_.turn_tolerance_rad ||
                               to_bevel > kTwoPi - config_.turn_tolerance_rad)) {
            to_bevel = 0.0;
        }
        if (!spins) {
            return to_bevel;
        }
        const double whole_turns = to_bevel > 0.0 ? full_turn - kTwoPi : full_turn;
        return to_bevel + whole_turns;
    };
    const auto fits = [&](double target) {
        return target >= config_.joint6_lower_rad + config_.joint6_margin_rad &&
               target <= config_.joint6_upper_rad - config_.joint6_margin_rad;
    };
    double turn = turnFor(spin_sign_);
    if (!fits(joint6_command_ + spin_sign_ * turn)) {
        spin_sign_ = -spin_sign_;  // joint 6 cannot turn further this way: turn back
        turn = turnFor(spin_sign_);
        if (!fits(joint6_command_ + spin_sign_ * turn)) {
            faults_ |= faultBit(Fault::JointLimit);
            return false;
        }
    }

    const double t_full = fullTurnPeriodS();
    duty_cycle_ = dc;
    direction_ = direction;
    nominal_period_s_ = spins ? t_full / dc : t_full;   // (1): T = T_rot / DC
    nu_mm_s_ = config_.delta_s_mm / nominal_period_s_;  // (3): nu = delta_s / T
    cycle_rotation_s_ = turn / config_.omega_ref_rad_s;
    // (1) with this cycle's turn: T_ins = T_rot (1 - DC) / DC, so a half-turn cycle keeps the DC.
    const double insertion_s = spins ? cycle_rotation_s_ * (1.0 - dc) / dc : nominal_period_s_;
    cycle_end_s_ = cycle_rotation_s_ + insertion_s;
    cycle_elapsed_s_ = 0.0;
    turn_target_ = joint6_command_ + spin_sign_ * turn;
    turn_wait_s_ = 0.0;
    roll_pending_ = false;
    return true;
}

DutyCycleOutput DutyCycleController::update(double dt, double depth_mm, double joint6_measured) {
    transition_count_ = 0;
    const double start_command = joint6_command_;
    double budget = dt > 0.0 && std::isfinite(dt) ? dt : 0.0;
    double nu_time = 0.0;  // integral of nu over the update, mm

    if (state_ == DutyCycleState::Stop && running_ && faults_ == 0 && !schedule_.empty() &&
        depth_mm < schedule_.endDepthMm()) {
        complete_ = false;
        enter(DutyCycleState::Init, 0.0);
    }
    if (!schedule_.empty() && depth_mm >= schedule_.endDepthMm()) {
        // The plan's end is reached: stop at once, even in the middle of a cycle.
        complete_ = true;
        if (state_ != DutyCycleState::Stop) {
            enter(DutyCycleState::Stop, 0.0);
        }
    }

    for (int guard = 0; guard < 4 * kMaxTransitionsPerUpdate; ++guard) {
        const double offset = (dt > 0.0 ? dt : 0.0) - budget;
        if (state_ == DutyCycleState::Stop) {
            break;
        }
        if (state_ == DutyCycleState::Init) {
            if (!running_ || faults_ != 0 || !beginCycle(depth_mm)) {
                enter(DutyCycleState::Stop, offset);
                break;
            }
            enter(cycle_rotation_s_ > 0.0 ? DutyCycleState::RotIns : DutyCycleState::Ins, offset);
            continue;
        }
        if (budget <= 0.0) {
            break;
        }
        if (state_ == DutyCycleState::RotIns) {
            const double remaining = std::abs(turn_target_ - joint6_command_);
            if (remaining > 0.0) {
                const double needed = remaining / config_.omega_ref_rad_s;
                const double piece = std::min(budget, needed);
                joint6_command_ =
                    piece >= needed
                        ? turn_target_
                        : joint6_command_ + spin_sign_ * config_.omega_ref_rad_s * piece;
                cycle_elapsed_s_ += piece;
                nu_time += nu_mm_s_ * piece;
                budget -= piece;
                continue;
            }
            // Fig. 5: the turn must show on joint 6 before INS.
            if (std::abs(joint6_measured - turn_target_) <= config_.turn_tolerance_rad) {
                enter(cycle_end_s_ > cycle_elapsed_s_ ? DutyCycleState::Ins : DutyCycleState::Init,
                      offset);
                continue;
            }
            turn_wait_s_ += budget;
            cycle_elapsed_s_ += budget;
            nu_time += nu_mm_s_ * budget;
            budget = 0.0;
            if (turn_wait_s_ > config_.turn_timeout_s) {
                faults_ |= faultBit(Fault::SpinIncomplete);
                enter(DutyCycleState::Stop, dt);
            }
            break;
        }
        // INS: until the cycle's period ends.
        const double left = std::max(0.0, cycle_end_s_ - cycle_elapsed_s_);
        if (left <= budget) {
            cycle_elapsed_s_ += left;
            nu_time += nu_mm_s_ * left;
            budget -= left;
            enter(DutyCycleState::Init, offset + left);
            continue;
        }
        cycle_elapsed_s_ += budget;
        nu_time += nu_mm_s_ * budget;
        budget = 0.0;
    }

    DutyCycleOutput out;
    out.state = state_;
    out.joint6_command = joint6_command_;
    out.omega_rad_s = dt > 0.0 ? (joint6_command_ - start_command) / dt : 0.0;
    out.nu_mm_s = dt > 0.0 ? nu_time / dt : 0.0;
    out.duty_cycle = duty_cycle_;
    out.direction = direction_;
    out.faults = faults_;
    out.complete = complete_;
    return out;
}

}  // namespace needlesteer
