#include "core/vision/calibration_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>

#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include "core/common/input_file.h"
#include "core/common/strict_json.h"
#include "core/common/value_range.h"

namespace needlesteer::vision {
namespace {

using nlohmann::json;
using namespace calibration_limits;

// Strict reader: every error names the file and the key path and says what was expected.
class Reader {
  public:
    explicit Reader(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string& key, const std::string& expected) const {
        throw CalibrationFileError(source_ + ": key '" + key + "': expected " + expected);
    }

    void onlyKeys(const json& object, const std::string& path,
                  const std::set<std::string>& allowed) const {
        for (auto it = object.begin(); it != object.end(); ++it) {
            if (allowed.count(it.key()) == 0) {
                std::string list;
                for (const auto& k : allowed) {
                    list += (list.empty() ? "" : ", ") + k;
                }
                fail(path.empty() ? it.key() : path + "." + it.key(),
                     "no such key (known keys: " + list + ")");
            }
        }
    }

    const json& member(const json& object, const std::string& path, const std::string& key) const {
        const std::string full = path.empty() ? key : path + "." + key;
        if (!object.contains(key)) {
            fail(full, "this key to be present");
        }
        return object.at(key);
    }

    const json& object(const json& parent, const std::string& path, const std::string& key) const {
        const json& v = member(parent, path, key);
        if (!v.is_object()) {
            fail(join(path, key), "an object");
        }
        return v;
    }

    double number(const json& parent, const std::string& path, const std::string& key) const {
        const json& v = member(parent, path, key);
        if (!v.is_number() || !std::isfinite(v.get<double>())) {
            fail(join(path, key), "a finite number");
        }
        return v.get<double>();
    }

    double inRange(const json& parent, const std::string& path, const std::string& key,
                   const ValueRange& range) const {
        const double v = number(parent, path, key);
        if (!range.contains(v)) {
            fail(join(path, key), "a number in " + toString(range) + ", got " + formatNumber(v));
        }
        return v;
    }

    int integer(const json& parent, const std::string& path, const std::string& key, int min,
                int max) const {
        const json& v = member(parent, path, key);
        const std::string expected =
            "a whole number from " + std::to_string(min) + " to " + std::to_string(max);
        if (!v.is_number_integer()) {
            fail(join(path, key), expected);
        }
        // Unsigned first: get<long long> of a value above 2^63 would wrap.
        if ((v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(max)) ||
            v.get<long long>() < min || v.get<long long>() > max) {
            fail(join(path, key), expected + ", got " + v.dump());
        }
        return static_cast<int>(v.get<long long>());
    }

    std::string text(const json& parent, const std::string& path, const std::string& key) const {
        const json& v = member(parent, path, key);
        if (!v.is_string()) {
            fail(join(path, key), "a string");
        }
        return v.get<std::string>();
    }

    Eigen::Vector2d pair(const json& parent, const std::string& path, const std::string& key,
                         const ValueRange& range) const {
        const json& v = member(parent, path, key);
        if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() ||
            !std::isfinite(v[0].get<double>()) || !std::isfinite(v[1].get<double>())) {
            fail(join(path, key), "an array of 2 finite numbers");
        }
        for (std::size_t i = 0; i < 2; ++i) {
            if (!range.contains(v[i].get<double>())) {
                fail(join(path, key), "2 numbers in " + toString(range) + ", got " + v.dump());
            }
        }
        return {v[0].get<double>(), v[1].get<double>()};
    }

    static std::string join(const std::string& path, const std::string& key) {
        return path.empty() ? key : path + "." + key;
    }

  private:
    std::string source_;
};

}  // namespace

