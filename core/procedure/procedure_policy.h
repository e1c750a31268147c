#pragma once

#include "core/needle/click_heading_fusion.h"
#include "core/needle/curvature_ratio_estimator.h"
#include "core/planning/replan_trigger.h"

// Every constant of the insertion procedure's policy, in one place: what the console runs,
// what `needlesteer simulate` measures and what docs/results.md reports are this one policy.
// docs/architecture.md ("The insertion procedure") explains each; docs/safety.md the
// watchdogs.
namespace needlesteer {

// What a camera that stops sending frames does to the insertion (rig configuration
// camera.stall_policy).
enum class CameraStallPolicy { Pause, Continue };

struct ProcedurePolicy {
    // How often the host steps the procedure when nothing else happens (its own timer in the
    // console, simulated time in the simulator): the camera rate, so that every frame is
    // seen at most one step late.
    double step_period_s = 1.0 / 30.0;

    // Camera watchdog: during an insertion, no frame for this long pauses it (or, with
    // CameraStallPolicy::Continue, goes on on the model with a warning). The operator steers
    // by the image, whether the tip is clicked or tracked.
    double camera_stall_s = 1.0;
    CameraStallPolicy camera_stall = CameraStallPolicy::Pause;

    // Planner watchdog: a request unanswered for twice the scenario's time limit plus this
    // grace is reported (the RRT checks its termination condition between iterations, so a
    // healthy planner answers by its limit). An initial plan is then abandoned; during an
    // insertion the plan in force stays and the needle follows it.
    double planner_grace_s = 1.0;

    // Stale-plan guard: while the last replan found no path, the needle follows the plan in
    // force from where it is believed to be (core/planning/plan_following.h). Every
    // `stale_check_step_mm` of insertion the next `stale_lookahead_mm` of that path are
    // checked against the obstacles and the border (no margin). When they are not clear the
    // procedure replans once more from the tip; if that finds nothing either and the path is
    // still not clear, it stops the motion before the needle cuts in. The look-ahead covers
    // the replan: at the fastest duty cycling (1 mm/s with the default delta_s and
    // omega_ref, eq. 3) a replan within the default 1 s time limit leaves 2 mm.
    double stale_lookahead_mm = 3.0;
    double stale_check_step_mm = 1.0;

    // Tip checks on the believed tip (the model tip, restarted by every correction): beyond
    // the workspace border or inside an obstacle by more than this is a fault (the rounding
    // of the model tip, not a margin); inside an obstacle's safety margin warns once.
    double tip_tolerance_mm = 0.1;

    // Automatic tracking: a tracked tip was seen at its frame's depth, a latency ago; it is
    // carried forward to the depth now along the duty cycling of the last this-many mm of
    // insertion (core/procedure/commanded_path.h). 10 mm is 10 s at the fastest duty
    // cycling (1 mm/s), far beyond any camera's delay.
    double tracked_tip_carry_mm = 10.0;
    // Automatic tracking: when a tracked tip warrants a replan (core/planning/
    // replan_trigger.h).
    ReplanTriggerSettings replan_trigger;
    // Operator corrections: the dragged heading fused with the chord since the last known
    // point (core/needle/click_heading_fusion.h). The operator's click precision, not the
    // simulated operator's: the procedure never knows the truth of a click.
    ClickHeadingFusionSettings click_fusion;
    // Plans leave the needle this fraction of kappa_max in hand: arcs of at most (1 - it)
    // kappa_max while such a plan reaches the target (ArcRrtBackendOptions::steering_reserve;
    // docs/planner.md, "Steering reserve"). 0, the paper's planning with all of kappa_max,
    // until the reserve's cost in insertion time is measured on the whole results.
    double steering_reserve = 0.0;
    // Automatic tracking: the fit of achieved to identified curvature, which the plans use
    // once found (core/needle/curvature_ratio_estimator.h).
    CurvatureRatioSettings curvature_fit;
};

}  // namespace needlesteer
