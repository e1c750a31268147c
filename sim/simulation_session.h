#pragma once

#include <cstdint>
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

namespace needlesteer {
class InsertionRecording;
}

// The session of one `needlesteer simulate --record` run, in the console's format
// (docs/session-format.md), so that `needlesteer sessions`, `review` and `export` open it.
// With --realtime it is recorded live, as the console records (the recorder thread commits
// every half second: a run killed with SIGKILL loses at most that much); otherwise the
// simulator runs faster than the clock and writes through the session writer directly, in
// batches: nothing is dropped, and a full disk is an error of the run, not a silent gap.
namespace needlesteer::sim {

class SimulationRecording;

class SimulationSession {
  public:
    // Creates `file` (SessionError when it exists or cannot be written).
    SimulationSession(const std::filesystem::path& file, const Scenario& scenario,
                      const std::string& feedback, std::uint64_t seed, double control_rate_hz,
                      double pixels_per_mm, bool live);
    ~SimulationSession();

    void telemetry(const std::vector<TelemetrySample>& batch);
    void event(const SessionEvent& event);
    void plan(double t_s, const PlanOutcome& plan, bool is_replan, const std::string& reason);
    // A rectified camera frame (tracking), JPEG-encoded.
    void frame(const cv::Mat& image, double t_s, std::int64_t frame_index);
    void finish(const std::string& end_reason, double final_error_mm);

  private:
    std::unique_ptr<SimulationRecording> direct_;
    std::unique_ptr<InsertionRecording> live_;
};

}  // namespace needlesteer::sim
