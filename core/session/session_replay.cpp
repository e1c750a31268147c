#include "core/session/session_replay.h"

#include <algorithm>
#include <cmath>

#include "core/common/angles.h"
#include "core/session/frame_codec.h"
#include "core/session/session_error.h"
#include "core/session/sqlite_handle.h"

namespace needlesteer {

namespace {

// Min/max decimation: per time bucket the smallest and the largest value, in their time
// order, so square waves (omega) and spikes (errors) keep their envelope when 300,000
// samples become a few thousand points.
class Decimator {
  public:
    Decimator(PlotSeries& out, double start, double bucket, long buckets)
        : out_(out), start_(start), bucket_(bucket), last_bucket_(buckets - 1) {}

    void add(double t, double v) {
        // The session's last instant belongs to the last bucket, not one past it.
        const long b = bucket_ > 0 ? std::min(last_bucket_,
                                              static_cast<long>(std::floor((t - start_) / bucket_)))
                                   : 0;
        if (b != current_ && count_ > 0) {
            flush();
        }
        current_ = b;
        if (count_ == 0 || v < min_v_) {
            min_t_ = t;
            min_v_ = v;
        }
        if (count_ == 0 || v > max_v_) {
            max_t_ = t;
            max_v_ = v;
        }
        ++count_;
    }
    void flush() {
        if (count_ == 0) {
            return;
        }
        const bool min_first = min_t_ <= max_t_;
        push(min_first ? min_t_ : max_t_, min_first ? min_v_ : max_v_);
        if (count_ > 1 && min_t_ != max_t_) {
            push(min_first ? max_t_ : min_t_, min_first ? max_v_ : min_v_);
        }
        count_ = 0;
    }

  private:
    void push(double t, double v) {
        out_.t_s.push_back(t);
        out_.value.push_back(v);
    }
    PlotSeries& out_;
    double start_, bucket_;
    long last_bucket_;
    long current_ = 0;
    long count_ = 0;
    double min_t_ = 0, min_v_ = 0, max_t_ = 0, max_v_ = 0;
};

}  // namespace

SessionReplay::SessionReplay(const std::filesystem::path& file, std::size_t plot_buckets,
                             bool verify)
    : reader_(file, verify) {
    summary_ = reader_.summary();
    frames_ = reader_.frameIndex();
    events_ = reader_.events();
    for (const SessionEvent& e : events_) {
        if (e.kind == EventKind::Plan || e.kind == EventKind::Replan) {
            if (auto plan = parsePlanPayload(e.payload_json)) {
                plans_.emplace_back(e.t_s, std::move(*plan));
            }
        }
    }
    initial_scene_ = sceneFromScenarioJson(reader_.info().scenario_json);
    loadPlots(std::max<std::size_t>(plot_buckets, 1));
}

void SessionReplay::loadPlots(std::size_t buckets) {
    plots_ = {{"DC reference", "", {}, {}},  {"omega", "rad/s", {}, {}},
              {"beta error", "deg", {}, {}}, {"x error", "mm", {}, {}},
              {"y error", "mm", {}, {}},     {"nu error", "mm/s", {}, {}}};
    const double span = summary_.end_s - summary_.start_s;
    const double bucket = span > 0 ? span / static_cast<double>(buckets) : 0.0;
    std::vector<Decimator> decimators;
    for (PlotSeries& series : plots_) {
        decimators.emplace_back(series, summary_.start_s, bucket, static_cast<long>(buckets));
    }
    // Only the plotted columns: reading 7 of the 37 columns keeps opening a long session
    // quick.
    const double mm_per_m = 1000.0;
    reader_.forEachTelemetryColumns({"t_s", "dc_reference", "omega_rad_s", "error_beta_rad",
                                     "error_x_m", "error_y_m", "error_nu_m_s"},
                                    [&](const std::vector<double>& v) {
                                        const double t = v[0];
                                        decimators[0].add(t, v[1]);
                                        decimators[1].add(t, v[2]);
                                        decimators[2].add(t, radToDeg(v[3]));
                                        decimators[3].add(t, v[4] * mm_per_m);
                                        decimators[4].add(t, v[5] * mm_per_m);
                                        decimators[5].add(t, v[6] * mm_per_m);
                                    });
    for (Decimator& d : decimators) {
        d.flush();
    }
}

std::optional<std::size_t> SessionReplay::frameIndexAt(double t_s) const {
    if (frames_.empty()) {
        return std::nullopt;
    }
    const auto after = std::upper_bound(frames_.begin(), frames_.end(), t_s,
                                        [](double t, const FrameEntry& f) { return t < f.t_s; });
    if (after == frames_.begin()) {
        return 0;
    }
    return static_cast<std::size_t>(after - frames_.begin() - 1);
}

std::optional<double> SessionReplay::nextFrameTime(double t_s) const {
    const auto shown = frameIndexAt(t_s);
    if (!shown) {
        return std::nullopt;
    }
    // Before the first frame, the next one is the first.
    if (t_s < frames_[*shown].t_s) {
        return frames_[*shown].t_s;
    }
    for (std::size_t i = *shown + 1; i < frames_.size(); ++i) {
        if (frames_[i].t_s > frames_[*shown].t_s) {
            return frames_[i].t_s;
        }
    }
    return std::nullopt;
}

std::optional<double> SessionReplay::previousFrameTime(double t_s) const {
    const auto shown = frameIndexAt(t_s);
    if (!shown || *shown == 0) {
        return std::nullopt;
    }
    return frames_[*shown - 1].t_s;
}

cv::Mat SessionReplay::frameImage(std::size_t index) {
    if (index >= frames_.size()) {
        return {};
    }
    if (decoded_index_ != index) {
        const auto frame = reader_.frameById(frames_[index].id);
        decoded_ = frame ? decodeFrame(*frame) : cv::Mat();
        decoded_index_ = index;
    }
    return decoded_;
}

std::optional<TelemetrySample> SessionReplay::sampleAt(double t_s) {
    return reader_.telemetryAt(t_s);
}

std::vector<RecordedPlan> SessionReplay::plansUpTo(double t_s) const {
    std::vector<RecordedPlan> out;
    for (const auto& [t, plan] : plans_) {
        if (t <= t_s) {
            out.push_back(plan);
        }
    }
    return out;
}

RecordedScene SessionReplay::sceneAt(double t_s) const {
    RecordedScene scene = initial_scene_;
    for (const SessionEvent& e : events_) {
        if (e.t_s > t_s) {
            break;
        }
        applySceneEvent(scene, e);
    }
    return scene;
}

}  // namespace needlesteer
