#pragma once

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "tests/support/scratch_dir.h"

// What the robustness suite shares: a scratch folder, the files of every kind the project
// reads (good ones, for the readers to be fed each other's), and the commands run through
// the same error boundary as `needlesteer COMMAND` (cli::runCommand), timed.
namespace needlesteer::robustness {

namespace fs = std::filesystem;

// No input may take longer than this to be answered (the issue's bound is 30 s; under the
// sanitizers everything is several times slower, so the refusals must be far quicker).
inline constexpr double kAnswerWithinS = 30.0;

// A scratch folder with the hostile files the suite feeds the readers.
class Scratch : public test::ScratchDir {
  public:
    Scratch() : test::ScratchDir("needlesteer-robust") {}

    std::string operator/(const std::string& name) const {
        return (test::ScratchDir::operator/(name)).string();
    }

    std::string write(const std::string& name, const std::string& text) const {
        const std::string file = *this / name;
        fs::create_directories(fs::path(file).parent_path());
        std::ofstream(file, std::ios::binary) << text;
        return file;
    }
    std::string fifo(const std::string& name) const {
        const std::string file = *this / name;
        EXPECT_EQ(::mkfifo(file.c_str(), 0600), 0);
        return file;
    }
    // a -> b -> a
    std::string symlinkLoop(const std::string& name) const {
        const std::string a = *this / name;
        const std::string b = *this / (name + "-other");
        fs::create_symlink(b, a);
        fs::create_symlink(a, b);
        return a;
    }
    // A sparse file of `bytes` (instant, and no disk used).
    std::string sparse(const std::string& name, std::uintmax_t bytes) const {
        const std::string file = write(name, "");
        fs::resize_file(file, bytes);
        return file;
    }
};

struct CommandRun {
    int status = -1;
    std::string out;
    std::string err;
    double seconds = 0.0;
};

// The commands the suite drives (all but `review`, which needs Qt's widgets).
inline const cli::Command* command(const std::string& name) {
    static const std::vector<cli::Command> table = {
        {"plan", "", cli::runPlan},
        {"scenario", "", cli::runScenario},
        {"simulate", "", cli::runSimulate},
        {"soak", "", cli::runSoak},
        {"results", "", cli::runResults},
        {"sessions", "", cli::runSessions},
        {"export", "", cli::runExport},
        {"kinematics", "", cli::runKinematics},
        {"calibrate", "", cli::runCalibrate},
        {"track", "", cli::runTrack},
        {"identify-curvature", "", cli::runIdentifyCurvature},
        {"align-bevel", "", cli::runAlignBevel},
    };
    for (const cli::Command& c : table) {
        if (name == c.name) {
            return &c;
        }
    }
    return nullptr;
}

inline CommandRun run(const std::string& name, const std::vector<std::string>& args,
                      std::ostream* out_stream = nullptr) {
    CommandRun r;
    const cli::Command* c = command(name);
    if (c == nullptr) {
        ADD_FAILURE() << "no command " << name;
        return r;
    }
    std::ostringstream out;
    std::ostringstream err;
    const auto start = std::chrono::steady_clock::now();
    r.status = cli::runCommand(*c, args, out_stream != nullptr ? *out_stream : out, err);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.out = out.str();
    r.err = err.str();
    return r;
}

inline std::string describe(const std::string& name, const std::vector<std::string>& args) {
    std::string text = "needlesteer " + name;
    for (const std::string& a : args) {
        text += " " + a;
    }
    return text;
}

// A refusal as the standards ask: the expected exit status, quickly, and one line on stderr
// that says what was wrong (`expected` is a part of it).
inline void expectRefusal(const CommandRun& r, int status, const std::string& expected,
                          const std::string& what) {
    EXPECT_EQ(r.status, status) << what << "\nstderr: " << r.err;
    EXPECT_LT(r.seconds, kAnswerWithinS) << what;
    EXPECT_NE(r.err.find(expected), std::string::npos)
        << what << "\nexpected in stderr: " << expected << "\nstderr: " << r.err;
    if (status == 2) {
        // Bad input: one line, nothing on stdout.
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << what << "\n" << r.err;
        EXPECT_TRUE(r.out.empty()) << what << "\nstdout: " << r.out;
    }
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << what << "\n" << r.err;
}

// A small scenario that plans and simulates in a moment: a 30 mm insertion, no obstacles.
// `replace` pairs substitute parts of it (the bad value under test).
inline std::string shortScenario(
    const std::vector<std::pair<std::string, std::string>>& replace = {}) {
    std::string text = R"({
  "format": "needlesteer.scenario/1",
  "name": "short",
  "workspace": {"rect": [0, 0, 100, 100]},
  "obstacles": [{"id": "cyst", "circle": {"center": [20, 60], "radius": 5}}],
  "safety_margin_mm": 0.5,
  "entry": {"position": [50, 5], "angle_deg": 90},
  "target": {"position": [51, 35], "radius_mm": 1.0},
  "needle": {"kappa_max_per_mm": 0.004, "max_depth_mm": 60},
  "duty_cycle": {"omega_ref_deg_s": 360, "delta_s_mm": 1.0, "turns_per_cycle": 1},
  "planner": {"seed": 1, "time_limit_s": 1.0, "max_iterations": 20000, "goal_bias": 0.1},
  "simulation": {
    "kappa_max_true_per_mm": 0.0038,
    "dc_curvature_exponent": 1.0,
    "initial_angle_error_deg": 0.5,
    "initial_position_error_mm": [0.1, 0.0],
    "curvature_noise": 0.02,
    "click_noise_mm": 0.3,
    "click_angle_noise_deg": 2.0,
    "tracking_noise_mm": 0.2,
    "seed": 3,
    "events": [{"at_depth_mm": 10, "move_target_to": [51.5, 35]}],
    "tissue": {
      "torsion": {"torsional_rigidity_n_mm2": 318, "friction_n_mm_per_mm": 0.006,
                  "damping_n_mm_s_per_rad_mm": 0.001},
      "slip": {"fraction": 0.03, "puncture_deflection_mm": 3, "recovered_fraction": 0.5,
               "recovery_mm": 2},
      "misalignment": {"bevel_deg": 3},
      "regions": {"layers": [{"from_mm": 0, "to_mm": 10, "curvature_scale": 1.2, "slip": 0.06}],
                  "inclusions": [{"center": [70, 80], "radius_mm": 4}]}
    }
  }
})";
    for (const auto& [from, to] : replace) {
        const auto at = text.find(from);
        if (at == std::string::npos) {
            ADD_FAILURE() << "shortScenario: no '" << from << "' to replace";
            continue;
        }
        text.replace(at, from.size(), to);
    }
    return text;
}

