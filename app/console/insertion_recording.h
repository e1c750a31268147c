#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "app/console/plan_types.h"
#include "core/control/telemetry.h"
#include "core/scenario/scenario.h"
#include "core/session/session_event.h"
#include "core/vision/calibration_file.h"

namespace needlesteer {
class Recorder;
}

// Every insertion the console runs is recorded without being asked (issue 7): from Start to
// the end of the insertion or Reset, one session file in the sessions folder with every
// telemetry sample, every plan and replan, every tip correction, pause, resume, stop and
// fault. The Recorder's thread does the disk work; this side runs on the GUI thread and
// only pushes (lock-free for telemetry, a short queue for events), so the GUI never waits
// on the disk. The telemetry reaches it after the control loop's own channel, on the GUI
// thread, which is then the recorder channel's one producer.
namespace needlesteer::console {

class InsertionRecording {
  public:
    // The folder sessions go to: $NEEDLESTEER_SESSION_DIR when set, else the user's data
    // folder (~/.local/share/needlesteer/sessions).
    static std::filesystem::path defaultFolder();

    // Creates the session file, with the scenario and the camera calibration in force (and
    // so the recorded frames' px/mm); nullopt with `error` when it cannot (the insertion
    // then runs unrecorded and the console says so).
    static std::unique_ptr<InsertionRecording> begin(
        const std::filesystem::path& folder, const Scenario& scenario,
        const std::optional<vision::CameraCalibration>& calibration, double control_rate_hz,
        std::string& error);
    ~InsertionRecording();

    void telemetry(const std::vector<TelemetrySample>& batch);
    void plan(double t_s, const PlanOutcome& plan, bool is_replan, const std::string& reason);
    void event(const SessionEvent& event);
    // A rectified camera frame at session time `t_s`; the recorder thread encodes it.
    // `image` must not be written to afterwards (hand over a fresh Mat).
    void frame(const cv::Mat& image, double t_s, std::int64_t frame_index);
    // Ends the session (drains, marks it complete). Idempotent.
    void finish(const std::string& end_reason, std::optional<double> final_error_mm);

    const std::filesystem::path& file() const { return file_; }
    // Samples or events the recorder could not take (full queues, failed disk).
    std::uint64_t dropped() const;
    std::string failure() const;

  private:
    InsertionRecording() = default;

    std::filesystem::path file_;
    std::unique_ptr<Recorder> recorder_;
    bool finished_ = false;
};

}  // namespace needlesteer::console
