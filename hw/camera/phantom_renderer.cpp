#include "hw/camera/phantom_renderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "core/common/angles.h"
#include "hw/camera/gel_history.h"
#include "hw/camera/needle_shading.h"
#include "hw/camera/webcam_response.h"

namespace needlesteer::camera {
namespace {

constexpr int kShift = 8;  // sub-pixel bits of cv::fillPoly coordinates
constexpr double kShiftScale = 1 << kShift;
constexpr int kNoiseMargin = 32;  // per-frame offsets into the noise pattern

// Colours (BGR) of what a webcam sees in front of the rig.
const cv::Vec3f kBackground(62.0F, 58.0F, 55.0F);      // the dark room behind the phantom
const cv::Vec3f kPhantom(200.0F, 214.0F, 222.0F);      // translucent plastisol, lit
const cv::Vec3f kObstacleTint(80.0F, 110.0F, 175.0F);  // a red-brown inclusion
const cv::Vec3f kPaper(236.0F, 238.0F, 236.0F);
const cv::Vec3f kInk(28.0F, 28.0F, 30.0F);

// The pixels a render of `region` computes: the region itself, or, with compression, the
// region widened to the 16 px blocks it touches (the MCUs of 4:2:0 JPEG, counted from the
// frame's corner as the encoder counts them) and one block more on every side. The encoder
// codes each block on its own and the decoder's chroma upsampling reads one chroma sample
// across a block's edge, so inside the region the pixels come out as the whole frame's do.
cv::Rect renderedRegion(const cv::Rect& region, const cv::Rect& whole, bool compressed) {
    const cv::Rect asked = region.empty() ? whole : region & whole;
    if (!compressed || asked.empty() || asked == whole) {
        return asked;
    }
    constexpr int kBlock = 16;
    const auto down = [](int v) { return (v / kBlock - 1) * kBlock; };
    const auto up = [](int v) { return ((v + kBlock - 1) / kBlock + 1) * kBlock; };
    return cv::Rect(cv::Point(down(asked.x), down(asked.y)),
                    cv::Point(up(asked.x + asked.width), up(asked.y + asked.height))) &
           whole;
}

// splitmix64: a stateless hash, so a frame's noise depends only on seed and index.
std::uint64_t mix(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ULL;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
}

Eigen::Vector2d project(const Eigen::Matrix3d& h, const Eigen::Vector2d& p) {
    return (h * p.homogeneous()).hnormalized();
}

std::vector<cv::Point> toImagePoints(const Eigen::Matrix3d& h,
                                     const std::vector<Eigen::Vector2d>& plane_mm,
                                     const cv::Point2d& offset = {0.0, 0.0}) {
    std::vector<cv::Point> points;
    points.reserve(plane_mm.size());
    for (const Eigen::Vector2d& p : plane_mm) {
        const Eigen::Vector2d q = project(h, p);
        points.emplace_back(static_cast<int>(std::lround((q.x() - offset.x) * kShiftScale)),
                            static_cast<int>(std::lround((q.y() - offset.y) * kShiftScale)));
    }
    return points;
}

std::vector<Eigen::Vector2d> outlineOf(const Obstacle& obstacle) {
    if (const auto* circle = std::get_if<Circle>(&obstacle.shape)) {
        std::vector<Eigen::Vector2d> points;
        constexpr int kSegments = 96;
        for (int i = 0; i < kSegments; ++i) {
            const double a = 2.0 * kPi * i / kSegments;
            points.push_back(circle->center +
                             circle->radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
        }
        return points;
    }
    return std::get<Polygon>(obstacle.shape).vertices;
}

// Coverage (0..255) of one or more plane polygons, in image space, by 4 x 4 supersampling
// over their bounding box. (OpenCV's anti-aliased fill widens shapes by about half a pixel,
// unevenly enough to move chessboard corners by tenths of a pixel.)
cv::Mat coverage(cv::Size size, const Eigen::Matrix3d& h,
                 const std::vector<std::vector<Eigen::Vector2d>>& polygons) {
    constexpr int kFactor = 4;
    cv::Mat mask = cv::Mat::zeros(size, CV_8UC1);
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    std::vector<std::vector<Eigen::Vector2d>> projected;
    for (const auto& polygon : polygons) {
        if (polygon.size() < 3) {
            continue;
        }
        projected.emplace_back();
        for (const Eigen::Vector2d& p : polygon) {
            const Eigen::Vector2d q = project(h, p);
            projected.back().push_back(q);
            x0 = std::min(x0, q.x());
            y0 = std::min(y0, q.y());
            x1 = std::max(x1, q.x());
            y1 = std::max(y1, q.y());
        }
    }
    if (projected.empty()) {
        return mask;
    }
    const cv::Rect box =
        cv::Rect(
            cv::Point(static_cast<int>(std::floor(x0)) - 1, static_cast<int>(std::floor(y0)) - 1),
            cv::Point(static_cast<int>(std::ceil(x1)) + 2, static_cast<int>(std::ceil(y1)) + 2)) &
        cv::Rect(cv::Point(0, 0), size);
    if (box.area() <= 0) {
        return mask;
    }
    // Image pixel c covers [c - 0.5, c + 0.5); its sub-sample q (0..3) has its centre at
    // c - 0.5 + (q + 0.5) / 4, which is fine pixel 4 (c - box.x) + q.
    std::vector<std::vector<cv::Point>> fine;
    for (const auto& polygon : projected) {
        fine.emplace_back();
        for (const Eigen::Vector2d& q : polygon) {
            fine.back().emplace_back(static_cast<int>(std::lround(
                                         ((q.x() - box.x + 0.5) * kFactor - 0.5) * kShiftScale)),
                                     static_cast<int>(std::lround(
                                         ((q.y() - box.y + 0.5) * kFactor - 0.5) * kShiftScale)));
        }
    }
    cv::Mat big = cv::Mat::zeros(box.height * kFactor, box.width * kFactor, CV_8UC1);
    cv::fillPoly(big, fine, cv::Scalar(255), cv::LINE_8, kShift);
    cv::Mat small;
    cv::resize(big, small, box.size(), 0.0, 0.0, cv::INTER_AREA);
    small.copyTo(mask(box));
    return mask;
}

// img = img (1 - a m) + colour a m, with m the coverage in [0, 1].
void blend(cv::Mat& img, const cv::Mat& mask, const cv::Vec3f& colour, double alpha) {
    for (int r = 0; r < img.rows; ++r) {
        auto* p = img.ptr<cv::Vec3f>(r);
        const auto* m = mask.ptr<std::uint8_t>(r);
        for (int c = 0; c < img.cols; ++c) {
            if (m[c] == 0) {
                continue;
            }
            const float a = static_cast<float>(alpha) * m[c] / 255.0F;
            p[c] = p[c] * (1.0F - a) + colour * a;
        }
    }
}

// img *= 1 - amount m: light taken away (shadows, bubbles, the needle).
void darken(cv::Mat& img, const cv::Mat& mask, double amount) {
    for (int r = 0; r < img.rows; ++r) {
        auto* p = img.ptr<cv::Vec3f>(r);
        const auto* m = mask.ptr<std::uint8_t>(r);
        for (int c = 0; c < img.cols; ++c) {
            if (m[c] != 0) {
                p[c] *= 1.0F - static_cast<float>(amount) * m[c] / 255.0F;
            }
        }
    }
}

bool insidePolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
    bool inside = false;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const Eigen::Vector2d& a = polygon[i];
        const Eigen::Vector2d& b = polygon[j];
        if ((a.y() > p.y()) != (b.y() > p.y()) &&
            p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
            inside = !inside;
        }
    }
    return inside;
}

}  // namespace

