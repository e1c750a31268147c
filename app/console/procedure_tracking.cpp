// Automatic tip tracking in the procedure (the seed's stated future work, section IV-B): the
// camera thread's tracked tip takes the place of the operator's click.
#include "app/console/procedure_controller.h"

#include <cmath>
#include <optional>

#include "core/session/event_payloads.h"

namespace needlesteer::console {

using Severity = NoticeBanner::Severity;

Plan ProcedureController::planInForce() const {
    Plan plan;
    if (!current_plan_) {
        return plan;
    }
    plan.start_depth_mm = current_plan_->start_depth_mm;
    plan.arcs = current_plan_->path;
    if (!plan.arcs.empty()) {
        plan.start = plan.arcs.front().start;
    }
    return plan;
}

TrackingPrior ProcedureController::trackingPrior() const {
    TrackingPrior prior;
    const auto& latest = digest_.latest();
    prior.inserting = state_.insertionUnderway() && latest.has_value();
    if (latest) {
        prior.depth_mm = latest->insertion_depth_mm;
        // (2): the mean curvature the duty cycle in force aims at, signed by the bevel side.
        prior.curvature_per_mm = document_->scenario().needle.kappa_max_per_mm *
                                 curvature_fit_.ratioInForce() * (1.0 - latest->dc_reference) *
                                 latest->direction;
    }
    return prior;
}

void ProcedureController::setAutomaticTracking(bool on) {
    if (on == automatic_tracking_) {
        return;
    }
    automatic_tracking_ = on;
    trigger_.reset();
    log(LogLevel::Info, on ? tr("Automatic tip tracking on: the tracked tip adapts the plan.")
                           : tr("Automatic tip tracking off: correct the tip by clicking (K)."));
    if (recording_) {
        recording_->event(
            logEvent(sessionTime(), "info",
                     on ? "automatic tip tracking on" : "automatic tip tracking off"));
    }
    if (!on) {
        emit noticeCleared(QStringLiteral("tracking-lost"));
    }
    emit automaticTrackingChanged(on);
}

void ProcedureController::onCameraFrame(const ProcessedFrame& frame) {
    const bool underway = state_.insertionUnderway();
    if (underway) {
        since_last_frame_.restart();
        frames_this_insertion_ = true;
    }
    if (recording_ && underway && !frame.rectified.empty()) {
        recording_->frame(frame.rectified, sessionTime(), frame.index);
    }
    if (!frame.tracked || !underway) {
        return;
    }
    emit trackedTip(frame.tip_found ? std::optional<Configuration>(frame.tip) : std::nullopt,
                    frame.track_state);
    if (frame.track_state != track_state_) {
        const bool lost = frame.track_state == QLatin1String("lost");
        if (lost && automatic_tracking_) {
            log(LogLevel::Warning, tr("Tracking lost the needle (%1).").arg(frame.reason));
            emit notice(Severity::Warning, QStringLiteral("tracking-lost"),
                        tr("Automatic tracking has lost the needle: %1.").arg(frame.reason),
                        tr("The insertion continues on the model. Click the tip (K) if you see "
                           "it; tracking resumes by itself when it finds the needle."));
        } else if (frame.track_state == QLatin1String("tracking")) {
            emit noticeCleared(QStringLiteral("tracking-lost"));
        }
        track_state_ = frame.track_state;
    }
    if (!frame.tip_found || !automatic_tracking_ || state_.phase() != RunPhase::Inserting) {
        return;
    }
    // The tip was seen at the frame's depth; the model tip carries it forward to now.
    const double depth = frame.depth_mm > 0.0 ? frame.depth_mm : estimatedDepth();
    measured_tip_ = frame.tip;
    ++tip_updates_;
    ++tracked_frames_;
    if (rig_) {
        rig_->correctTip(frame.tip, depth);
    }
    if (recording_) {
        recording_->event(tipUpdateEvent(sessionTime(), frame.tip, "tracking"));
    }
    const bool learned = learnCurvature(frame.tip.angle_rad);
    // Every frame restarts the model tip; only a tip that has left the plan replans, or a
    // curvature fit that has moved.
    if (!current_plan_ || replanPending()) {
        return;
    }
    if (learned) {
        trigger_.replanned(depth, true);
        requestAdaptiveReplan(frame.tip, tr("a new curvature fit"), depth);
    } else if (trigger_.shouldReplan(frame.tip, depth, planInForce())) {
        trigger_.replanned(depth, true);
        emit tipCorrectionApplied(sessionTime(), frame.tip);
        requestAdaptiveReplan(frame.tip, tr("a tracked tip off the plan"), depth);
    }
}

// Tracking: fit how much the needle curves against the identified kappa_max and, when the
// fit has moved by more than 2%, plan with the measured natural curvature from now on (planner
// bound and DC mapping (2) alike), as `needlesteer simulate --feedback tracking` does.
bool ProcedureController::learnCurvature(double heading_rad) {
    const std::optional<double> r = curvature_fit_.observe(heading_rad);
    if (!r) {
        return false;
    }
    const double kappa = document_->scenario().needle.kappa_max_per_mm * *r;
    log(LogLevel::Info, tr("The needle curves %1 of the identified kappa_max: planning with "
                           "%2 /mm (radius %3 mm) from now on.")
                            .arg(QString::number(*r * 100.0, 'f', 0) + QStringLiteral(" %"))
                            .arg(kappa, 0, 'g', 3)
                            .arg(1.0 / kappa, 0, 'f', 0));
    if (recording_) {
        recording_->event(
            logEvent(sessionTime(), "info", "curvature ratio " + std::to_string(*r) + " fitted"));
    }
    return true;
}

// Camera frames stopping (issue 9): whether the tip is tracked or clicked, the operator
// steers by the image, so by default a camera silent for kCameraStallMs pauses the insertion;
// camera.stall_policy "continue" goes on on the model with a warning instead. Once reported,
// the check waits for the next frame (Resume on a still-frozen camera goes on on the model).
void ProcedureController::checkCameraStall() {
    if (!frames_this_insertion_ || state_.phase() != RunPhase::Inserting ||
        !since_last_frame_.isValid() || since_last_frame_.elapsed() < kCameraStallMs) {
        return;
    }
    const qint64 ms = since_last_frame_.elapsed();
    frames_this_insertion_ = false;  // re-armed by the next frame
    const bool go_on = stall_policy_ == CameraStallPolicy::Continue;
    const QString seconds = QString::number(ms / 1000.0, 'f', 1);
    if (recording_) {
        recording_->event(faultEvent(sessionTime(), "camera_stall",
                                     std::string(go_on ? "continuing on the model" : "paused") +
                                         ": no camera frame for " + std::to_string(ms) + " ms"));
    }
    if (go_on) {
        log(LogLevel::Warning, tr("No camera frame for %1 ms: the insertion continues on the model "
                                  "(camera.stall_policy \"continue\").")
                                   .arg(ms));
        emit notice(Severity::Warning, QStringLiteral("camera-stall"),
                    tr("The camera has sent no frame for %1 s: the image is frozen and the "
                       "insertion continues on the model.")
                        .arg(seconds),
                    tr("Do not correct the tip on a frozen image. Stop if you need to see the "
                       "needle."));
        return;
    }
    if (rig_) {
        rig_->pause();
    }
    state_.pause();
    log(LogLevel::Error, tr("PAUSED: no camera frame for %1 ms.").arg(ms));
    emit notice(Severity::Fault, QStringLiteral("camera-stall"),
                automatic_tracking_
                    ? tr("Paused: the camera has sent no frame for %1 s, so the tip is not being "
                         "tracked.")
                          .arg(seconds)
                    : tr("Paused: the camera has sent no frame for %1 s, so the image is "
                         "frozen.")
                          .arg(seconds),
                tr("Check the camera. Resume continues (on the model alone while the camera "
                   "stays frozen); camera.stall_policy \"continue\" goes on by itself."));
    setPhase(tr("Paused: the camera stopped sending frames."));
}

}  // namespace needlesteer::console
