#pragma once

#include <memory>
#include <string>

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QTimer>

#include "hw/link/remote_rig.h"

namespace needlesteer::console {

// The console's link to a needlesteer-controller (robot.backend "remote" or --controller):
// it connects in the background as soon as the console starts, reconnects by itself every
// kRetryMs while the link is down, and reports the link's state and latency four times a
// second. Connecting (TCP, then auth, up to the link's connect timeout) happens on a pool
// thread, never on the GUI thread; everything else is the RemoteRig's non-blocking calls.
class ControllerLink : public QObject {
    Q_OBJECT

  public:
    static constexpr int kRetryMs = 2000;
    static constexpr int kReportMs = 250;

    ControllerLink(link::RemoteRigConfig config, QObject* parent = nullptr);
    ~ControllerLink() override;  // waits for a connect in progress (bounded by its timeout)

    std::shared_ptr<link::RemoteRig> rig() const { return rig_; }
    QString address() const { return QString::fromStdString(address_); }
    link::LinkState state() const { return rig_->linkState(); }
    // "connected, 0.3 ms", "connecting…", "down: connection refused (retrying)".
    QString describe() const;

  signals:
    void stateChanged(needlesteer::link::LinkState state, const QString& description);

  private:
    void poll();
    void tryConnect();

    std::shared_ptr<link::RemoteRig> rig_;
    std::string address_;
    QFutureWatcher<QString> connecting_;
    QTimer report_timer_;
    qint64 next_attempt_ms_ = 0;
    QElapsedTimer clock_;
    QString last_failure_;
    link::LinkState last_state_ = link::LinkState::Disconnected;
    bool ever_connected_ = false;
};

}  // namespace needlesteer::console
