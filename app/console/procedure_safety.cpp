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

void ProcedureController::raiseFault(const QString& what, const QString& todo) {
    if (rig_) {
        rig_->stop();
    }
    state_.fault();
    fault_latched_ = true;
    if (recording_) {
        recording_->event(faultEvent(sessionTime(), "rig_fault", what.toStdString()));
    }
    log(LogLevel::Error, tr("FAULT: %1").arg(what));
    emit notice(Severity::Fault, QStringLiteral("rig-fault"), what, todo);
    setPhase(tr("Fault: %1 %2").arg(what, todo));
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
