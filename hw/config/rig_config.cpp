#include "hw/config/rig_config.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/angles.h"
#include "core/common/input_file.h"
#include "core/common/strict_json.h"

namespace needlesteer {

namespace {

using Json = nlohmann::json;

std::string describe(const Json& j) {
    std::string text = j.dump();
    if (text.size() > 40) {
        text = text.substr(0, 37) + "...";
    }
    return text;
}

// Strict reading of one JSON object: every read names its key path, and finish() rejects
// the keys nobody asked for (a typo must not silently fall back to a default).
class ObjectReader {
  public:
    ObjectReader(const Json& j, std::string path, const std::string& source)
        : json_(j), path_(std::move(path)), source_(source) {
        if (!j.is_object()) {
            fail(path_.empty() ? std::string("(document)") : path_,
                 "expected an object, got " + describe(j));
        }
    }

    [[noreturn]] void fail(const std::string& path, const std::string& detail) const {
        throw RigConfigError(source_, path, detail);
    }
    std::string pathOf(const std::string& key) const {
        return path_.empty() ? key : path_ + "." + key;
    }
    const Json* find(const std::string& key) {
        seen_.insert(key);
        const auto it = json_.find(key);
        return it == json_.end() ? nullptr : &*it;
    }

    double number(const std::string& key, double fallback, double lo, double hi,
                  bool lo_open = false) {
        const Json* j = find(key);
        if (j == nullptr) {
            return fallback;
        }
        return numberAt(*j, pathOf(key), lo, hi, lo_open);
    }
    double numberAt(const Json& j, const std::string& path, double lo, double hi,
                    bool lo_open) const {
        std::ostringstream range;
        range << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
        if (!j.is_number()) {
            fail(path, "expected a number in " + range.str() + ", got " + describe(j));
        }
        const double v = j.get<double>();
        if (!std::isfinite(v) || v > hi || v < lo || (lo_open && v == lo)) {
            fail(path, "expected a number in " + range.str() + ", got " + describe(j));
        }
        return v;
    }
    int integer(const std::string& key, int fallback, int lo, int hi) {
        const Json* j = find(key);
        if (j == nullptr) {
            return fallback;
        }
        // Unsigned first: get<long long> of a value above 2^63 would wrap to a negative one.
        if (!j->is_number_integer() ||
            (j->is_number_unsigned() && j->get<std::uint64_t>() > static_cast<std::uint64_t>(hi)) ||
            j->get<long long>() < lo || j->get<long long>() > hi) {
            fail(pathOf(key), "expected a whole number in [" + std::to_string(lo) + ", " +
                                  std::to_string(hi) + "], got " + describe(*j));
        }
        return static_cast<int>(j->get<long long>());
    }
    std::string string(const std::string& key, const std::string& fallback) {
        const Json* j = find(key);
        if (j == nullptr) {
            return fallback;
        }
        if (!j->is_string()) {
            fail(pathOf(key), "expected a string, got " + describe(*j));
        }
        return j->get<std::string>();
    }
    template <std::size_t N>
    std::array<double, N> numbers(const std::string& key, const std::array<double, N>& fallback,
                                  double lo, double hi) {
        const Json* j = find(key);
        if (j == nullptr) {
            return fallback;
        }
        if (!j->is_array() || j->size() != N) {
            fail(pathOf(key),
                 "expected a list of " + std::to_string(N) + " numbers, got " + describe(*j));
        }
        std::array<double, N> out{};
        for (std::size_t i = 0; i < N; ++i) {
            out[i] = numberAt((*j)[i], pathOf(key) + "[" + std::to_string(i) + "]", lo, hi, false);
        }
        return out;
    }
    // One of `choices`; returns its index.
    template <std::size_t N>
    std::size_t choice(const std::string& key, std::size_t fallback,
                       const std::array<const char*, N>& choices) {
        const Json* j = find(key);
        if (j == nullptr) {
            return fallback;
        }
        std::string list;
        for (std::size_t i = 0; i < N; ++i) {
            list += (i == 0 ? "\"" : ", \"") + std::string(choices[i]) + "\"";
            if (j->is_string() && j->get<std::string>() == choices[i]) {
                return i;
            }
        }
        fail(pathOf(key), "expected one of " + list + ", got " + describe(*j));
    }
    const Json* object(const std::string& key) {
        const Json* j = find(key);
        if (j != nullptr && !j->is_object()) {
            fail(pathOf(key), "expected an object, got " + describe(*j));
        }
        return j;
    }
    void finish() const {
        for (const auto& item : json_.items()) {
            if (seen_.count(item.key()) == 0) {
                fail(pathOf(item.key()), "unknown key (see docs/rig-configuration.md)");
            }
        }
    }

