#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/control/telemetry.h"
#include "core/procedure/plan_request.h"
#include "core/scenario/scenario.h"
#include "core/session/session_event.h"
#include "core/vision/calibration_file.h"

namespace needlesteer {
class Recorder;
}

// Every insertion the console runs is recorded without being asked, and so is every
// `simulate --realtime --record` run: from Start to the end of the insertion or Reset, one
// session file in the sessions folder with every telemetry sample, every plan and replan,
// every tip correction, pause, resume, stop and fault. The Recorder's thread does the disk
// work, committing in batches (hw/recording/recorder.h: a process killed mid-insertion loses
// at most the last half second); this side runs on the procedure's thread and only pushes
// (lock-free for telemetry, a short queue for events), so that thread never waits on the
// disk. It is the recorder's one telemetry producer.
namespace needlesteer {

class InsertionRecording {
  public:
    // The folder sessions go to by default (core/session/session_files.h).
    static std::filesystem::path defaultFolder();

    // Creates the session file, with the scenario and the camera calibration in force (and
    // so the recorded frames' px/mm); null with `error` when it cannot (the insertion then
    // runs unrecorded and the console says so). `source` names the writer ("console",
    // "simulate"); `file`, when given, is the session's path instead of a new one in `folder`.
    static std::unique_ptr<InsertionRecording> begin(
        const std::filesystem::path& folder, const Scenario& scenario,
        const std::optional<vision::CameraCalibration>& calibration, double control_rate_hz,
        std::string& error, const std::string& source = "console",
        const std::filesystem::path& file = {});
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

}  // namespace needlesteer
