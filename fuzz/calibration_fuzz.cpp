// libFuzzer target: the calibration file parser (core/vision/calibration_file.h) on
// arbitrary text. Checks that parseCalibration either returns a calibration or throws
// CalibrationFileError: any other exception escaping, a crash, or an AddressSanitizer /
// UBSan report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/vision/calibration_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        (void)needlesteer::vision::parseCalibration(text, "fuzz.calibration.json");
    } catch (const needlesteer::vision::CalibrationFileError&) {
        // The documented refusal of a corrupt, incomplete or unknown-key file.
    }
    return 0;
}