vision::CameraModel lensOf(const SimulatedCameraConfig& config) {
    vision::CameraModel lens =
        vision::CameraModel::centred(config.camera.image_size, config.camera.focalLengthPx());
    lens.k1 = config.webcam.k1;
    lens.k2 = config.webcam.k2;
    lens.p1 = config.webcam.p1;
    lens.p2 = config.webcam.p2;
    return lens;
}

PhantomRenderer::PhantomRenderer(const SimulatedCameraConfig& config)
    : config_(config),
      plane_to_image_(config.camera.planeToImage()),
      lens_(lensOf(config), config.camera.image_size) {
    const cv::Size size = config.camera.image_size;
    if (size.width <= 0 || size.height <= 0 || size.area() > 40'000'000) {
        throw std::invalid_argument(
            "simulated camera: image size must be positive and at most 40 Mpx");
    }
    if (!(config.fps > 0.0) || !(config.camera.distance_mm > 0.0)) {
        throw std::invalid_argument("simulated camera: frame rate and distance must be positive");
    }
    cv::RNG rng(config.seed);
    cv::Mat gaussian(size.height + kNoiseMargin, (size.width + kNoiseMargin) * 3, CV_32FC1);
    rng.fill(gaussian, cv::RNG::NORMAL, 0.0, std::max(0.0, config.noise_sigma));
    gaussian.convertTo(noise_, CV_8SC1);  // saturates at +-127
    if (const std::string why = lens_.lens().invalidReason(size); !why.empty()) {
        throw std::invalid_argument("simulated camera: " + why);
    }
    setScene(PhantomScene{});
}

