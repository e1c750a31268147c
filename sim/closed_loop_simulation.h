#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/procedure/procedure_policy.h"
#include "core/scenario/scenario.h"
#include "core/scenario/simulation_draw.h"
#include "hw/config/rig_config.h"
#include "sim/fault_injection.h"
#include "sim/procedure_host.h"

// `needlesteer simulate`: the paper's experiment (section VI-B) in simulated time. The
// simulated world -- the simulated Viper with its servo dynamics and the needle in the
// scenario's simulated tissue, as the rig configuration builds them (hw/simulated), the
// simulated camera filming it, the simulated operator looking at the image, the scenario's
// events, the injected faults -- runs around the insertion procedure the console runs
// (core/procedure), which drives the rig assembly of hw/robot and a planner answering in
// simulated time. The truth is read only to play the world's part: to draw the camera image,
// to play the operator who looks at it, and to score.
namespace needlesteer::sim {

enum class FeedbackMode { None, Operator, Tracking };
const char* toString(FeedbackMode mode);
// Parses "none", "operator" or "tracking"; false otherwise.
bool parseFeedbackMode(const std::string& text, FeedbackMode* mode);

// The modelled effects of the simulated world an ablation switches (`--tissue`): the tissue's
// (core/scenario/tissue_effects.h) and the measured arm's (hw/simulated/simulated_viper.h
// measuredArmOptions: encoder step and noise, command latency).
struct WorldEffects {
    bool torsion = true;
    bool slip = true;
    bool misalignment = true;
    bool regions = true;
    bool arm = true;
    bool laws = true;    // each run draws its own world from the scenario's laws
    bool webcam = true;  // the simulated webcam's realism (lens, exposure, JPEG, latency)
};
// "ideal" (none), "all", or a comma-separated list of torsion, slip, misalignment, regions,
// arm, laws and webcam. False, with what was wrong in `error`, otherwise.
bool parseWorldEffects(const std::string& text, WorldEffects* effects, std::string* error);
// "ideal", "all" or the list.
std::string toString(const WorldEffects& effects);

struct SimulationOptions {
    FeedbackMode feedback = FeedbackMode::None;
    std::uint64_t seed = 1;  // the simulation's random draws (tissue, clicks, camera noise)
    // The rig as configured (`--config`): control rate, duty cycling, gains, limits, the
    // needle holder. The default is the console's default.
    RigConfig rig;
    // Whether rig.duty_cycle (omega_ref, delta_s) overrides the scenario's, as a rig
    // configuration does in the console; without a configuration the scenario's hold.
    bool rig_duty_cycle_overrides_scenario = false;
    // The procedure's policy: the console's, unless an experiment asks otherwise.
    ProcedurePolicy policy;
    double camera_fps = 30.0;
    // How long the planner takes to answer, in simulated time: an answer is delivered at the
    // first procedure step at least this long after its request (and never in the step that
    // asked). 0 models a planner faster than the procedure's step.
    double planner_latency_s = 0.0;
    bool realtime = false;  // pace the loop to the wall clock
    // Set by the caller (a signal handler: Ctrl+C) to end the run as the operator's Stop
    // does: the needle held, the session closed with the reason "stopped: interrupted".
    const std::atomic<bool>* interrupt = nullptr;
    // A hard stop, reported, should the insertion never end. Generous: at small duty cycles
    // (3) makes the insertion slow (nu = delta_s DC / T_rot), an hour for a 120 mm arc near
    // kappa_max.
    double max_sim_time_s = 4 * 3600;
    bool keep_traces = false;  // fill the per-millimetre traces of the result
    // Tracking: render and rectify whole camera frames rather than only the tracker's region
    // of interest. The track is the same (the region's pixels are the whole frame's); a
    // recorded run renders whole frames whatever this says, for the recording.
    bool whole_frames = false;
    // When set, the run is recorded as a session to this file: live through the recorder
    // thread with `realtime` (as the console records), else written directly in batches.
    std::string record_file;
    // Tracking: the camera delivers a frame every 1/camera_fps, but a frame in which the
    // needle has advanced less than this much depth since the last processed one (and less
    // than `max_frame_gap_s` has passed) shows the tracker the same needle; the simulator
    // then neither renders nor tracks it (the frame still arrives, untracked). At the slow
    // insertion velocities of small duty cycles (nu = delta_s DC / T_rot, eq. 3) this cuts
    // the rendering ten- to a hundredfold. 0 processes every frame (`--all-frames`).
    double min_frame_depth_step_mm = 0.1;
    double max_frame_gap_s = 2.0;
    // Faults injected into the simulated world (--inject, fault_injection.h).
    std::vector<InjectedFault> injections;
    // After the insertion ends: how long the loop goes on holding the arm (STOP), and from when
    // its motion is measured (the servo's deceleration from the insertion velocity first).
    double hold_s = 1.0;
    double settle_s = 0.25;
    // Unset: the scenario's tissue effects (the realistic defaults unless its
    // simulation.tissue turns some off; the ideal needle without a simulation block) and the
    // measured arm. Set: exactly these effects on, with the scenario's parameters.
    std::optional<WorldEffects> effects;
    // Before the insertion, run the bevel alignment on this run's simulated camera
    // (sim/bevel_alignment_step.h) and configure its correction on top of
    // rig.needle.bevel_roll_deg, as the wizard does. Off by default: `simulate` then measures
    // the world as configured.
    bool align_bevel = false;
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
    // The values this run drew for the scenario's laws (simulation.distributions).
    std::vector<DrawnValue> drawn;
    bool planned = false;         // a first plan was found
    std::string end_reason;       // plan_complete, left_workspace, fault: ..., stopped: ...
    double final_error_mm = 0.0;  // true tip to target at the end, in the plane
    // The true tip's distance from the plane at the end (signed), and the needle's arc length
    // in the tissue (less than the robot's depth when it slips).
    double out_of_plane_mm = 0.0;
    double arc_length_mm = 0.0;
    // With SimulationOptions::align_bevel: the correction configured (deg; 0 and the reason
    // when the alignment was refused).
    std::optional<double> bevel_correction_deg;
    std::string bevel_alignment_refused;
    bool reached = false;  // within the target radius
    int updates = 0;       // tip feedbacks given to the replanner
    int replans = 0;       // replanner results that changed the plan
    long frames = 0;       // camera frames rendered and tracked (tracking)
    // Tracking: the last fitted ratio of achieved to identified curvature the plans used
    // (1 when none was fitted); see core/needle/curvature_ratio_estimator.h.
    double curvature_ratio = 1.0;
    double insertion_depth_mm = 0.0;
    double min_clearance_mm = 0.0;  // of the true tip path to the obstacles in force
    bool collided = false;
    double sim_time_s = 0.0;
    double wall_time_s = 0.0;
    // The faults injected (in the --inject syntax), every fault the procedure reported (its
    // fault events: rig_fault, camera_stall, planner_timeout, no_safe_path, ...; each also in
    // the session), and the arm once the insertion ended: control cycles until the commanded
    // insertion and spin were both zero, then the true joints' largest motion and the true
    // needle depth's change over the hold after settle_s.
    std::string injected;
    std::vector<std::string> faults;
    int stop_cycles = 0;
    double hold_joint_motion_deg = 0.0;
    double hold_depth_change_mm = 0.0;
    std::vector<SimulationTracePoint> trace;          // with keep_traces
    std::vector<std::vector<Eigen::Vector2d>> plans;  // every plan in force, sampled (traces)
};

// Runs one insertion with the procedure hosted directly. Throws std::runtime_error when the
// scenario cannot be simulated at all (e.g. the rig cannot reach its entry point); a scenario
// whose target cannot be reached ends with planned = false or reached = false and an end
// reason.
SimulationResult simulateInsertion(const Scenario& scenario, const SimulationOptions& options);

// The same with the procedure hosted by `host` (the console's adapter, in a test that shows
// the console runs what `simulate` measures).
SimulationResult simulateInsertion(const Scenario& scenario, const SimulationOptions& options,
                                   const HostFactory& host);

}  // namespace needlesteer::sim
