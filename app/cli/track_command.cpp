// `needlesteer track VIDEO|IMAGE_DIR --calibration FILE --entry X,Y,DEG [--kappa K]
//  [--speed-mm-s V] [--fps F] [--latency-ms L] [--reference IMAGE] [--json]`: automatic
// tip tracking over recorded raw camera frames: each frame is rectified (and undistorted)
// with the calibration, of any version, and the tracker reports the needle tip
// configuration in plane millimetres, or that it does not see it. With a latency, a
// frame's time is when it arrived: it was exposed L earlier, the prior is the depth then,
// and the tip is also given carried forward to the arrival time.
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <opencv2/imgcodecs.hpp>

#include "app/args/arguments.h"
#include "core/common/angles.h"

#include "core/common/telemetry_history.h"
#include "core/vision/calibration_file.h"
#include "core/vision/latency_compensation.h"
#include "core/vision/plane_rectification.h"
#include "core/vision/tip_tracker.h"
#include "hw/camera/recorded_camera.h"

namespace needlesteer::cli {

int runTrack(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

namespace {

using Json = nlohmann::ordered_json;

constexpr ValueRange kPlaneMm = closedRange(-10000.0, 10000.0);
constexpr ValueRange kAngleDeg = closedRange(-360.0, 360.0);
// An hour at 30 frames per second, as for an image directory.
constexpr std::int64_t kMaxTrackedFrames =
    static_cast<std::int64_t>(camera::RecordedCamera::kMaxSequenceImages);

Arguments trackArguments() {
    Arguments a;
    a.option("calibration", true,
             "calibration file of the camera (needlesteer.calibration/2 or /1)")
        .option("entry", true, "needle entry configuration X,Y,DEG in the plane frame (mm, deg)")
        .option("kappa", true,
                "expected signed curvature in 1/mm (default: the calibration's, else 0)")
        .option("speed-mm-s", true,
                "insertion speed in mm/s, the tracker's prior (default: estimated from the images)")
        .option("fps", true, "frame rate of an image directory (default 30)")
        .option("latency-ms", true,
                "exposure-to-arrival delay of the recorded frames in ms (default 0): the prior "
                "is taken at the capture time and the tip carried forward to the arrival")
        .option("reference", true,
                "a raw image of the empty phantom (before the needle): the tracker looks for "
                "what changed since")
        .option("json", false, "one JSON object per frame")
        .option("help", false, "show this help");
    return a;
}

double rounded(double v, double step) {
    return std::round(v / step) * step;
}

}  // namespace

int runTrack(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    const auto usage_error = [&](const std::string& message) {
        err << "needlesteer track: " << message << "\n";
        return 2;
    };
    Arguments a = trackArguments();
    vision::CameraCalibration calibration;
    Configuration entry;
    std::string calibration_file;
    double kappa = 0.0;
    double speed = std::numeric_limits<double>::quiet_NaN();
    double latency_s = 0.0;
    cv::Mat reference;
    std::unique_ptr<camera::RecordedCamera> source;
    try {
        a.parse(args);
        if (a.has("help")) {
            out << "Usage: needlesteer track VIDEO|IMAGE_DIR --calibration FILE --entry X,Y,DEG "
                   "[options]\n"
                << "Tracks the needle tip in recorded raw camera frames, rectified with the\n"
                << "calibration, and prints per frame: frame, t_s, found, tip_mm, angle_deg,\n"
                << "confidence. Exit status: 0 done, 1 a frame could not be read, 2 bad input.\n\n"
                << "Options:\n"
                << a.help();
            return 0;
        }
        if (a.positional().size() != 1) {
            throw UsageError("expected one video file or image directory, got " +
                             std::to_string(a.positional().size()) + " arguments");
        }
        const auto calibration_path = a.value("calibration");
        if (!calibration_path) {
            throw UsageError("option --calibration is required: the camera's calibration file");
        }
        calibration = vision::loadCalibration(*calibration_path);
        calibration_file = *calibration_path;
        const std::vector<double> q = a.numberList("entry");
        if (q.size() != 3) {
            throw UsageError("option --entry is required as X,Y,DEG (3 numbers), got " +
                             std::to_string(q.size()));
        }
        static const char* const kCoordinateNames[] = {"X", "Y", "DEG"};
        for (std::size_t i = 0; i < 3; ++i) {
            const ValueRange range = i < 2 ? kPlaneMm : kAngleDeg;
            if (!range.contains(q[i])) {
                throw UsageError(std::string("option --entry: ") + kCoordinateNames[i] + ": " +
                                 outOfRange(q[i], range));
            }
        }
        entry.position = {q[0], q[1]};
        entry.angle_rad = degToRad(q[2]);
        kappa =
            a.number("kappa", calibration.curvature ? calibration.curvature->kappa_max_per_mm : 0.0,
                     closedRange(-1.0, 1.0));
        if (a.has("speed-mm-s")) {
            speed = a.number("speed-mm-s", 0.0, closedRange(0.0, 1000.0));
        }
        latency_s = a.number("latency-ms", 0.0, closedRange(0.0, 10000.0)) * 1e-3;
        if (const auto path = a.value("reference")) {
            reference = cv::imread(*path, cv::IMREAD_COLOR);
            if (reference.empty()) {
                throw UsageError("option --reference: " + *path + ": not a readable image");
            }
        }
        const double fps = a.number("fps", 30.0, closedRange(0.1, 1000.0));
        try {
            source = std::make_unique<camera::RecordedCamera>(a.positional()[0], fps);
        } catch (const camera::CameraError& e) {
            throw UsageError(e.what());
        }
        if (const std::string mismatch =
                vision::imageSizeMismatch(calibration, source->imageSize());
            !mismatch.empty()) {
            throw UsageError(*calibration_path + ": " + mismatch + " (" + a.positional()[0] + ")");
        }
        if (!reference.empty() && reference.size() != source->imageSize()) {
            throw UsageError("option --reference: the image is " + std::to_string(reference.cols) +
                             "x" + std::to_string(reference.rows) +
                             ", the recording's frames are " +
                             std::to_string(source->imageSize().width) + "x" +
                             std::to_string(source->imageSize().height));
        }
    } catch (const vision::CalibrationFileError& e) {
        return usage_error(e.what());
    } catch (const UsageError& e) {
        return usage_error(e.what());
    }

    const vision::PlaneRectification rectification = calibration.rectification();
    // An entry the camera cannot see would make every frame "no needle where it was
    // expected": say what is wrong instead.
    const Eigen::Vector2d view_mm = rectification.rectifiedSizeMm();
    const Eigen::Vector2d entry_px = rectification.planeToImage(entry.position);
    const cv::Size image = rectification.imageSize();
    const bool in_view = entry.position.x() >= 0.0 && entry.position.y() >= 0.0 &&
                         entry.position.x() <= view_mm.x() && entry.position.y() <= view_mm.y() &&
                         entry_px.x() >= 0.0 && entry_px.y() >= 0.0 &&
                         entry_px.x() <= image.width && entry_px.y() <= image.height;
    if (!in_view) {
        std::ostringstream m;
        m << std::fixed << std::setprecision(1) << "option --entry: the entry ("
          << entry.position.x() << ", " << entry.position.y()
          << ") mm lies outside the calibrated view, which covers x in [0, " << view_mm.x()
          << "] mm and y in [0, " << view_mm.y() << "] mm of the plane (" << calibration_file
          << "); expected an entry inside it";
        return usage_error(m.str());
    }
    const vision::Rectifier rectifier(rectification);
    vision::TipTracker tracker({}, rectification.pxPerMm(), entry);
    cv::Mat rectified;
    if (!reference.empty()) {
        rectifier.rectify(reference, rectified);
        tracker.addReferenceFrame(rectified);
    }
    // The robot's depth by time, as a live rig records it: here the constant speed prior.
    TelemetryHistory history(1024);
    bool first = true;
    double first_capture = 0.0;
    double previous_depth = 0.0;
    for (camera::GrabResult g = source->grab();; g = source->grab()) {
        if (g.status == camera::GrabStatus::EndOfStream) {
            break;
        }
        if (g.status == camera::GrabStatus::Frame && g.frame.index >= kMaxTrackedFrames) {
            err << "needlesteer track: stopped after " << kMaxTrackedFrames
                << " frames, the most one run tracks; split the recording\n";
            return 1;
        }
        if (g.status == camera::GrabStatus::Failed) {
            err << "needlesteer track: " << g.message << "\n";
            return 1;
        }
        rectifier.rectify(g.frame.image, rectified);
        const double arrival = g.frame.t_s;
        const double capture = arrival - latency_s;
        if (first) {
            first_capture = capture;
        }
        vision::InsertionPrior prior;
        prior.curvature_per_mm = kappa;
        std::optional<Configuration> now;
        if (std::isfinite(speed)) {
            // Depth 0 at the first frame's capture; recorded up to the arrival.
            history.record({arrival, speed * (arrival - first_capture), 0.0, 1.0});
            const auto then = history.at(capture);
            const double depth_then = then ? then->depth_mm : speed * (capture - first_capture);
            prior.depth_increment_mm = first ? 0.0 : depth_then - previous_depth;
            previous_depth = depth_then;
        }
        first = false;
        const vision::TipEstimate e = tracker.update(rectified, prior);
        if (e.found && latency_s > 0.0) {
            now = std::isfinite(speed) ? vision::carryForward(e.tip, speed * latency_s, kappa)
                                       : e.tip;
        }
        if (a.has("json")) {
            Json j;
            j["frame"] = g.frame.index;
            j["t_s"] = rounded(g.frame.t_s, 1e-6);
            if (latency_s > 0.0) {
                j["capture_t_s"] = rounded(capture, 1e-6);
            }
            j["found"] = e.found;
            if (e.found) {
                j["tip_mm"] = {rounded(e.tip.position.x(), 1e-4),
                               rounded(e.tip.position.y(), 1e-4)};
                j["angle_deg"] = rounded(radToDeg(wrapAngle(e.tip.angle_rad)), 1e-3);
                if (now) {
                    j["tip_now_mm"] = {rounded(now->position.x(), 1e-4),
                                       rounded(now->position.y(), 1e-4)};
                    j["angle_now_deg"] = rounded(radToDeg(wrapAngle(now->angle_rad)), 1e-3);
                }
            } else {
                j["tip_mm"] = nullptr;
                j["angle_deg"] = nullptr;
                j["reason"] = e.reason;
            }
            j["confidence"] = rounded(e.confidence, 1e-4);
            j["state"] = vision::toString(e.state);
            out << j.dump() << "\n";
        } else {
            out << "frame " << g.frame.index << " t=" << std::fixed << std::setprecision(3)
                << g.frame.t_s << " s: ";
            if (e.found) {
                out << "tip (" << std::setprecision(2) << e.tip.position.x() << ", "
                    << e.tip.position.y() << ") mm, " << std::setprecision(1)
                    << radToDeg(wrapAngle(e.tip.angle_rad)) << " deg, confidence "
                    << std::setprecision(2) << e.confidence;
                if (now) {
                    out << "; now (" << now->position.x() << ", " << now->position.y() << ") mm";
                }
                out << "\n";
            } else {
                out << "no tip (" << e.reason << ", " << vision::toString(e.state) << ")\n";
            }
            out << std::defaultfloat;
        }
    }
    return 0;
}

}  // namespace needlesteer::cli