Eigen::Vector2d PhantomRenderer::truePixelOf(const Eigen::Vector2d& plane_mm) const {
    return lens_.lens().distortPixel(project(plane_to_image_, plane_mm));
}

void PhantomRenderer::setScene(const PhantomScene& scene) {
    const cv::Size size = config_.camera.image_size;
    const Eigen::Matrix3d& h = plane_to_image_;
    const double px_per_mm = config_.camera.focalLengthPx() / config_.camera.distance_mm;
    needle_diameter_mm_ = scene.needle_diameter_mm;
    cv::RNG rng(mix(config_.seed ^ 0x5CE4E));

    cv::Mat img(size, CV_32FC3, cv::Scalar(kBackground[0], kBackground[1], kBackground[2]));
    // A faint gradient on the wall behind.
    for (int r = 0; r < img.rows; ++r) {
        auto* p = img.ptr<cv::Vec3f>(r);
        const float f = 0.85F + 0.3F * static_cast<float>(r) / static_cast<float>(img.rows);
        for (int c = 0; c < img.cols; ++c) {
            p[c] *= f;
        }
    }

    if (scene.phantom.vertices.size() >= 3) {
        const cv::Mat block = coverage(size, h, {scene.phantom.vertices});
        blend(img, block, kPhantom, 0.92);
        // Plastisol is not uniform: a low-frequency texture of a few percent.
        cv::Mat coarse(9, 16, CV_32FC1);
        rng.fill(coarse, cv::RNG::UNIFORM, -1.0, 1.0);
        cv::Mat texture;
        cv::resize(coarse, texture, size, 0.0, 0.0, cv::INTER_CUBIC);
        for (int r = 0; r < img.rows; ++r) {
            auto* p = img.ptr<cv::Vec3f>(r);
            const auto* m = block.ptr<std::uint8_t>(r);
            const auto* t = texture.ptr<float>(r);
            for (int c = 0; c < img.cols; ++c) {
                p[c] *= 1.0F + 0.035F * t[c] * m[c] / 255.0F;
            }
        }
        // Small bubbles and PVC grains, faint dark dots.
        double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
        for (const Eigen::Vector2d& v : scene.phantom.vertices) {
            x0 = std::min(x0, v.x());
            y0 = std::min(y0, v.y());
            x1 = std::max(x1, v.x());
            y1 = std::max(y1, v.y());
        }
        const int specks = static_cast<int>((x1 - x0) * (y1 - y0) / 300.0);
        cv::Mat dots = cv::Mat::zeros(size, CV_8UC1);
        for (int i = 0; i < specks; ++i) {
            const Eigen::Vector2d p(rng.uniform(x0, x1), rng.uniform(y0, y1));
            if (!insidePolygon(scene.phantom.vertices, p)) {
                continue;
            }
            const Eigen::Vector2d q = project(h, p);
            const double radius_px = rng.uniform(0.15, 0.4) * px_per_mm;
            const int level = rng.uniform(60, 130);
            cv::circle(dots,
                       cv::Point(static_cast<int>(std::lround(q.x() * kShiftScale)),
                                 static_cast<int>(std::lround(q.y() * kShiftScale))),
                       static_cast<int>(std::lround(radius_px * kShiftScale)), cv::Scalar(level),
                       cv::FILLED, cv::LINE_AA, kShift);
        }
        darken(img, dots, 1.0);
    }

    drawGelHistory(img, scene, h, px_per_mm, rng, config_.webcam);

    for (const Obstacle& obstacle : scene.obstacles) {
        const std::vector<Eigen::Vector2d> outline = outlineOf(obstacle);
        blend(img, coverage(size, h, {outline}), kObstacleTint, 0.6);
        cv::Mat rim = cv::Mat::zeros(size, CV_8UC1);
        cv::polylines(rim, std::vector<std::vector<cv::Point>>{toImagePoints(h, outline)}, true,
                      cv::Scalar(255), 2, cv::LINE_AA, kShift);
        darken(img, rim, 0.2);
    }

    if (scene.show_chessboard) {
        const BoardPlacement& b = scene.chessboard;
        const double s = b.spec.square_mm;
        const Eigen::Rotation2Dd rotation(degToRad(b.angle_deg));
        const auto to_plane = [&](double bx, double by) {
            return Eigen::Vector2d(b.origin_mm + rotation * Eigen::Vector2d(bx, by));
        };
        // Squares from corner index -1 to cols (rows): (cols + 1) x (rows + 1) squares,
        // on paper with a margin of 0.8 square.
        const double m = 0.8 * s;
        const double x_lo = -s - m, y_lo = -s - m;
        const double x_hi = b.spec.cols * s + m, y_hi = b.spec.rows * s + m;
        blend(img,
              coverage(size, h,
                       {{to_plane(x_lo, y_lo), to_plane(x_hi, y_lo), to_plane(x_hi, y_hi),
                         to_plane(x_lo, y_hi)}}),
              kPaper, 1.0);
        std::vector<std::vector<Eigen::Vector2d>> black;
        for (int j = -1; j < b.spec.rows; ++j) {
            for (int i = -1; i < b.spec.cols; ++i) {
                if (((i + j) & 1) != 0) {
                    continue;
                }
                black.push_back({to_plane(i * s, j * s), to_plane((i + 1) * s, j * s),
                                 to_plane((i + 1) * s, (j + 1) * s), to_plane(i * s, (j + 1) * s)});
            }
        }
        blend(img, coverage(size, h, black), kInk, 1.0);
    }

    for (const Shadow& shadow : scene.shadows) {
        cv::Mat mask = coverage(size, h, {shadow.region.vertices});
        const double sigma = std::max(0.5, 0.5 * shadow.softness_mm * px_per_mm);
        cv::GaussianBlur(mask, mask, cv::Size(0, 0), sigma);
        darken(img, mask, std::clamp(shadow.darkness, 0.0, 0.95));
    }

    if (config_.blur_sigma_px > 0.0) {
        cv::GaussianBlur(img, img, cv::Size(0, 0), config_.blur_sigma_px);
    }
    cv::Mat seen;
    lens_.warp(img, seen);
    // Vignetting: the lens loses light towards the corners of the sensor.
    const double cx = 0.5 * size.width, cy = 0.5 * size.height;
    const double r2_max = cx * cx + cy * cy;
    for (int r = 0; r < seen.rows; ++r) {
        auto* p = seen.ptr<cv::Vec3f>(r);
        for (int c = 0; c < seen.cols; ++c) {
            const double d2 = ((c - cx) * (c - cx) + (r - cy) * (r - cy)) / r2_max;
            p[c] *= static_cast<float>(1.0 - 0.18 * d2);
        }
    }
    seen.convertTo(static_layer_, CV_8UC3);
}

