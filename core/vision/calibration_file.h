#pragma once

#include <stdexcept>
#include <string>

#include "core/vision/camera_calibration.h"

// Reading and writing calibration files (`needlesteer.calibration/1`, JSON; docs/vision.md).
// Loading is strict: a corrupt, truncated, incomplete or unknown-key file is refused with a
// message that names the file, the key and what was expected, never half-read.
namespace needlesteer::vision {

class CalibrationFileError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

CameraCalibration loadCalibration(const std::string& path);
CameraCalibration parseCalibration(const std::string& text, const std::string& source_name);

void saveCalibration(const CameraCalibration& calibration, const std::string& path);
std::string calibrationToJson(const CameraCalibration& calibration);

}  // namespace needlesteer::vision
