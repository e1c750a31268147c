#include "app/console/controller_link.h"

#include <QtConcurrent/QtConcurrent>

namespace needlesteer::console {

ControllerLink::ControllerLink(link::RemoteRigConfig config, QObject* parent)
    : QObject(parent),
      rig_(std::make_shared<link::RemoteRig>(config)),
      address_(config.endpoint.toString()) {
    qRegisterMetaType<link::LinkState>("needlesteer::link::LinkState");
    clock_.start();
    connect(&connecting_, &QFutureWatcher<QString>::finished, this, [this] {
        last_failure_ = connecting_.result();
        if (last_failure_.isEmpty()) {
            ever_connected_ = true;
        }
        next_attempt_ms_ = clock_.elapsed() + kRetryMs;
        poll();
    });
    report_timer_.setInterval(kReportMs);
    connect(&report_timer_, &QTimer::timeout, this, &ControllerLink::poll);
    report_timer_.start();
    tryConnect();
}

ControllerLink::~ControllerLink() {
    report_timer_.stop();
    connecting_.waitForFinished();
    rig_->disconnect();
}

void ControllerLink::tryConnect() {
    if (connecting_.isRunning()) {
        return;
    }
    std::shared_ptr<link::RemoteRig> rig = rig_;
    connecting_.setFuture(QtConcurrent::run([rig] {
        std::string error;
        return rig->connect(error) ? QString() : QString::fromStdString(error);
    }));
}

void ControllerLink::poll() {
    const link::LinkState now = rig_->linkState();
    if (now == link::LinkState::Disconnected && !connecting_.isRunning() &&
        clock_.elapsed() >= next_attempt_ms_) {
        tryConnect();
    }
    // The latency changes every report: the panel gets each one; a state change is also
    // what the console logs and acts on.
    last_state_ = now;
    emit stateChanged(now, describe());
}

QString ControllerLink::describe() const {
    switch (rig_->linkState()) {
        case link::LinkState::Connected: {
            const auto latency = rig_->latencyMs();
            return latency ? tr("connected, %1 ms").arg(*latency, 0, 'f', 1) : tr("connected");
        }
        case link::LinkState::Silent:
            return tr("silent for over %1 ms").arg(static_cast<int>(link::kLinkTimeoutS * 1000));
        case link::LinkState::Disconnected:
            break;
    }
    if (connecting_.isRunning()) {
        return ever_connected_ ? tr("reconnecting…") : tr("connecting…");
    }
    const QString why =
        last_failure_.isEmpty() ? QString::fromStdString(rig_->lastError()) : last_failure_;
    return why.isEmpty() ? tr("down (retrying)") : tr("down: %1 (retrying)").arg(why);
}

}  // namespace needlesteer::console
