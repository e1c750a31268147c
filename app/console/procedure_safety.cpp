#include "app/console/procedure_controller.h"
#include "core/planning/plan_following.h"
#include "core/planning/validity_checker.h"
#include "core/session/event_payloads.h"

// ProcedureController: what stops the motion by itself (docs/safety.md) - a path that no
// longer avoids what lies ahead, and a fault from the rig.
namespace needlesteer::console {

using Severity = NoticeBanner::Severity;

// While no path from the tip has been found, the needle follows the last plan's curvatures
// from where it is (core/planning/plan_following.h). Every millimetre of insertion: if that
// path reaches an obstacle or the workspace border within kStaleLookaheadMm, stop the motion,
// as the operator would, before the needle cuts into it.
void ProcedureController::checkStalePlan() {
    if (!stale_plan_ || !current_plan_ || state_.phase() != RunPhase::Inserting) {
        return;
    }
    const double depth = estimatedDepth();
    if (depth < next_stale_check_mm_) {
        return;
    }
    next_stale_check_mm_ = depth + 1.0;
    const Plan plan = planInForce();
    const Scenario& now = document_->scenario();
    const StateValidityChecker checker(now.workspace, now.obstacles, 0.0);
    if (!followingIsSafe(plan, estimatedTip(), depth, ArcMotionValidator(checker),
                         kStaleLookaheadMm)) {
        if (rig_) {
            rig_->stop();
        }
        state_.stop();
        stale_plan_ = false;
        log(LogLevel::Error, tr("STOP: no path from the tip, and the last plan would reach an "
                                "obstacle or the border within %1 mm.")
                                 .arg(kStaleLookaheadMm, 0, 'f', 0));
        if (recording_) {
            recording_->event(faultEvent(sessionTime(), "no_safe_path",
                                         "stopped: the last plan would reach an obstacle"));
        }
        emit notice(Severity::Fault, QStringLiteral("no-safe-path"),
                    tr("Stopped: no path from the tip, and the last plan would reach an obstacle "
                       "or the workspace border within %1 mm.")
                        .arg(kStaleLookaheadMm, 0, 'f', 0),
                    tr("Correct the tip if the image shows it elsewhere, or change the "
                       "workspace; Resume continues, Reset starts over."));
        setPhase(tr("Stopped before an obstacle: no path from the tip."));
    }
}

void ProcedureController::raiseFault(const QString& what, const QString& todo, const char* code) {
    if (rig_) {
        rig_->stop();
    }
    state_.fault();
    fault_latched_ = true;
    if (recording_) {
        recording_->event(faultEvent(sessionTime(), code, what.toStdString()));
    }
    log(LogLevel::Error, tr("FAULT: %1").arg(what));
    emit notice(Severity::Fault, QStringLiteral("rig-fault"), what, todo);
    setPhase(tr("Fault: %1 %2").arg(what, todo));
}

// The planner watchdog (issue 9): the worker has been busy without an answer for longer
// than twice the scenario's time limit plus a grace second (the RRT checks its termination
// condition between iterations, so a healthy one answers by its limit). The plan in force
// stays and the needle follows it; an initial plan is abandoned so Plan can be pressed again.
void ProcedureController::checkPlanner() {
    if (planner_ == nullptr || !planner_->busy()) {
        planner_warned_ = false;
        return;
    }
    const double limit_s = document_->scenario().planner.time_limit_s;
    const qint64 allowed_ms = static_cast<qint64>(2000.0 * limit_s) + kPlannerGraceMs;
    const qint64 busy_ms = planner_->busyForMs();
    if (planner_warned_ || busy_ms < allowed_ms) {
        return;
    }
    planner_warned_ = true;
    const QString what = tr("The planner has not answered for %1 s (its limit is %2 s).")
                             .arg(busy_ms / 1000.0, 0, 'f', 1)
                             .arg(limit_s, 0, 'g', 3);
    log(LogLevel::Warning, what);
    if (recording_) {
        recording_->event(faultEvent(sessionTime(), "planner_timeout", what.toStdString()));
    }
    if (state_.phase() == RunPhase::Planning) {
        planner_->cancel();
        state_.planFinished(false);
        emit notice(Severity::Warning, QStringLiteral("planner-timeout"), what,
                    tr("Press Plan to try again; if it happens again, simplify the scenario or "
                       "raise planner.time_limit_s."));
        setPhase(tr("The planner did not answer. Press Plan to try again."));
        return;
    }
    emit notice(Severity::Warning, QStringLiteral("planner-timeout"), what,
                tr("The plan in force stays and the needle follows it. Stop if it no longer "
                   "avoids what lies ahead; the replanning resumes when the planner answers."));
}

// Where the tip is (issue 9), by the console's belief - the model tip, restarted by every
// correction or tracked tip: outside the workspace or inside an obstacle stops the motion
// (a latched fault); inside an obstacle's safety margin warns once per obstacle.
void ProcedureController::checkTipPosition() {
    const auto& latest = digest_.latest();
    // Paused too: an edit of the scene while paused can put the tip outside it, and the
    // stale-plan guard may have paused first for the same edit - the fault says more.
    const RunPhase phase = state_.phase();
    if (!latest || (phase != RunPhase::Inserting && phase != RunPhase::Paused) || fault_latched_) {
        return;
    }
    const Eigen::Vector2d tip(latest->model_tip_x_mm, latest->model_tip_y_mm);
    const Scenario& s = document_->scenario();
    const StateValidityChecker checker(s.workspace, s.obstacles, 0.0);
    const QString at = tr("(%1, %2) mm").arg(tip.x(), 0, 'f', 1).arg(tip.y(), 0, 'f', 1);
    if (checker.borderClearance(tip) < -kTipToleranceMm) {
        raiseFault(tr("The needle tip left the workspace at %1.").arg(at),
                   tr("The arm holds its pose. Check the workspace and the needle, then Reset."),
                   "left_workspace");
        return;
    }
    int nearest = -1;
    const double clearance = checker.obstacleClearance(tip, &nearest);
    if (nearest < 0) {
        return;
    }
    const QString id = QString::fromStdString(s.obstacles[static_cast<std::size_t>(nearest)].id);
    if (clearance < -kTipToleranceMm) {
        raiseFault(tr("The needle tip entered the obstacle '%1' at %2.").arg(id, at),
                   tr("The arm holds its pose. Do not go on: check the needle, then Reset."),
                   "entered_obstacle");
        return;
    }
    if (clearance >= s.safety_margin_mm) {
        if (near_obstacle_ == nearest) {
            near_obstacle_ = -1;  // out of the margin again: warn again next time
            emit noticeCleared(QStringLiteral("near-obstacle"));
        }
        return;
    }
    if (near_obstacle_ == nearest) {
        return;
    }
    near_obstacle_ = nearest;
    const QString what = tr("The needle tip is %1 mm from the obstacle '%2', inside its safety "
                            "margin of %3 mm.")
                             .arg(clearance, 0, 'f', 1)
                             .arg(id)
                             .arg(s.safety_margin_mm, 0, 'g', 3);
    log(LogLevel::Warning, what);
    if (recording_) {
        recording_->event(faultEvent(sessionTime(), "near_obstacle", what.toStdString()));
    }
    emit notice(Severity::Warning, QStringLiteral("near-obstacle"), what,
                tr("Watch the image: correct the tip if it is not where the model says, or "
                   "Stop."));
}

// A remote rig (issue 8): its refusals go to the log; a link that goes silent or drops
// during the insertion pauses it, as the controller itself does (it holds the needle after
// 0.5 s without a valid message and resumes only on an explicit resume).
void ProcedureController::checkRigLink() {
    if (!rig_) {
        return;
    }
    for (const std::string& notice : rig_->takeNotices()) {
        log(LogLevel::Warning, QString::fromStdString(notice));
    }
    if (state_.phase() != RunPhase::Inserting) {
        return;
    }
    const std::optional<std::string> problem = rig_->linkProblem();
    if (!problem) {
        return;
    }
    rig_->pause();  // queued: reaches the controller if the link comes back first
    state_.pause();
    const QString what = QString::fromStdString(*problem);
    log(LogLevel::Error, tr("PAUSED: %1.").arg(what));
    if (recording_) {
        recording_->event(faultEvent(sessionTime(), "link_lost", "paused: " + *problem));
    }
    emit notice(Severity::Fault, QStringLiteral("link"),
                tr("Paused: %1. The controller holds the needle by itself.").arg(what),
                tr("Check the controller computer and the network; the console reconnects by "
                   "itself (Procedure panel, Link). Once it is connected, Resume continues."));
    setPhase(tr("Paused: the link to the controller is down."));
}

}  // namespace needlesteer::console