CameraCalibration parseCalibration(const std::string& text, const std::string& source_name) {
    json doc;
    try {
        doc = parseStrictJson(text);
    } catch (const JsonSyntaxError& e) {
        // A syntax error, a duplicate key or a number no double holds (1e999): all a bad
        // file, never a crash (the last found by fuzz/calibration_fuzz.cpp).
        throw CalibrationFileError(
            source_name + ": not valid JSON (corrupt or truncated calibration file): " + e.what());
    }
    const Reader r(source_name);
    if (!doc.is_object()) {
        throw CalibrationFileError(source_name + ": expected a JSON object");
    }
    r.onlyKeys(doc, "",
               {"format", "date", "camera", "board", "homography", "resolution_mm_per_px",
                "rms_error_mm", "views_used", "rectified", "needle"});
    const std::string format = r.text(doc, "", "format");
    if (format != kCalibrationFormat) {
        r.fail("format", std::string("\"") + kCalibrationFormat + "\", got \"" + format + "\"");
    }

    CameraCalibration c;
    c.date = r.text(doc, "", "date");

    const json& camera = r.object(doc, "", "camera");
    r.onlyKeys(camera, "camera", {"id", "image_size"});
    c.camera_id = r.text(camera, "camera", "id");
    const json& size = r.member(camera, "camera", "image_size");
    if (!size.is_array() || size.size() != 2 || !size[0].is_number_integer() ||
        !size[1].is_number_integer() || size[0].get<long long>() <= 0 ||
        size[1].get<long long>() <= 0 || size[0].get<long long>() > kMaxImageSidePx ||
        size[1].get<long long>() > kMaxImageSidePx) {
        r.fail("camera.image_size", "[width, height] in whole pixels from 1 to " +
                                        std::to_string(kMaxImageSidePx) + ", got " + size.dump());
    }
    c.image_size = cv::Size(size[0].get<int>(), size[1].get<int>());

    const json& board = r.object(doc, "", "board");
    r.onlyKeys(board, "board", {"cols", "rows", "square_mm", "origin_mm"});
    c.board.cols = r.integer(board, "board", "cols", 3, kMaxBoardCorners);
    c.board.rows = r.integer(board, "board", "rows", 3, kMaxBoardCorners);
    c.board.square_mm = r.inRange(board, "board", "square_mm", kSquareMm);
    c.board_origin_mm = r.pair(board, "board", "origin_mm", kPlaneCoordinateMm);

    const json& h = r.member(doc, "", "homography");
    bool h_ok = h.is_array() && h.size() == 3;
    for (std::size_t i = 0; h_ok && i < 3; ++i) {
        h_ok = h[i].is_array() && h[i].size() == 3;
        for (std::size_t j = 0; h_ok && j < 3; ++j) {
            h_ok = h[i][j].is_number() && std::isfinite(h[i][j].get<double>());
            if (h_ok) {
                c.image_to_plane(static_cast<int>(i), static_cast<int>(j)) = h[i][j].get<double>();
            }
        }
    }
    if (!h_ok) {
        r.fail("homography", "3 rows of 3 finite numbers (image pixels to plane mm)");
    }
    if (Eigen::FullPivLU<Eigen::Matrix3d>(c.image_to_plane).rank() < 3) {
        r.fail("homography", "an invertible matrix");
    }

    c.resolution_mm_per_px = r.inRange(doc, "", "resolution_mm_per_px", kResolutionMmPerPx);
    c.rms_error_mm = r.inRange(doc, "", "rms_error_mm", kRmsErrorMm);
    c.views_used = r.integer(doc, "", "views_used", 1, kMaxViews);

    const json& rectified = r.object(doc, "", "rectified");
    r.onlyKeys(rectified, "rectified", {"px_per_mm", "size_mm"});
    c.px_per_mm = r.inRange(rectified, "rectified", "px_per_mm", kRectifiedPxPerMm);
    c.rectified_size_mm = r.pair(rectified, "rectified", "size_mm", kRectifiedSizeMm);

    if (doc.contains("needle")) {
        const json& needle = r.object(doc, "", "needle");
        r.onlyKeys(needle, "needle", {"kappa_max_per_mm", "std_per_mm", "insertions"});
        IdentifiedCurvature k;
        k.kappa_max_per_mm = r.inRange(needle, "needle", "kappa_max_per_mm", kCurvaturePerMm);
        k.std_per_mm = r.inRange(needle, "needle", "std_per_mm", kCurvatureStdPerMm);
        k.insertions = r.integer(needle, "needle", "insertions", 1, kMaxViews);
        c.curvature = k;
    }
    // What the keys mean together: a rectified image that can be made, a plane in front
    // of the camera over the whole image.
    if (const std::string problem = calibrationProblem(c); !problem.empty()) {
        throw CalibrationFileError(source_name + ": " + problem);
    }
    return c;
}

CameraCalibration loadCalibration(const std::string& path) {
    std::string text;
    try {
        text = readInputFile(path, kCalibrationFile);
    } catch (const InputFileError& e) {
        throw CalibrationFileError(e.what());
    }
    return parseCalibration(text, path);
}