// A calibration file every reader accepts: 640x480 camera, 4 px/mm over 120 x 100 mm.
inline std::string goodCalibration(
    const std::vector<std::pair<std::string, std::string>>& replace = {}) {
    std::string text = R"({
  "format": "needlesteer.calibration/1",
  "date": "2024-05-01T12:00:00Z",
  "camera": {"id": "sim", "image_size": [640, 480]},
  "board": {"cols": 9, "rows": 6, "square_mm": 10.0, "origin_mm": [10.0, 12.5]},
  "homography": [[0.2, 0.0, 0.0], [0.0, 0.2, 0.0], [0.0, 0.0, 1.0]],
  "resolution_mm_per_px": 0.2,
  "rms_error_mm": 0.05,
  "views_used": 3,
  "rectified": {"px_per_mm": 4.0, "size_mm": [120.0, 90.0]},
  "needle": {"kappa_max_per_mm": 0.004, "std_per_mm": 0.0002, "insertions": 5}
})";
    for (const auto& [from, to] : replace) {
        const auto at = text.find(from);
        if (at == std::string::npos) {
            ADD_FAILURE() << "goodCalibration: no '" << from << "' to replace";
            continue;
        }
        text.replace(at, from.size(), to);
    }
    return text;
}

inline std::string goodTool() {
    return R"({"translation_mm": [0, 0, 50], "quaternion_wxyz": [1, 0, 0, 0]})";
}

inline std::string goodTrajectory() {
    std::string text = "x_mm,y_mm\n";
    for (int i = 0; i <= 40; ++i) {
        // An arc of radius 250 mm from the origin, heading +y.
        const double s = i * 2.0;
        const double phi = s / 250.0;
        text += std::to_string(250.0 * (1.0 - std::cos(phi))) + "," +
                std::to_string(250.0 * std::sin(phi)) + "\n";
    }
    return text;
}

inline std::string goodRigConfig() {
    return R"({"format": "needlesteer.rig/1", "camera": {"source": "simulated"}})";
}

// Image headers that lie: a few bytes that claim an enormous image.
inline std::string bigEndian32(std::uint32_t v) {
    return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
            static_cast<char>(v)};
}
inline std::string lyingPng(std::uint32_t width, std::uint32_t height) {
    std::string png = "\x89PNG\r\n\x1a\n";
    png += bigEndian32(13) + "IHDR" + bigEndian32(width) + bigEndian32(height);
    png += std::string("\x08\x02\x00\x00\x00", 5) + bigEndian32(0);  // depth, colour; "CRC"
    png += bigEndian32(0) + "IDAT" + bigEndian32(0) + bigEndian32(0) + "IEND" + bigEndian32(0);
    return png;  // 57 bytes, plus the chunks a decoder would look for
}
inline std::string lyingJpeg(std::uint16_t width, std::uint16_t height) {
    std::string jpeg = "\xFF\xD8";
    jpeg += std::string("\xFF\xE0\x00\x10JFIF\x00\x01\x01\x00\x00\x01\x00\x01\x00\x00", 18);
    jpeg += std::string("\xFF\xC0\x00\x0B\x08", 5);
    jpeg += {static_cast<char>(height >> 8), static_cast<char>(height),
             static_cast<char>(width >> 8), static_cast<char>(width)};
    jpeg += std::string("\x01\x01\x11\x00\xFF\xD9", 6);
    return jpeg;
}

}  // namespace needlesteer::robustness
