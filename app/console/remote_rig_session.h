#pragma once

#include <memory>
#include <string>

#include "app/console/rig_session.h"
#include "hw/link/remote_rig.h"

namespace needlesteer::console {

// The rig on another computer (the seed's two-PC setup, section VI-A): a needlesteer-
// controller process reached over the OpenIGTLink link (hw/link/remote_rig.h), which the
// console's ControllerLink keeps connected. Each operation is one command on the link; none
// waits on the network except start(), which waits for the controller's two replies (a few
// milliseconds on a LAN, at most kStartTimeoutS). The controller holds the needle by itself
// when the link goes silent; linkProblem() tells the console so it pauses too.
class RemoteRigSession : public RigSession {
  public:
    static constexpr double kStartTimeoutS = 1.0;

    RemoteRigSession(std::shared_ptr<link::RemoteRig> rig, std::string address);

    std::string description() const override;
    double nominalRateHz() const override;
    bool start(const DutyCycleSchedule& schedule, std::string& error) override;
    void updateSchedule(const DutyCycleSchedule& schedule) override {
        rig_->updateSchedule(schedule);
    }
    void pause() override { rig_->pause(); }
    void resume() override { rig_->resume(); }
    void stop() override { rig_->stop(); }
    void correctTip(const Configuration& tip, double depth_mm) override {
        rig_->correctTip(tip, depth_mm);
    }
    std::size_t drainTelemetry(std::vector<TelemetrySample>& out) override {
        return rig_->drainTelemetry(out);
    }
    bool insertionComplete() const override { return rig_->insertionComplete(); }
    std::string faultDescription(std::uint32_t fault_flags) const override;
    std::optional<std::string> linkProblem() const override;
    std::vector<std::string> takeNotices() override;

  private:
    std::shared_ptr<link::RemoteRig> rig_;
    std::string address_;
};

}  // namespace needlesteer::console
