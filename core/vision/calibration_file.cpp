#include "core/vision/calibration_file.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include <Eigen/LU>
#include <nlohmann/json.hpp>

namespace needlesteer::vision {
namespace {

using nlohmann::json;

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

    double positive(const json& parent, const std::string& path, const std::string& key) const {
        const double v = number(parent, path, key);
        if (!(v > 0.0)) {
            fail(join(path, key), "a positive number");
        }
        return v;
    }

    int integer(const json& parent, const std::string& path, const std::string& key,
                int min) const {
        const json& v = member(parent, path, key);
        if (!v.is_number_integer() || v.get<long long>() < min || v.get<long long>() > 1000000) {
            fail(join(path, key), "a whole number of at least " + std::to_string(min));
        }
        return v.get<int>();
    }

    std::string text(const json& parent, const std::string& path, const std::string& key) const {
        const json& v = member(parent, path, key);
        if (!v.is_string()) {
            fail(join(path, key), "a string");
        }
        return v.get<std::string>();
    }

    Eigen::Vector2d pair(const json& parent, const std::string& path,
                         const std::string& key) const {
        const json& v = member(parent, path, key);
        if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() ||
            !std::isfinite(v[0].get<double>()) || !std::isfinite(v[1].get<double>())) {
            fail(join(path, key), "an array of 2 finite numbers");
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
        doc = json::parse(text);
    } catch (const json::exception& e) {
        // parse_error for broken syntax, out_of_range for a number no double holds (1e999):
        // both are a bad file, never a crash (found by fuzz/calibration_fuzz.cpp).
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
        size[1].get<long long>() <= 0 || size[0].get<long long>() > 100000 ||
        size[1].get<long long>() > 100000) {
        r.fail("camera.image_size", "[width, height] in whole positive pixels");
    }
    c.image_size = cv::Size(size[0].get<int>(), size[1].get<int>());

    const json& board = r.object(doc, "", "board");
    r.onlyKeys(board, "board", {"cols", "rows", "square_mm", "origin_mm"});
    c.board.cols = r.integer(board, "board", "cols", 3);
    c.board.rows = r.integer(board, "board", "rows", 3);
    c.board.square_mm = r.positive(board, "board", "square_mm");
    c.board_origin_mm = r.pair(board, "board", "origin_mm");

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

    c.resolution_mm_per_px = r.positive(doc, "", "resolution_mm_per_px");
    c.rms_error_mm = r.number(doc, "", "rms_error_mm");
    if (c.rms_error_mm < 0.0) {
        r.fail("rms_error_mm", "a non-negative number");
    }
    c.views_used = r.integer(doc, "", "views_used", 1);

    const json& rectified = r.object(doc, "", "rectified");
    r.onlyKeys(rectified, "rectified", {"px_per_mm", "size_mm"});
    c.px_per_mm = r.positive(rectified, "rectified", "px_per_mm");
    c.rectified_size_mm = r.pair(rectified, "rectified", "size_mm");
    if (!(c.rectified_size_mm.x() > 0.0) || !(c.rectified_size_mm.y() > 0.0)) {
        r.fail("rectified.size_mm", "two positive sizes in mm");
    }
    const double pixels =
        c.rectified_size_mm.x() * c.rectified_size_mm.y() * c.px_per_mm * c.px_per_mm;
    if (pixels > 1e8) {
        r.fail("rectified", "a rectified image of at most 10^8 pixels");
    }

    if (doc.contains("needle")) {
        const json& needle = r.object(doc, "", "needle");
        r.onlyKeys(needle, "needle", {"kappa_max_per_mm", "std_per_mm", "insertions"});
        IdentifiedCurvature k;
        k.kappa_max_per_mm = r.positive(needle, "needle", "kappa_max_per_mm");
        k.std_per_mm = r.number(needle, "needle", "std_per_mm");
        k.insertions = r.integer(needle, "needle", "insertions", 1);
        c.curvature = k;
    }
    return c;
}

CameraCalibration loadCalibration(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw CalibrationFileError(path + ": cannot open the calibration file");
    }
    std::ostringstream text;
    text << in.rdbuf();
    return parseCalibration(text.str(), path);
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
