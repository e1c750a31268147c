#include "hw/camera/simulated_camera.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "hw/camera/webcam_response.h"

namespace needlesteer::camera {

SimulatedCamera::SimulatedCamera(const SimulatedCameraConfig& config, const PhantomScene& scene)
    : config_(config), scene_(scene), renderer_(config) {
    renderer_.setScene(scene_);
    scene_changed_ = false;
    start_ = std::chrono::steady_clock::now();
}

void SimulatedCamera::setScene(const PhantomScene& scene) {
    const std::lock_guard<std::mutex> lock(mutex_);
    scene_ = scene;
    scene_changed_ = true;
}

void SimulatedCamera::setNeedle(const std::vector<Eigen::Vector2d>& needle_mm) {
    const std::lock_guard<std::mutex> lock(mutex_);
    scene_.needle_mm = needle_mm;
}

void SimulatedCamera::showChessboard(bool shown) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (scene_.show_chessboard != shown) {
        scene_.show_chessboard = shown;
        scene_changed_ = true;
    }
}

std::vector<Eigen::Vector2d> SimulatedCamera::latestNeedle() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (scene_changed_) {
        renderer_.setScene(scene_);
        scene_changed_ = false;
    }
    return scene_.needle_mm;
}

GrabResult SimulatedCamera::grab() {
    if (config_.real_time) {
        return grabRealTime();
    }
    const std::vector<Eigen::Vector2d> needle = latestNeedle();
    GrabResult result;
    result.status = GrabStatus::Frame;
    result.frame.index = next_index_++;
    result.frame.t_s = static_cast<double>(result.frame.index) / config_.fps;
    renderer_.render(needle, result.frame.t_s, result.frame.index, result.frame.image);
    return result;
}

GrabResult SimulatedCamera::grabRealTime() {
    for (;;) {
        const double exposure_s = static_cast<double>(next_index_) / config_.fps;
        if (!in_flight_.empty() && in_flight_.front().delivery_s <= exposure_s) {
            sleepUntil(in_flight_.front().delivery_s);
            GrabResult result;
            result.status = GrabStatus::Frame;
            result.frame = std::move(in_flight_.front().frame);
            in_flight_.pop_front();
            return result;
        }
        sleepUntil(exposure_s);
        const double now_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        if (now_s > exposure_s + 1.0 / config_.fps) {
            // Rendering fell behind the frame clock: the exposures missed are dropped, as a
            // webcam drops frames it cannot deliver.
            next_index_ = static_cast<std::int64_t>(now_s * config_.fps);
            continue;
        }
        expose(exposure_s);
    }
}

void SimulatedCamera::expose(double exposure_s) {
    if (exposure_hook_) {
        exposure_hook_();
    }
    const std::vector<Eigen::Vector2d> needle = latestNeedle();
    InFlight shot;
    shot.frame.index = next_index_++;
    shot.frame.t_s = exposure_s;
    shot.frame.steady_s =
        std::chrono::duration<double>(start_.time_since_epoch()).count() + exposure_s;
    // In order: a frame never overtakes the one exposed before it.
    const double last_delivery_s = in_flight_.empty() ? 0.0 : in_flight_.back().delivery_s;
    shot.delivery_s = std::max(last_delivery_s, exposure_s + latencyOf(shot.frame.index));
    renderer_.render(needle, exposure_s, shot.frame.index, shot.frame.image);
    in_flight_.push_back(std::move(shot));
}

void SimulatedCamera::sleepUntil(double since_start_s) const {
    std::this_thread::sleep_until(start_ +
                                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(since_start_s)));
}

void SimulatedCamera::setLatencyMs(double mean_ms) {
    if (!std::isfinite(mean_ms) || mean_ms < 0.0) {
        return;  // a drawn latency is finite and >= 0 (the key's range); keep the last one
    }
    const std::lock_guard<std::mutex> lock(mutex_);
    latency_ms_ = mean_ms;
}

double SimulatedCamera::latencyOf(std::int64_t index) const {
    SimulatedWebcam webcam = config_.webcam;
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (latency_ms_) {
            webcam.latency_ms = *latency_ms_;
        }
    }
    return frameLatencyS(webcam, config_.seed, index);
}

void SimulatedCamera::adoptScene(const PhantomScene& scene) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (scene_changed_ || !sameStaticContent(scene, scene_)) {
        renderer_.setScene(scene);
    }
    scene_ = scene;
    scene_changed_ = false;
}

vision::CameraFrame SimulatedCamera::render(const PhantomScene& scene, double t_s,
                                            std::int64_t index) {
    vision::CameraFrame frame;
    frame.t_s = t_s;
    frame.index = index;
    render(scene, t_s, index, cv::Rect(), frame.image);
    return frame;
}

void SimulatedCamera::render(const PhantomScene& scene, double t_s, std::int64_t index,
                             const cv::Rect& region, cv::Mat& image) {
    adoptScene(scene);
    renderer_.render(scene.needle_mm, t_s, index, image, region);
}

}  // namespace needlesteer::camera
