#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "app/sim/fault_injection.h"
#include "core/scenario/scenario.h"

// `needlesteer simulate`: the seed's experiment (section VI-B) in simulated time. The whole
// closed loop runs as it would on the rig: the simulated Viper with its servo dynamics and
// the needle in the scenario's simulated tissue, the steering cycle (duty-cycle FSM and
// insertion PID) at its control rate, the Arc-RRT and the adaptive replanning on every
// feedback, the scenario's events, and — for `tracking` — the simulated camera's frames
// rectified and tracked at the camera rate. The truth is read only to play the part of the
// world: to draw the camera image, to play the operator who looks at it, and to score.
namespace needlesteer::sim {

enum class FeedbackMode { None, Operator, Tracking };
const char* toString(FeedbackMode mode);
// Parses "none", "operator" or "tracking"; false otherwise.
bool parseFeedbackMode(const std::string& text, FeedbackMode* mode);

struct SimulationOptions {
    FeedbackMode feedback = FeedbackMode::None;
    std::uint64_t seed = 1;  // the simulation's random draws (tissue, clicks, camera noise)
    double control_rate_hz = 1000.0;
    double camera_fps = 30.0;
    bool realtime = false;  // pace the loop to the wall clock
    // A hard stop, reported, should the insertion never end. Generous: at small duty cycles
    // (3) makes the insertion slow (nu = delta_s DC / T_rot), an hour for a 120 mm arc near
    // kappa_max.
    double max_sim_time_s = 4 * 3600;
    bool keep_traces = false;  // fill the per-millimetre traces of the result
    // While no path from the tip is found and the last plan, followed from the believed tip,
    // would reach an obstacle or the border within 3 mm: replan once more, then stop the
    // insertion ("stopped: no collision-free path from the tip"), as the console does
    // (`--stop-without-safe-path`). Off by default: on narrow-gap it also stops runs that later
    // replans would have saved (2 of 20 with tracking), see docs/results.md.
    bool stop_without_safe_path = false;
    // When set, the run is recorded as a session to this file (simulation_recording.h).
    std::string record_file;
    // Tracking: the camera delivers a frame every 1/camera_fps, but a frame in which the
    // needle has advanced less than this much depth since the last processed one (and less
    // than `max_frame_gap_s` has passed) shows the tracker the same needle; the simulator
    // then neither renders nor tracks it. At the slow insertion velocities of small duty
    // cycles (nu = delta_s DC / T_rot, eq. 3) this cuts the rendering ten- to a hundredfold.
    // 0 processes every frame (`--all-frames`).
    double min_frame_depth_step_mm = 0.1;
    double max_frame_gap_s = 2.0;
    // Faults injected into the simulated rig (--inject, fault_injection.h).
    std::vector<InjectedFault> injections;
    // A camera silent for 1 s (the console's kCameraStallMs) pauses the insertion, which ends
    // the run, as camera.stall_policy "pause" does; true goes on on the model with a warning
    // ("continue").
    bool continue_on_camera_stall = false;
    // After the insertion ends: how long the loop goes on holding the arm (STOP), and from when
    // its motion is measured (the servo's deceleration from the insertion velocity first).
    double hold_s = 1.0;
    double settle_s = 0.25;
};

// One millimetre of insertion, for the plots of docs/results.md.
struct SimulationTracePoint {
    double depth_mm = 0.0;
    Eigen::Vector2d true_tip{0.0, 0.0};
    double error_to_target_mm = 0.0;  // true tip to the target in force
    double deviation_mm = 0.0;        // true tip to the plan's tip at this depth
};

struct SimulationResult {
    FeedbackMode feedback = FeedbackMode::None;
    std::uint64_t seed = 0;
    bool planned = false;         // a first plan was found
    std::string end_reason;       // plan_complete, max_depth, left_workspace, fault: ..., ...
    double final_error_mm = 0.0;  // true tip to target at the end
    bool reached = false;         // within the target radius
    int updates = 0;              // tip feedbacks given to the replanner
    int replans = 0;              // replanner results that changed the plan
    long frames = 0;              // camera frames rendered and tracked (tracking)
    // Tracking: the last fitted ratio of achieved to identified curvature the plans used
    // (1 when none was fitted); see core/needle/curvature_ratio_estimator.h.
    double curvature_ratio = 1.0;
    double insertion_depth_mm = 0.0;
    double min_clearance_mm = 0.0;  // of the true tip path to the obstacles in force
    bool collided = false;
    double sim_time_s = 0.0;
    double wall_time_s = 0.0;
    // Issue 9: the faults injected (in the --inject syntax), every fault the watchdogs
    // reported (the control loop's latched faults, camera_stall, planner_timeout; each also a
    // fault event of the session), and the arm once the insertion ended: control cycles until
    // the commanded insertion and spin were both zero, then the true joints' largest motion
    // and the true needle depth's change over the hold after settle_s.
    std::string injected;
    std::vector<std::string> faults;
    int stop_cycles = 0;
    double hold_joint_motion_deg = 0.0;
    double hold_depth_change_mm = 0.0;
    std::vector<SimulationTracePoint> trace;          // with keep_traces
    std::vector<std::vector<Eigen::Vector2d>> plans;  // every plan in force, sampled (traces)
};

// Runs one insertion. Throws std::runtime_error when the scenario cannot be simulated at all
// (e.g. the rig cannot reach its entry point); a scenario whose target cannot be reached ends
// with planned = false or reached = false and an end reason.
SimulationResult simulateInsertion(const Scenario& scenario, const SimulationOptions& options);

}  // namespace needlesteer::sim
