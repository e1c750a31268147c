#include "hw/camera/recorded_camera.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace needlesteer::camera {
namespace {

namespace fs = std::filesystem;

cv::Mat toBgr(const cv::Mat& image) {
    if (image.channels() == 3) {
        return image;
    }
    cv::Mat bgr;
    cv::cvtColor(image, bgr, image.channels() == 4 ? cv::COLOR_BGRA2BGR : cv::COLOR_GRAY2BGR);
    return bgr;
}

}  // namespace

bool isImageFileName(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" ||
           ext == ".tiff" || ext == ".ppm" || ext == ".pgm";
}

RecordedCamera::RecordedCamera(const std::string& path, double fps) : path_(path), fps_(fps) {
    if (!(fps > 0.0)) {
        throw CameraError(path + ": the frame rate must be positive");
    }
    std::error_code ec;
    if (!fs::exists(path, ec)) {
        throw CameraError(path + ": no such file or directory");
    }
    if (fs::is_directory(path, ec)) {
        for (const auto& entry : fs::directory_iterator(path, ec)) {
            if (entry.is_regular_file() && isImageFileName(entry.path().string())) {
                files_.push_back(entry.path().string());
            }
        }
        std::sort(files_.begin(), files_.end());
        if (files_.empty()) {
            throw CameraError(path + ": the directory holds no image (png, jpg, bmp, tif, ppm)");
        }
        const cv::Mat first = cv::imread(files_.front(), cv::IMREAD_COLOR);
        if (first.empty()) {
            throw CameraError(files_.front() + ": not a readable image");
        }
        size_ = first.size();
        return;
    }
    // FFmpeg only: CAP_ANY would also try GStreamer and gPhoto2, which probe the USB bus for
    // cameras (slow, and their plugins leak what they find) before reading a file.
    if (!video_.open(path, cv::CAP_FFMPEG) || !video_.isOpened()) {
        throw CameraError(path + ": not a video file OpenCV can read");
    }
    if (!video_.read(first_video_frame_) || first_video_frame_.empty()) {
        throw CameraError(path + ": the video holds no frame");
    }
    size_ = first_video_frame_.size();
    const double video_fps = video_.get(cv::CAP_PROP_FPS);
    if (video_fps > 0.0 && video_fps < 1000.0) {
        fps_ = video_fps;
    }
}

long RecordedCamera::frameCount() const {
    if (isImageSequence()) {
        return static_cast<long>(files_.size());
    }
    const double n = video_.get(cv::CAP_PROP_FRAME_COUNT);
    return n > 0.0 ? static_cast<long>(n) : -1;
}

GrabResult RecordedCamera::grab() {
    return isImageSequence() ? grabImage() : grabVideo();
}

GrabResult RecordedCamera::grabImage() {
    GrabResult result;
    if (next_file_ >= files_.size()) {
        result.status = GrabStatus::EndOfStream;
        return result;
    }
    const std::string& file = files_[next_file_++];
    cv::Mat image = cv::imread(file, cv::IMREAD_COLOR);
    if (image.empty()) {
        result.status = GrabStatus::Failed;
        result.message = file + ": not a readable image";
        return result;
    }
    if (image.size() != size_) {
        result.status = GrabStatus::Failed;
        result.message = file + ": " + std::to_string(image.cols) + "x" +
                         std::to_string(image.rows) + " pixels, but the sequence is " +
                         std::to_string(size_.width) + "x" + std::to_string(size_.height);
        return result;
    }
    result.status = GrabStatus::Frame;
    result.frame.image = toBgr(image);
    result.frame.index = next_index_++;
    result.frame.t_s = static_cast<double>(result.frame.index) / fps_;
    return result;
}

GrabResult RecordedCamera::grabVideo() {
    GrabResult result;
    cv::Mat image;
    if (!first_video_frame_.empty()) {
        image = first_video_frame_;
        first_video_frame_.release();
    } else if (!video_.read(image) || image.empty()) {
        result.status = GrabStatus::EndOfStream;
        return result;
    }
    result.status = GrabStatus::Frame;
    result.frame.image = toBgr(image);
    result.frame.index = next_index_++;
    // Container timestamps when present; else the nominal rate.
    const double ms = video_.get(cv::CAP_PROP_POS_MSEC);
    const double nominal = static_cast<double>(result.frame.index) / fps_;
    result.frame.t_s = result.frame.index == 0 ? 0.0 : (ms > 0.0 ? ms / 1000.0 : nominal);
    return result;
}

}  // namespace needlesteer::camera
