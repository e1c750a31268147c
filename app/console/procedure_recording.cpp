#include <QCoreApplication>
#include <QPointer>
#include <QtConcurrent/QtConcurrent>

#include "app/console/procedure_controller.h"
#include "core/session/event_payloads.h"

// ProcedureController: the session recording of each insertion, and the console's clicks,
// edits and log lines, into the session or, between insertions, the journal.
namespace needlesteer::console {

using Severity = NoticeBanner::Severity;

void ProcedureController::beginRecording() {
    std::string error;
    recording_ = InsertionRecording::begin(session_folder_, document_->scenario(), calibration_,
                                           rig() ? rig()->telemetryRateHz() : 1000.0, error);
    if (!recording_) {
        log(LogLevel::Warning,
            tr("This insertion is NOT recorded: %1").arg(QString::fromStdString(error)));
        emit notice(
            Severity::Warning, QStringLiteral("recording"),
            tr("This insertion is not being recorded: %1").arg(QString::fromStdString(error)),
            tr("Free disk space or fix the sessions folder's permissions before the next "
               "insertion."));
        return;
    }
    // What the operator did since the last insertion comes first, then the start.
    journal_.flushInto(*recording_);
    log(LogLevel::Info,
        tr("Recording the session to %1").arg(QString::fromStdString(recording_->file().string())));
}

void ProcedureController::endRecording(const std::string& reason, std::optional<double> error) {
    if (!recording_) {
        return;
    }
    // Finishing drains the queues and joins the recorder thread: off the GUI thread, which
    // never waits on the disk. The result comes back as a log line.
    std::shared_ptr<InsertionRecording> closing(std::move(recording_));
    QPointer<ProcedureController> self(this);
    (void)QtConcurrent::run([closing, reason, error, self] {
        closing->finish(reason, error);
        const QString file = QString::fromStdString(closing->file().string());
        const QString failure = QString::fromStdString(closing->failure());
        const auto dropped = closing->dropped();
        QMetaObject::invokeMethod(
            qApp,
            [self, file, failure, dropped] {
                if (!self) {
                    return;
                }
                if (failure.isEmpty()) {
                    self->log(LogLevel::Info,
                              tr("Session saved: %1 (%2 dropped).").arg(file).arg(dropped));
                } else {
                    self->log(LogLevel::Error, tr("The session recording failed: %1").arg(failure));
                }
                emit self->sessionSaved(file, failure.isEmpty());
            },
            Qt::QueuedConnection);
    });
}

void ProcedureController::noteOperatorEvent(SessionEvent event) {
    if (recording_) {
        event.t_s = supervisor().sessionTime();
        recording_->event(event);
    } else {
        journal_.keep(std::move(event));
    }
}

}  // namespace needlesteer::console
