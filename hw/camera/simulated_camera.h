#pragma once

#include <chrono>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "hw/camera/camera_source.h"
#include "hw/camera/phantom_renderer.h"
#include "hw/camera/phantom_scene.h"

// The simulated webcam of the simulated rig: frame k is exposed at k / fps (its `t_s`, the
// capture time) and delivered frameLatencyS later (webcam_response.h), never before the frame
// ahead of it. The rig (another thread) calls setScene / setNeedle; the camera thread calls
// grab(). With `real_time` set, grab() runs on the wall clock like a real camera: each frame is
// exposed at its instant — the exposure hook runs first, so the owner can hand over the needle
// of that instant, and the scene is rendered then — and handed over only at its delivery time,
// so a frame 100 ms late shows the needle of 100 ms ago. Exposures due while earlier frames are
// still in flight are taken in between; a camera that cannot render at its frame rate drops
// frames, as a webcam does. Without `real_time`, grab() renders the latest scene at once, so a
// test or a simulation faster than real time runs at full speed (the simulator models the
// latency itself, sim/simulated_vision.h).
namespace needlesteer::camera {

class SimulatedCamera final : public CameraSource {
  public:
    explicit SimulatedCamera(const SimulatedCameraConfig& config = {},
                             const PhantomScene& scene = {});

    std::string id() const override { return "sim"; }
    cv::Size imageSize() const override { return config_.camera.image_size; }
    double framesPerSecond() const override { return config_.fps; }
    GrabResult grab() override;

    // Thread-safe: take effect at the next grab().
    void setScene(const PhantomScene& scene);
    void setNeedle(const std::vector<Eigen::Vector2d>& needle_mm);
    void showChessboard(bool shown);
    // Real time: called on the grab() thread just before each exposure (set it from that
    // thread, before grabbing).
    void setExposureHook(std::function<void()> hook) { exposure_hook_ = std::move(hook); }
    // The mean exposure-to-delivery delay from the next exposure on (a new insertion's drawn
    // camera), replacing the webcam's `latency_ms`; the jitter stays. Thread-safe.
    void setLatencyMs(double mean_ms);

    // Renders one frame of `scene` (its needle included) directly, without the frame
    // clock: for a simulator that steps the camera itself. The static layer is redrawn
    // only when the scene differs from the last one by more than its needle. Call from the
    // thread that calls grab().
    vision::CameraFrame render(const PhantomScene& scene, double t_s, std::int64_t index);
    // The same frame's `region` only (empty: all of it), into `image` (the camera's size; the
    // pixels inside the region are the whole frame's, the others undefined): for a simulator
    // whose tracker reads a region of interest.
    void render(const PhantomScene& scene, double t_s, std::int64_t index, const cv::Rect& region,
                cv::Mat& image);

    // The simulation's truth (plane mm -> image px): for tests, never for the tracker.
    // Before the lens (the pinhole's pixels); truePixelOf includes the lens.
    Eigen::Matrix3d truePlaneToImage() const { return renderer_.planeToImage(); }
    Eigen::Vector2d truePixelOf(const Eigen::Vector2d& plane_mm) const {
        return renderer_.truePixelOf(plane_mm);
    }
    const vision::CameraModel& trueLens() const { return renderer_.lens(); }
    const SimulatedCameraConfig& config() const { return config_; }
    // The exposure-to-delivery delay of frame `index` (s).
    double latencyOf(std::int64_t index) const;

  private:
    struct InFlight {
        vision::CameraFrame frame;
        double delivery_s = 0.0;  // from start_
    };
    // The scene the rig set last (its static layer redrawn when it changed) and its needle.
    std::vector<Eigen::Vector2d> latestNeedle();
    // render(): takes `scene` as the latest, its static layer redrawn when it changed.
    void adoptScene(const PhantomScene& scene);
    GrabResult grabRealTime();
    void expose(double exposure_s);
    void sleepUntil(double since_start_s) const;

    SimulatedCameraConfig config_;
    mutable std::mutex mutex_;  // guards scene_, scene_changed_, latency_ms_ (not real-time)
    PhantomScene scene_;
    bool scene_changed_ = true;
    std::optional<double> latency_ms_;  // guarded by mutex_; setLatencyMs
    PhantomRenderer renderer_;
    std::int64_t next_index_ = 0;
    std::chrono::steady_clock::time_point start_;
    std::function<void()> exposure_hook_;
    std::deque<InFlight> in_flight_;  // real time: exposed, not yet delivered
};

}  // namespace needlesteer::camera