std::string calibrationProblem(const CameraCalibration& c) {
    const double w = c.rectified_size_mm.x() * c.px_per_mm;
    const double h = c.rectified_size_mm.y() * c.px_per_mm;
    if (!(std::lround(w) >= 1 && std::lround(h) >= 1)) {
        return "key 'rectified': expected a rectified image of at least 1x1 pixels, got " +
               formatNumber(w) + " x " + formatNumber(h) + " (size_mm times px_per_mm)";
    }
    if (!(w <= kMaxImageSidePx && h <= kMaxImageSidePx && w * h <= kMaxRectifiedPixels)) {
        return "key 'rectified': expected a rectified image of at most " +
               std::to_string(kMaxImageSidePx) + " pixels a side and " +
               formatNumber(kMaxRectifiedPixels) + " pixels, got " + formatNumber(w) + " x " +
               formatNumber(h) + " (size_mm times px_per_mm)";
    }
    // Every image pixel must map to the plane in front of the camera: the homography's
    // third row is the plane's horizon line, which must not cross the image (it would map
    // the pixels beyond it to the plane behind the camera).
    const Eigen::RowVector3d horizon = c.image_to_plane.row(2);
    const double corners[4][2] = {
        {0.0, 0.0},
        {static_cast<double>(c.image_size.width), 0.0},
        {0.0, static_cast<double>(c.image_size.height)},
        {static_cast<double>(c.image_size.width), static_cast<double>(c.image_size.height)}};
    double lo = 0.0;
    double hi = 0.0;
    for (int i = 0; i < 4; ++i) {
        const double v = horizon.dot(Eigen::Vector3d(corners[i][0], corners[i][1], 1.0));
        lo = i == 0 ? v : std::min(lo, v);
        hi = i == 0 ? v : std::max(hi, v);
    }
    if (!(lo > 0.0 || hi < 0.0)) {
        return "key 'homography': expected the plane's horizon outside the " +
               std::to_string(c.image_size.width) + "x" + std::to_string(c.image_size.height) +
               " image, but it crosses it (the third row gives both signs at its corners)";
    }
    return {};
}

std::string calibrationToJson(const CameraCalibration& c) {
    json h = json::array();
    for (int i = 0; i < 3; ++i) {
        h.push_back({c.image_to_plane(i, 0), c.image_to_plane(i, 1), c.image_to_plane(i, 2)});
    }
    json doc = {
        {"format", kCalibrationFormat},
        {"date", c.date},
        {"camera",
         {{"id", c.camera_id}, {"image_size", {c.image_size.width, c.image_size.height}}}},
        {"board",
         {{"cols", c.board.cols},
          {"rows", c.board.rows},
          {"square_mm", c.board.square_mm},
          {"origin_mm", {c.board_origin_mm.x(), c.board_origin_mm.y()}}}},
        {"homography", h},
        {"resolution_mm_per_px", c.resolution_mm_per_px},
        {"rms_error_mm", c.rms_error_mm},
        {"views_used", c.views_used},
        {"rectified",
         {{"px_per_mm", c.px_per_mm},
          {"size_mm", {c.rectified_size_mm.x(), c.rectified_size_mm.y()}}}},
    };
    if (c.curvature) {
        doc["needle"] = {{"kappa_max_per_mm", c.curvature->kappa_max_per_mm},
                         {"std_per_mm", c.curvature->std_per_mm},
                         {"insertions", c.curvature->insertions}};
    }
    return doc.dump(2) + "\n";
}

void saveCalibration(const CameraCalibration& calibration, const std::string& path) {
    // Only what every reader accepts is written: the file is read back as it would be.
    try {
        parseCalibration(calibrationToJson(calibration), path);
    } catch (const CalibrationFileError& e) {
        throw CalibrationFileError(std::string("refusing to write a calibration no command "
                                               "could read: ") +
                                   e.what());
    }
    // Written beside the target and renamed over it, so that a crash never leaves a
    // truncated calibration where a good one was.
    const std::string temporary = path + ".part";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) {
            throw CalibrationFileError(path + ": cannot write the calibration file");
        }
        out << calibrationToJson(calibration);
        out.flush();
        if (!out) {
            throw CalibrationFileError(path + ": writing the calibration file failed");
        }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        std::remove(temporary.c_str());
        throw CalibrationFileError(path + ": cannot replace the calibration file");
    }
}

}  // namespace needlesteer::vision
