#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "core/control/telemetry.h"
#include "core/scenario/scenario.h"
#include "core/session/session_event.h"
#include "core/session/session_writer.h"

// `needlesteer simulate --record DIR`: each simulated insertion written as a session, in the
// same format as the console's (docs/session-format.md), so `needlesteer sessions`, `review`
// and `export` open it. The simulator is not a real-time thread (it runs in simulated time,
// faster than the clock), so it writes through the SessionWriter directly, in batches,
// rather than through the recorder thread the console's control loop needs: nothing is
// dropped, and a full disk is an error of the run, not a silent gap.
namespace needlesteer::sim {

class SimulationRecording {
  public:
    // Creates `file` (SessionError when it exists or cannot be written).
    SimulationRecording(const std::filesystem::path& file, const Scenario& scenario,
                        const std::string& feedback, std::uint64_t seed, double control_rate_hz,
                        double pixels_per_mm);
    ~SimulationRecording();

    void telemetry(const TelemetrySample& sample);
    void event(const SessionEvent& event);
    // A rectified camera frame (tracking), JPEG-encoded here.
    void frame(const cv::Mat& image, double t_s, std::int64_t frame_index);
    void finish(const std::string& end_reason, double final_error_mm);

  private:
    void commitIfDue();

    std::unique_ptr<SessionWriter> writer_;
    RecordingCounts counts_;
    std::uint64_t rows_since_commit_ = 0;
    bool finished_ = false;
};

// DIR/<scenario>-<feedback>-seed<N>.nsession.sqlite
std::filesystem::path simulationSessionFile(const std::filesystem::path& dir,
                                            const std::string& scenario_name,
                                            const std::string& feedback, std::uint64_t seed);

}  // namespace needlesteer::sim
