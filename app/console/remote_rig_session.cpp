#include "app/console/remote_rig_session.h"

#include "core/control/faults.h"

namespace needlesteer::console {

RemoteRigSession::RemoteRigSession(std::shared_ptr<link::RemoteRig> rig, std::string address)
    : rig_(std::move(rig)), address_(std::move(address)) {}

std::string RemoteRigSession::description() const {
    const nlohmann::json info = rig_->controllerInfo();
    std::string text = "remote controller at " + address_;
    if (info.is_object() && info.contains("controller") && info["controller"].is_string()) {
        text += " (" + info["controller"].get<std::string>() + ")";
    }
    return text;
}

double RemoteRigSession::nominalRateHz() const {
    // The console sees the controller's telemetry decimated to the link's rate.
    const nlohmann::json info = rig_->controllerInfo();
    if (info.is_object() && info.contains("telemetry_hz") && info["telemetry_hz"].is_number()) {
        return info["telemetry_hz"].get<double>();
    }
    return 100.0;
}

bool RemoteRigSession::start(const DutyCycleSchedule& schedule, std::string& error) {
    if (rig_->linkState() != link::LinkState::Connected) {
        const std::string last = rig_->lastError();
        error = "not connected to the controller at " + address_ +
                (last.empty() ? std::string() : " (" + last + ")") +
                ". Start needlesteer-controller there (docs/controller-protocol.md) or fix "
                "robot.controller_address; the console reconnects by itself";
        return false;
    }
    (void)rig_->takeReplies();  // what an earlier insertion left unread
    return rig_->start(schedule, error, kStartTimeoutS);
}

std::string RemoteRigSession::faultDescription(std::uint32_t fault_flags) const {
    if (const auto status = rig_->status(); status && !status->fault.empty()) {
        return "the controller reports: " + status->fault;
    }
    return "the controller reports a fault: " + faultNames(fault_flags);
}

std::optional<std::string> RemoteRigSession::linkProblem() const {
    switch (rig_->linkState()) {
        case link::LinkState::Connected:
            return std::nullopt;
        case link::LinkState::Silent:
            return "nothing heard from the controller at " + address_ + " for " +
                   std::to_string(static_cast<int>(link::kLinkTimeoutS * 1000)) + " ms";
        case link::LinkState::Disconnected: {
            const std::string last = rig_->lastError();
            return "the link to the controller at " + address_ + " is lost" +
                   (last.empty() ? std::string() : ": " + last);
        }
    }
    return std::nullopt;
}

std::vector<std::string> RemoteRigSession::takeNotices() {
    std::vector<std::string> out;
    for (const link::CommandReply& r : rig_->takeReplies()) {
        if (!r.ok) {
            out.push_back("the controller refused " + r.name + ": " + r.reason);
        }
    }
    for (std::string& refusal : rig_->takeRefusals()) {
        out.push_back("the controller refused a message: " + refusal);
    }
    return out;
}

}  // namespace needlesteer::console