  private:
    const Json& json_;
    std::string path_;
    const std::string& source_;
    std::set<std::string> seen_;
};

constexpr std::array<const char*, 3> kCameraSources{"simulated", "device", "video_file"};
constexpr std::array<const char*, 2> kTrackings{"manual", "automatic"};
constexpr std::array<const char*, 2> kStallPolicies{"pause", "continue"};
constexpr std::array<const char*, 3> kBackends{"simulated", "remote", "plugin"};
// A roll beyond this is a needle mounted wrong, not a misalignment to turn away (the bevel
// alignment refuses such a fit too).
constexpr double kMaxBevelRollDeg = 45.0;
constexpr std::array<const char*, 4> kArms{"viper_s650", "viper_s650_urdf", "ur5e", "urdf"};

bool isUrdfArm(const ArmChoice& arm) {
    return arm.arm != "viper_s650";
}

void checkFile(const ObjectReader& r, const std::string& path, const std::string& file,
               const char* what) {
    std::error_code ec;
    const auto status = std::filesystem::status(file, ec);
    if (ec || !std::filesystem::exists(status)) {
        r.fail(path, std::string("expected ") + what + ", got \"" + file +
                         "\" (missing, a broken link, or no permission)");
    }
    if (!std::filesystem::is_regular_file(status)) {
        r.fail(path, std::string("expected ") + what + ", got \"" + file +
                         "\" (a directory or a device)");
    }
}

void checkAddress(const ObjectReader& r, const std::string& path, const std::string& address) {
    const auto colon = address.rfind(':');
    bool ok = colon != std::string::npos && colon > 0 && colon + 1 < address.size();
    if (ok) {
        const std::string port = address.substr(colon + 1);
        ok = port.find_first_not_of("0123456789") == std::string::npos && port.size() <= 5 &&
             std::stoi(port) >= 1 && std::stoi(port) <= 65535;
    }
    if (!ok) {
        r.fail(path, "expected \"host:port\" with a port in [1, 65535], got \"" + address + "\"");
    }
}

void readCamera(const Json& j, const std::string& source, CameraSettings& c) {
    ObjectReader r(j, "camera", source);
    c.source = static_cast<CameraSource>(
        r.choice("source", static_cast<std::size_t>(c.source), kCameraSources));
    c.device = r.string("device", c.device);
    c.video_file = r.string("video_file", c.video_file);
    c.width = r.integer("width", c.width, 160, 7680);
    c.height = r.integer("height", c.height, 120, 4320);
    c.fps = r.number("fps", c.fps, 1.0, 240.0);
    c.latency_ms = r.number("latency_ms", c.latency_ms, 0.0, 2000.0);
    c.calibration_file = r.string("calibration_file", c.calibration_file);
    c.tip_tracking = static_cast<TipTracking>(
        r.choice("tip_tracking", static_cast<std::size_t>(c.tip_tracking), kTrackings));
    c.stall_policy = static_cast<CameraStallPolicy>(
        r.choice("stall_policy", static_cast<std::size_t>(c.stall_policy), kStallPolicies));
    if (const Json* simulated = r.find("simulated")) {
        c.simulated = readSimulatedWebcam(
            *simulated, "camera.simulated", c.simulated.value_or(SimulatedWebcam{}),
            [&](const std::string& path, const std::string& expected) {
                r.fail(path, "expected " + expected);
            });
    }
    r.finish();
    if (c.source == CameraSource::Device && c.device.empty()) {
        r.fail("camera.device", "expected a device path or index for source \"device\"");
    }
    if (c.source == CameraSource::VideoFile && c.video_file.empty()) {
        r.fail("camera.video_file", "expected a file for source \"video_file\"");
    }
}

void readRobot(const Json& j, const std::string& source, RobotSettings& s) {
    ObjectReader r(j, "robot", source);
    s.backend = static_cast<RobotBackend>(
        r.choice("backend", static_cast<std::size_t>(s.backend), kBackends));
    s.controller_address = r.string("controller_address", s.controller_address);
    s.controller_token_file = r.string("controller_token_file", s.controller_token_file);
    s.simulation_speed = r.number("simulation_speed", s.simulation_speed, 1.0, 100.0);
    s.plugin = r.string("plugin", s.plugin);
    s.plugin_options = r.string("plugin_options", s.plugin_options);
    s.arm.arm = kArms[r.choice("arm", 0, kArms)];
    s.arm.urdf_path = r.string("urdf", s.arm.urdf_path);
    s.arm.links.base_link = r.string("base_link", s.arm.links.base_link);
    s.arm.links.tip_link = r.string("tip_link", s.arm.links.tip_link);
    r.finish();
    checkAddress(r, "robot.controller_address", s.controller_address);
    if (s.backend == RobotBackend::Plugin) {
        if (s.plugin.empty()) {
            r.fail("robot.plugin", "expected the path of a robot plugin for backend \"plugin\"");
        }
        checkFile(r, "robot.plugin", s.plugin, "a robot plugin (a shared library file)");
    }
    if (s.arm.arm == "urdf") {
        if (s.arm.urdf_path.empty()) {
            r.fail("robot.urdf", "expected the path of a URDF file for arm \"urdf\"");
        }
    } else if (!s.arm.urdf_path.empty()) {
        r.fail("robot.urdf", "given, but robot.arm is \"" + s.arm.arm +
                                 "\"; set robot.arm to \"urdf\" or leave robot.urdf empty");
    }
    if (!isUrdfArm(s.arm) && (!s.arm.links.base_link.empty() || !s.arm.links.tip_link.empty())) {
        r.fail(s.arm.links.base_link.empty() ? "robot.tip_link" : "robot.base_link",
               "the built-in Viper s650 has no links to choose; leave it empty or choose a URDF "
               "arm");
    }
    // The URDF itself: every refusal of the loader, with its reason.
    try {
        (void)loadArmChoice(s.arm);
    } catch (const UrdfError& e) {
        r.fail(s.arm.arm == "urdf" ? "robot.urdf" : "robot.arm", e.what());
    }
}

}  // namespace

RigConfigError::RigConfigError(const std::string& source, const std::string& key_path,
                               const std::string& detail)
    : InputError((source.empty() ? std::string("rig configuration") : source) + ": " +
                 (key_path.empty() ? std::string() : key_path + ": ") + detail),
      key_path_(key_path) {}

RigConfig parseRigConfig(const std::string& json_text, const std::string& source_name) {
    Json doc;
    try {
        // A duplicate key, which nlohmann would collapse to its last value, or a number no
        // double holds (1e999) is refused like broken syntax.
        doc = parseStrictJson(json_text);
    } catch (const JsonSyntaxError& e) {
        throw RigConfigError(source_name, e.keyPath(), e.detail());
    }
    RigConfig c;
    ObjectReader r(doc, "", source_name);
    const Json* format = r.find("format");
    if (format == nullptr || !format->is_string() ||
        format->get<std::string>() != kRigConfigFormat) {
        r.fail("format", std::string("expected \"") + kRigConfigFormat + "\", got " +
                             (format == nullptr ? std::string("nothing") : describe(*format)));
    }
    if (const Json* j = r.object("camera")) {
        readCamera(*j, source_name, c.camera);
    }
    if (const Json* j = r.object("robot")) {
        readRobot(*j, source_name, c.robot);
    }
    if (const Json* j = r.object("slicer")) {
        ObjectReader s(*j, "slicer", source_name);
        c.slicer.listen = s.string("listen", c.slicer.listen);
        s.finish();
        if (!c.slicer.listen.empty()) {
            checkAddress(s, "slicer.listen", c.slicer.listen);
        }
    }
    c.needle_holder = needleHolderDefault(c.robot.arm);
    if (const Json* j = r.object("needle_holder")) {
        ObjectReader t(*j, "needle_holder", source_name);
        c.needle_holder.translation_mm =
            t.numbers<3>("translation_mm", c.needle_holder.translation_mm, -500.0, 500.0);
        c.needle_holder.rotation_deg =
            t.numbers<3>("rotation_deg", c.needle_holder.rotation_deg, -180.0, 180.0);
        t.finish();
        const ToolTransform identity = needleHolderDefault(c.robot.arm);
        if (isUrdfArm(c.robot.arm) && (c.needle_holder.translation_mm != identity.translation_mm ||
                                       c.needle_holder.rotation_deg != identity.rotation_deg)) {
            t.fail("needle_holder", "with robot.arm \"" + c.robot.arm.arm +
                                        "\" the needle holder is the URDF's tip link; expected "
                                        "translation_mm [0, 0, 0] and rotation_deg [0, 0, 0] "
                                        "(put the holder in the URDF)");
        }
    }
    if (const Json* j = r.object("needle")) {
        ObjectReader n(*j, "needle", source_name);
        c.needle.bevel_roll_deg = n.number("bevel_roll_deg", c.needle.bevel_roll_deg,
                                           -kMaxBevelRollDeg, kMaxBevelRollDeg);
        n.finish();
    }
    if (const Json* j = r.object("insertion_pid")) {
        ObjectReader p(*j, "insertion_pid", source_name);
        for (const auto& [key, gains] :
             {std::pair<const char*, PidTriple*>{"tilt", &c.insertion_pid.tilt},
              {"lateral", &c.insertion_pid.lateral},
              {"depth", &c.insertion_pid.depth}}) {
            if (const Json* g = p.object(key)) {
                ObjectReader k(*g, std::string("insertion_pid.") + key, source_name);
                gains->kp = k.number("kp", gains->kp, 0.0, 1e4);
                gains->ki = k.number("ki", gains->ki, 0.0, 1e6);
                gains->kd = k.number("kd", gains->kd, 0.0, 1e4);
                k.finish();
            }
        }
        p.finish();
    }
    if (const Json* j = r.object("duty_cycle")) {
        ObjectReader d(*j, "duty_cycle", source_name);
        c.duty_cycle.omega_ref_deg_s =
            d.number("omega_ref_deg_s", c.duty_cycle.omega_ref_deg_s, 0.0, 3600.0, true);
        c.duty_cycle.delta_s_mm = d.number("delta_s_mm", c.duty_cycle.delta_s_mm, 0.0, 20.0, true);
        d.finish();
    }
    if (const Json* j = r.object("control_loop")) {
        ObjectReader l(*j, "control_loop", source_name);
        c.control_loop.rate_hz = l.number("rate_hz", c.control_loop.rate_hz, 50.0, 10000.0);
        c.control_loop.max_wake_latency_ms =
            l.number("max_wake_latency_ms", c.control_loop.max_wake_latency_ms, 0.0, 1000.0, true);
        l.finish();
    }
    if (const Json* j = r.object("limits")) {
        ObjectReader l(*j, "limits", source_name);
        RigLimits& m = c.limits;
        m.max_insertion_speed_mm_s =
            l.number("max_insertion_speed_mm_s", m.max_insertion_speed_mm_s, 0.0, 100.0, true);
        m.max_spin_deg_s = l.number("max_spin_deg_s", m.max_spin_deg_s, 0.0, 3600.0, true);
        m.max_depth_mm = l.number("max_depth_mm", m.max_depth_mm, 0.0, 1000.0, true);
        m.following_error_deg =
            l.number("following_error_deg", m.following_error_deg, 0.0, 90.0, true);
        l.finish();
    }
    r.finish();
    if (c.duty_cycle.omega_ref_deg_s > c.limits.max_spin_deg_s) {
        r.fail("duty_cycle.omega_ref_deg_s", "expected at most limits.max_spin_deg_s (" +
                                                 std::to_string(c.limits.max_spin_deg_s) +
                                                 "), got " +
                                                 std::to_string(c.duty_cycle.omega_ref_deg_s));
    }
    return c;
}

RigConfig loadRigConfigFile(const std::string& path) {
    std::string text;
    try {
        text = readInputFile(path, kRigConfigFile);
    } catch (const InputFileError& e) {
        throw RigConfigError(path, "", e.detail());
    }
    return parseRigConfig(text, path);
}

std::string writeRigConfig(const RigConfig& c) {
    nlohmann::ordered_json j;
    j["format"] = kRigConfigFormat;
    j["camera"] = {
        {"source", kCameraSources[static_cast<std::size_t>(c.camera.source)]},
        {"device", c.camera.device},
        {"video_file", c.camera.video_file},
        {"width", c.camera.width},
        {"height", c.camera.height},
        {"fps", c.camera.fps},
        {"latency_ms", c.camera.latency_ms},
        {"calibration_file", c.camera.calibration_file},
        {"tip_tracking", kTrackings[static_cast<std::size_t>(c.camera.tip_tracking)]},
        {"stall_policy", kStallPolicies[static_cast<std::size_t>(c.camera.stall_policy)]}};
    if (c.camera.simulated) {
        j["camera"]["simulated"] = toJson(*c.camera.simulated);
    }
    j["robot"] = {{"backend", kBackends[static_cast<std::size_t>(c.robot.backend)]},
                  {"controller_address", c.robot.controller_address},
                  {"controller_token_file", c.robot.controller_token_file},
                  {"simulation_speed", c.robot.simulation_speed},
                  {"plugin", c.robot.plugin},
                  {"plugin_options", c.robot.plugin_options},
                  {"arm", c.robot.arm.arm},
                  {"urdf", c.robot.arm.urdf_path},
                  {"base_link", c.robot.arm.links.base_link},
                  {"tip_link", c.robot.arm.links.tip_link}};
    j["needle_holder"] = {{"translation_mm", c.needle_holder.translation_mm},
                          {"rotation_deg", c.needle_holder.rotation_deg}};
    j["needle"] = {{"bevel_roll_deg", c.needle.bevel_roll_deg}};
    const auto gains = [](const PidTriple& g) {
        return nlohmann::ordered_json{{"kp", g.kp}, {"ki", g.ki}, {"kd", g.kd}};
    };
    j["insertion_pid"] = {{"tilt", gains(c.insertion_pid.tilt)},
                          {"lateral", gains(c.insertion_pid.lateral)},
                          {"depth", gains(c.insertion_pid.depth)}};
    j["duty_cycle"] = {{"omega_ref_deg_s", c.duty_cycle.omega_ref_deg_s},
                       {"delta_s_mm", c.duty_cycle.delta_s_mm}};
    j["control_loop"] = {{"rate_hz", c.control_loop.rate_hz},
                         {"max_wake_latency_ms", c.control_loop.max_wake_latency_ms}};
    j["limits"] = {{"max_insertion_speed_mm_s", c.limits.max_insertion_speed_mm_s},
                   {"max_spin_deg_s", c.limits.max_spin_deg_s},
                   {"max_depth_mm", c.limits.max_depth_mm},
                   {"following_error_deg", c.limits.following_error_deg}};
    j["slicer"] = {{"listen", c.slicer.listen}};
    return j.dump(2) + "\n";
}

const char* toString(CameraSource source) {
    return kCameraSources[static_cast<std::size_t>(source)];
}
const char* toString(TipTracking tracking) {
    return kTrackings[static_cast<std::size_t>(tracking)];
}
const char* toString(RobotBackend backend) {
    return kBackends[static_cast<std::size_t>(backend)];
}

ToolTransform needleHolderDefault(const ArmChoice& arm) {
    ToolTransform t;
    if (isUrdfArm(arm)) {
        t.translation_mm = {0.0, 0.0, 0.0};
    }
    return t;
}

SerialManipulator rigArm(const RigConfig& config) {
    const ArmChoice& arm = config.robot.arm;
    try {
        if (isUrdfArm(arm)) {
            return armWithNeedleHolder(arm);
        }
    } catch (const UrdfError& e) {
        throw RigConfigError("rig configuration", arm.arm == "urdf" ? "robot.urdf" : "robot.arm",
                             e.what());
    }
    // The Viper's holder: the needle_holder transform after the tool-changer face.
    SerialManipulator viper = armWithNeedleHolder(arm, 0.0);
    const ToolTransform& h = config.needle_holder;
    const Eigen::Quaterniond r(
        Eigen::AngleAxisd(degToRad(h.rotation_deg[2]), Eigen::Vector3d::UnitZ()) *
        Eigen::AngleAxisd(degToRad(h.rotation_deg[1]), Eigen::Vector3d::UnitY()) *
        Eigen::AngleAxisd(degToRad(h.rotation_deg[0]), Eigen::Vector3d::UnitX()));
    viper.setToolFrame(DualQuaternion::fromRotationTranslation(
        r, Eigen::Vector3d(h.translation_mm[0], h.translation_mm[1], h.translation_mm[2]) * 1e-3));
    return viper;
}

}  // namespace needlesteer
