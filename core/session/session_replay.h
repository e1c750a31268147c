#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/session/event_payloads.h"
#include "core/session/session_reader.h"

// What the review mode shows of a session, without any widget: the frames' times for the
// timeline and frame stepping, the frame and the telemetry sample of an instant, the plan
// and scene in force at that instant, the events, and decimated plot series (the paper's
// Figs. 9 and 10). The review widgets draw from it; tests check it directly.
namespace needlesteer {

// A plotted signal, decimated for drawing: min and max of each time bucket, in time order.
struct PlotSeries {
    std::string name;  // "DC reference", "omega", "beta error", ...
    std::string unit;  // "", "rad/s", "deg", "mm", "mm/s"
    std::vector<double> t_s;
    std::vector<double> value;
};

class SessionReplay {
  public:
    // Opens the session and loads the frame index, the events and the plot series
    // (`plot_buckets` buckets per series): SessionError if it cannot be reviewed. Loading reads
    // every telemetry row, so damage there is found here; `verify` adds SQLite's quick_check
    // of every page (about 3 ms per MB).
    explicit SessionReplay(const std::filesystem::path& file, std::size_t plot_buckets = 1500,
                           bool verify = false);

    const SessionInfo& info() const { return reader_.info(); }
    const SessionSummary& summary() const { return summary_; }
    const std::vector<std::string>& warnings() const { return reader_.warnings(); }

    double startTime() const { return summary_.start_s; }
    double endTime() const { return summary_.end_s; }

    const std::vector<FrameEntry>& frames() const { return frames_; }
    // Index of the frame on screen at t: the last captured at or before t (the first when t
    // is before it); nullopt without frames.
    std::optional<std::size_t> frameIndexAt(double t_s) const;
    // Frame stepping from the frame shown at t: the next or the previous frame's time.
    std::optional<double> nextFrameTime(double t_s) const;
    std::optional<double> previousFrameTime(double t_s) const;
    // The decoded picture (BGR) of frame `index`; empty when its bytes are missing or damaged
    // (lastError() then says why if the database could not be read).
    cv::Mat frameImage(std::size_t index);

    // The telemetry sample at t (the last at or before t); nullopt when there is none or the
    // database could not be read (lastError()).
    std::optional<TelemetrySample> sampleAt(double t_s);

    // The last read error met while replaying (a damaged page found after opening); the
    // review shows it instead of failing.
    const std::string& lastError() const { return last_error_; }

    const std::vector<SessionEvent>& events() const { return events_; }
    // Plans and replans up to t, oldest first: the last one is the plan in force at t.
    std::vector<RecordedPlan> plansUpTo(double t_s) const;
    // The scenario's scene with the workspace and target changes up to t applied.
    RecordedScene sceneAt(double t_s) const;

    // DC reference and omega (Fig. 9), then the insertion control errors beta, x, y and nu
    // (Fig. 10) in degrees, millimetres and mm/s.
    const std::vector<PlotSeries>& plots() const { return plots_; }

  private:
    void loadPlots(std::size_t buckets);

    SessionReader reader_;
    SessionSummary summary_;
    std::vector<FrameEntry> frames_;
    std::vector<SessionEvent> events_;
    std::vector<std::pair<double, RecordedPlan>> plans_;
    RecordedScene initial_scene_;
    std::vector<PlotSeries> plots_;
    std::optional<std::size_t> decoded_index_;
    cv::Mat decoded_;
    std::string last_error_;
};

}  // namespace needlesteer
