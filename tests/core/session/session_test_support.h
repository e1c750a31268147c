#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/control/telemetry.h"
#include "tests/support/scratch_dir.h"

// Fixtures shared by the session tests: a scratch folder, telemetry samples whose every
// field differs and depends on the index, and synthetic camera frames.
namespace needlesteer::test {

using ScratchDir = test::ScratchDir;

// Sample i at 1 kHz; each field a different function of i, so a swapped or dropped column
// shows up as a mismatch.
inline TelemetrySample makeSample(int i) {
    TelemetrySample s;
    s.t_s = i * 0.001;
    for (int j = 0; j < 6; ++j) {
        s.joint_measured[static_cast<std::size_t>(j)] = 0.1 * j + 1e-4 * i;
        s.joint_commanded[static_cast<std::size_t>(j)] = -0.2 * j + 2e-4 * i;
    }
    for (int j = 0; j < 4; ++j) {
        s.task_value[static_cast<std::size_t>(j)] = 1.5 * j - 3e-5 * i;
        s.task_error[static_cast<std::size_t>(j)] = 1e-6 * (i % 97) - 0.25 * j;
    }
    s.fsm_state = static_cast<DutyCycleState>(i % 4);
    s.dc_reference = (i % 101) / 100.0;
    s.direction = (i % 2 == 0) ? 1 : -1;
    s.omega_rad_s = (i % 3 == 0) ? 6.283185307179586 : 0.0;
    s.nu_mm_s = 1.0 + 1e-3 * (i % 50);
    s.insertion_depth_mm = 0.002 * i;
    s.model_tip_x_mm = 40.0 + 1e-3 * i;
    s.model_tip_y_mm = 5.0 + 2e-3 * i;
    s.model_tip_angle_rad = 1.5707963 + 1e-5 * i;
    s.measured_tip_valid = (i % 5 == 0);
    s.measured_tip_x_mm = 40.1 + 1e-3 * i;
    s.measured_tip_y_mm = 5.1 + 2e-3 * i;
    s.measured_tip_angle_rad = 1.56 + 1e-5 * i;
    s.cycle_work_us = 12.5 + (i % 7);
    s.wake_latency_us = 3.25 + (i % 11);
    s.fault_flags = static_cast<std::uint32_t>(i % 3 == 2 ? 0x80000001u : 0u);
    return s;
}

// A phantom-like image: a gradient with a dark needle line whose length encodes `index`,
// so a decoded frame can be told apart from its neighbours.
inline cv::Mat makeFrame(int index, int width = 320, int height = 180) {
    cv::Mat image(height, width, CV_8UC3);
    for (int y = 0; y < height; ++y) {
        image.row(y).setTo(cv::Scalar(200 - y / 4, 190 - y / 5, 180));
    }
    const int length = 10 + (index * 7) % (height - 20);
    cv::line(image, {width / 2, 0}, {width / 2, length}, cv::Scalar(20, 20, 20), 5);
    return image;
}

// Row of the bottom of the needle line in a (decoded) frame: the last row whose centre
// pixel is dark.
inline int needleLength(const cv::Mat& image) {
    int last = -1;
    for (int y = 0; y < image.rows; ++y) {
        const cv::Vec3b p = image.at<cv::Vec3b>(y, image.cols / 2);
        if (p[0] < 100 && p[1] < 100 && p[2] < 100) {
            last = y;
        }
    }
    return last;
}

}  // namespace needlesteer::test