void PhantomRenderer::render(const std::vector<Eigen::Vector2d>& needle_mm, double t_s,
                             std::int64_t frame_index, cv::Mat& out, const cv::Rect& region) const {
    const cv::Size size = static_layer_.size();
    const cv::Rect whole(cv::Point(0, 0), size);
    const cv::Rect work = renderedRegion(region, whole, config_.webcam.jpeg_quality > 0);
    out.create(size, CV_8UC3);
    if (work.empty()) {
        return;
    }
    static_layer_(work).copyTo(out(work));

    if (needle_mm.size() >= 2) {
        const double pad = std::ceil(4.0 * config_.blur_sigma_px) + 1.0;
        NeedleLook look;
        look.diameter_mm = needle_diameter_mm_;
        look.veil = 1.0 - std::clamp(config_.needle_opacity, 0.0, 1.0);
        look.specular = config_.webcam.specular;
        look.shininess = config_.webcam.shininess;
        const double azimuth = degToRad(config_.webcam.light_azimuth_deg);
        const double elevation = degToRad(config_.webcam.light_elevation_deg);
        look.to_light =
            Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                            std::cos(elevation) * std::sin(azimuth), -std::sin(elevation));
        cv::Rect box;
        cv::Mat field = needleLightField(plane_to_image_, needle_mm, look, pad, size, box);
        if (!field.empty()) {
            if (config_.blur_sigma_px > 0.0) {
                cv::GaussianBlur(field, field, cv::Size(0, 0), config_.blur_sigma_px);
            }
            // The lens warp is per pixel: the part of the needle's view inside the region.
            const cv::Rect seen_box = lens_.distortedBox(box) & work;
            cv::Mat seen;
            if (seen_box.area() > 0) {
                lens_.warpRegion(field, box, seen_box, seen);
                cv::Mat roi = out(seen_box);
                for (int r = 0; r < roi.rows; ++r) {
                    auto* p = roi.ptr<std::uint8_t>(r);
                    const auto* m = seen.ptr<float>(r);
                    for (int c = 0; c < roi.cols; ++c) {
                        if (m[c] == 0.0F) {
                            continue;
                        }
                        const float keep = 1.0F - m[c];
                        for (int k = 0; k < 3; ++k) {
                            p[3 * c + k] = static_cast<std::uint8_t>(
                                std::clamp(p[3 * c + k] * keep + 0.5F, 0.0F, 255.0F));
                        }
                    }
                }
            }
        }
    }

    // The slow lighting drift (brightness and a left-right gradient) and sensor noise, in
    // one pass over the frame.
    const double phase = 2.0 * kPi * t_s / config_.lighting_period_s;
    const double brightness = 1.0 + config_.lighting_drift * std::sin(phase + 0.7);
    const double gradient = config_.lighting_drift * std::sin(0.618 * phase);
    const std::uint64_t h =
        mix(config_.seed * 0x100000001B3ULL + static_cast<std::uint64_t>(frame_index));
    const int oy = static_cast<int>(h % kNoiseMargin);
    const int ox = static_cast<int>((h >> 20) % kNoiseMargin);
    const cv::Vec3f camera_gain = webcamGains(config_.webcam, config_.seed, t_s);
    std::vector<float> gain(static_cast<std::size_t>(size.width) * 3);
    for (int c = work.x; c < work.x + work.width; ++c) {
        const float g = static_cast<float>(
            brightness * (1.0 + gradient * (static_cast<double>(c) / size.width - 0.5)));
        for (int k = 0; k < 3; ++k) {
            gain[3 * static_cast<std::size_t>(c) + static_cast<std::size_t>(k)] =
                g * camera_gain[k];
        }
    }
    const int from = 3 * work.x, to = 3 * (work.x + work.width);
    for (int r = work.y; r < work.y + work.height; ++r) {
        auto* p = out.ptr<std::uint8_t>(r);
        const auto* z = noise_.ptr<std::int8_t>(r + oy) + 3 * ox;
        for (int i = from; i < to; ++i) {
            const float v = p[i] * gain[static_cast<std::size_t>(i)] + z[i] + 0.5F;
            p[i] = static_cast<std::uint8_t>(std::clamp(v, 0.0F, 255.0F));
        }
    }
    if (work == whole) {
        jpegRoundTrip(out, config_.webcam.jpeg_quality, jpeg_buffer_);
    } else {
        cv::Mat part = out(work).clone();
        jpegRoundTrip(part, config_.webcam.jpeg_quality, jpeg_buffer_);
        part.copyTo(out(work));
    }
}

}  // namespace needlesteer::camera
