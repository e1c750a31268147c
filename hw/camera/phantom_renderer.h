#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "hw/camera/phantom_scene.h"
#include "hw/camera/pinhole_camera.h"

// Draws what the simulated webcam sees of a PhantomScene: a translucent phantom block with
// its texture and small bubbles, obstacles as darker tinted inclusions, soft shadows, a
// chessboard when shown, the needle as a thin dark curve, all through the perspective of
// a PinholeCamera, with defocus blur, vignetting, a slow lighting drift and sensor noise.
// Rendering is deterministic given the seed, the frame's time and its index. What does not
// change between frames (everything but the needle, the light drift and the noise) is
// drawn once per scene, so a 1280x720 frame costs a few milliseconds.
namespace needlesteer::camera {

struct SimulatedCameraConfig {
    PinholeCamera camera;
    double blur_sigma_px = 0.9;    // defocus
    double noise_sigma = 3.0;      // sensor noise, grey levels per channel
    double lighting_drift = 0.05;  // relative amplitude of the slow brightness change
    double lighting_period_s = 9.0;
    double needle_opacity = 0.7;  // light the wire blocks, through the phantom
    double fps = 30.0;
    std::uint64_t seed = 1;
    bool real_time = false;  // grab() waits until each frame's wall-clock time
};

class PhantomRenderer {
  public:
    explicit PhantomRenderer(const SimulatedCameraConfig& config);

    // Draws the scene's static layer; the scene's own needle is ignored (render takes it).
    void setScene(const PhantomScene& scene);

    // Renders frame `frame_index` at simulated time `t_s` with the needle along
    // `needle_mm` into `out` (8-bit BGR, the camera's size).
    void render(const std::vector<Eigen::Vector2d>& needle_mm, double t_s, std::int64_t frame_index,
                cv::Mat& out) const;

    const SimulatedCameraConfig& config() const { return config_; }
    // The true plane-mm -> image-px homography (the simulation's truth: tests compare
    // against it; the tracker never sees it).
    const Eigen::Matrix3d& planeToImage() const { return plane_to_image_; }

  private:
    SimulatedCameraConfig config_;
    Eigen::Matrix3d plane_to_image_;
    double needle_diameter_mm_ = 0.8;
    cv::Mat static_layer_;  // CV_8UC3
    cv::Mat noise_;         // CV_8SC1, a margin larger than one frame's samples
};

}  // namespace needlesteer::camera
