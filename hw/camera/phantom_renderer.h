#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/scenario/simulated_webcam.h"
#include "core/vision/camera_model.h"
#include "hw/camera/lens_warp.h"
#include "hw/camera/phantom_scene.h"
#include "hw/camera/pinhole_camera.h"

// Draws what the simulated webcam sees of a PhantomScene: a translucent phantom block with
// its texture, air bubbles and the faint tracks of earlier needles, obstacles as darker
// tinted inclusions, soft shadows, a chessboard when shown, and the needle as a dark
// polished cylinder lit from one side (needle_shading.h), all through the perspective of
// a PinholeCamera and then its lens distortion (lens_warp.h), with defocus blur,
// vignetting, a slow lighting drift, the auto-exposure and white balance of the webcam,
// sensor noise and MJPEG compression (webcam_response.h). Rendering is deterministic given
// the seed, the frame's time and its index. What does not change between frames
// (everything but the needle, the light, the camera's gains, the noise and the
// compression) is drawn once per scene.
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
    bool real_time = false;  // grab() waits until each frame's wall-clock delivery time
    SimulatedWebcam webcam;  // lens, exposure, light, compression, latency: a real webcam's
};

// The simulated camera's lens, in its pixels: the pinhole's camera matrix with the
// webcam's distortion. The truth: tests compare against it; the tracker never sees it.
vision::CameraModel lensOf(const SimulatedCameraConfig& config);

class PhantomRenderer {
  public:
    explicit PhantomRenderer(const SimulatedCameraConfig& config);

    // Draws the scene's static layer; the scene's own needle is ignored (render takes it).
    void setScene(const PhantomScene& scene);

    // Renders frame `frame_index` at simulated time `t_s` with the needle along
    // `needle_mm` into `out` (8-bit BGR, the camera's size). With a `region` (image px),
    // only its pixels are rendered, each exactly as the whole frame's render gives it (the
    // compression is redone over the region widened to whole blocks and one block more);
    // the rest of `out` is left undefined.
    void render(const std::vector<Eigen::Vector2d>& needle_mm, double t_s, std::int64_t frame_index,
                cv::Mat& out, const cv::Rect& region = {}) const;

    const SimulatedCameraConfig& config() const { return config_; }
    // The true plane-mm -> image-px homography (the simulation's truth: tests compare
    // against it; the tracker never sees it).
    // Before the lens: the pinhole's pixels. truePixelOf is where the camera shows a plane
    // point, lens included.
    const Eigen::Matrix3d& planeToImage() const { return plane_to_image_; }
    Eigen::Vector2d truePixelOf(const Eigen::Vector2d& plane_mm) const;
    const vision::CameraModel& lens() const { return lens_.lens(); }

  private:
    SimulatedCameraConfig config_;
    Eigen::Matrix3d plane_to_image_;
    double needle_diameter_mm_ = 0.8;
    LensWarp lens_;
    cv::Mat static_layer_;  // CV_8UC3, through the lens
    cv::Mat noise_;         // CV_8SC1, a margin larger than one frame's samples
    mutable std::vector<unsigned char> jpeg_buffer_;
};

}  // namespace needlesteer::camera
