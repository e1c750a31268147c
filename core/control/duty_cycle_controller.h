#pragma once

#include <array>
#include <cstdint>

#include "core/control/duty_cycle_schedule.h"
#include "core/control/faults.h"
#include "core/control/telemetry.h"

// The duty-cycle control of section V-A: the state machine of Fig. 5 that alternates spin
// omega = omega_ref and omega = 0 on joint 6 and sets the insertion velocity nu for the
// insertion control (joints 1-5).
//
// One duty cycle: INIT reads the DC reference at the current insertion depth; ROT+INS spins
// joint 6 at omega_ref while inserting, for a full turn -- 2 pi n, so T_rot = 2 pi n / omega_ref
// -- or, when the bevel side inverts, for the half turn that flips the bevel (2 pi n - pi);
// INS inserts without spin for T_ins, from (1): T_ins = T_rot (1 - DC) / DC. The insertion
// velocity is (3): nu = delta_s / T with the nominal period T = T_rot / DC, constant over the
// cycle. Before INS, the measured joint 6 angle must show the turn complete (within a
// tolerance); the wait counts against T_ins so the period stays T, and a turn not complete
// within a timeout is a fault. DC = 1 spins for the whole cycle (no INS); DC = 0 is pure
// insertion, for which (1) gives no period: the cycle then lasts T = T_rot (nu = delta_s /
// T_rot, the DC = 1 speed). A small DC makes the cycle long and the insertion slow
// (nu = delta_s DC / T_rot): that is (3).
//
// Joint 6 of the Viper turns +-360 deg only, so the spin cannot go on in one direction: when a
// turn would take joint 6 beyond its range (minus a margin), that turn spins the other way.
// A full turn either way leaves the bevel where it was and averages the curvature out alike.
//
// Time is the measured dt of every update, and a state boundary inside an update is placed
// exactly within it (the time left over runs in the next state), so the cycle timing does not
// drift with the control rate. Nothing here allocates.
namespace needlesteer {

struct DutyCycleConfig {
    double omega_ref_rad_s = 6.283185307179586;  // 360 deg/s
    double delta_s_mm = 1.0;                     // insertion per cycle, (3)
    int turns_per_cycle = 1;                     // n
    double joint6_lower_rad = -6.283185307179586;
    double joint6_upper_rad = 6.283185307179586;
    double joint6_margin_rad = 0.08726646259971647;    // 5 deg kept from the joint 6 limits
    double turn_tolerance_rad = 0.017453292519943295;  // 1 deg: "turn complete"
    double turn_timeout_s = 0.5;  // wait after the commanded turn before SpinIncomplete
    // A DC below this runs as a pure insertion (DC = 0). By (1) and (3) a spinning cycle
    // lasts T = T_rot / DC, so a DC of 0.001 would insert at a thousandth of delta_s per T_rot
    // and the needle would all but stop; run as DC = 0 instead, the cycle curves at kappa_max
    // rather than kappa_max (1 - DC): at most this fraction of kappa_max too much, which the
    // feedback corrects, and the slowest insertion is min_spinning_dc delta_s / T_rot.
    double min_spinning_dc = 0.05;
    // The bevel alignment's roll (the rig's needle.bevel_roll_deg): the bevel sits this far
    // from the joint 6 angle it is reset at, so the bevel angle of side +1 is the reset angle
    // plus it, and the first cycle turns joint 6 to it (the short way) before anything else.
    double bevel_roll_rad = 0.0;
};

struct DutyCycleOutput {
    DutyCycleState state = DutyCycleState::Stop;
    double omega_rad_s = 0.0;     // spin actually commanded over the update (signed)
    double nu_mm_s = 0.0;         // insertion velocity, averaged over the update
    double joint6_command = 0.0;  // rad
    double duty_cycle = 0.0;      // DC of the cycle in force
    int direction = 1;            // bevel side the cycle steers to
    std::uint32_t faults = 0;     // SpinIncomplete, or JointLimit when no turn fits joint 6
    bool complete = false;        // the schedule's end depth has been reached
};

class DutyCycleController {
  public:
    struct Transition {
        DutyCycleState from = DutyCycleState::Stop;
        DutyCycleState to = DutyCycleState::Stop;
        double offset_s = 0.0;  // when, from the start of the update
    };
    static constexpr int kMaxTransitionsPerUpdate = 8;

    explicit DutyCycleController(const DutyCycleConfig& config);

    // STOP, joint 6 commanded where it is measured, the bevel on `direction`'s side. The
    // joint 6 angle of direction +1 (the calibrated bevel roll, plus bevel_roll_rad) is
    // remembered from here.
    void reset(double joint6_measured, int direction = 1);
    // After a fault: STOP, joint 6 commanded where it is measured, the bevel side recomputed
    // from the joint 6 angle and the calibrated roll (the next cycle realigns it).
    void resync(double joint6_measured);

    // Takes effect at the next INIT; trivially copied, no allocation.
    void setSchedule(const DutyCycleSchedule& schedule);
    const DutyCycleSchedule& schedule() const { return schedule_; }

    void start() { running_ = true; }
    void stop();
    bool running() const { return running_; }

    DutyCycleOutput update(double dt, double depth_mm, double joint6_measured);

    DutyCycleState state() const { return state_; }
    // The transitions of the last update, in order.
    int transitionCount() const { return transition_count_; }
    const Transition& transition(int i) const { return transitions_[static_cast<std::size_t>(i)]; }

    // Timing of the cycle in force (T_rot of this cycle's turn, T_ins, nominal T).
    double rotationPeriodS() const { return cycle_rotation_s_; }
    double insertionPeriodS() const { return cycle_end_s_ - cycle_rotation_s_; }
    double nominalPeriodS() const { return nominal_period_s_; }
    // Full-turn rotation period 2 pi n / omega_ref.
    double fullTurnPeriodS() const;
    int spinSign() const { return spin_sign_; }

  private:
    void enter(DutyCycleState next, double offset_s);
    bool beginCycle(double depth_mm);  // INIT; false when there is nothing to do (STOP)
    double bevelAngle(int direction) const;

    DutyCycleConfig config_;
    DutyCycleSchedule schedule_{};
    bool running_ = false;
    std::uint32_t faults_ = 0;
    bool complete_ = false;
    DutyCycleState state_ = DutyCycleState::Stop;

    double joint6_command_ = 0.0;
    double joint6_plus_ = 0.0;  // joint 6 angle with the bevel on side +1
    int direction_ = 1;         // side the bevel is on (after the current turn)
    int spin_sign_ = 1;
    bool roll_pending_ = false;  // the first turn to the rolled bevel is still to come

    // The cycle in force.
    double duty_cycle_ = 0.0;
    double nu_mm_s_ = 0.0;
    double nominal_period_s_ = 0.0;
    double cycle_rotation_s_ = 0.0;
    double cycle_end_s_ = 0.0;
    double cycle_elapsed_s_ = 0.0;
    double turn_target_ = 0.0;
    double turn_wait_s_ = 0.0;

    std::array<Transition, kMaxTransitionsPerUpdate> transitions_{};
    int transition_count_ = 0;
};

}  // namespace needlesteer
