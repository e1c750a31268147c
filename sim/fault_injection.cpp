#include "sim/fault_injection.h"

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/common/angles.h"
#include "hw/simulated/simulated_viper.h"

namespace needlesteer::sim {

namespace {

using Kind = InjectedFault::Kind;

const char* const kExpected =
    "expected stuck-joint:J@T, encoder-noise:DEG@T+D, latency:MS@T+D, drop-frames:PCT@T+D, "
    "frozen-camera@T+D, planner-hang@T+D, stop@T or random (J 1-6; T seconds of simulated "
    "time, or millimetres of depth written Tmm; D seconds)";

struct KindName {
    Kind kind;
    const char* name;
    bool has_value;
    bool has_duration;
};
constexpr std::array<KindName, 7> kKinds{{
    {Kind::StuckJoint, "stuck-joint", true, false},
    {Kind::EncoderNoise, "encoder-noise", true, true},
    {Kind::LatencySpike, "latency", true, true},
    {Kind::DroppedFrames, "drop-frames", true, true},
    {Kind::FrozenCamera, "frozen-camera", false, true},
    {Kind::PlannerHang, "planner-hang", false, true},
    {Kind::OperatorStop, "stop", false, false},
}};

const KindName& kindName(Kind kind) {
    for (const KindName& k : kKinds) {
        if (k.kind == kind) {
            return k;
        }
    }
    return kKinds.front();
}

double number(const std::string& text, const std::string& spec, const char* what) {
    std::size_t used = 0;
    double value = 0.0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || text.empty() || !std::isfinite(value) || value < 0.0) {
        throw std::invalid_argument("--inject " + spec + ": " + what + " '" + text +
                                    "' is not a number >= 0; " + kExpected);
    }
    return value;
}

void parseValue(const std::string& value, const std::string& spec, InjectedFault& f) {
    switch (f.kind) {
        case Kind::StuckJoint: {
            const double j = number(value, spec, "the joint");
            if (j < 1.0 || j > 6.0 || j != std::floor(j)) {
                throw std::invalid_argument("--inject " + spec + ": joint " + value +
                                            "; expected 1 to 6");
            }
            f.joint = static_cast<int>(j) - 1;
            break;
        }
        case Kind::EncoderNoise:
            f.magnitude = degToRad(number(value, spec, "the noise"));
            break;
        case Kind::LatencySpike:
            f.magnitude = number(value, spec, "the latency") * 1e-3;
            break;
        case Kind::DroppedFrames: {
            const double pct = number(value, spec, "the share of frames lost");
            if (pct <= 0.0 || pct > 100.0) {
                throw std::invalid_argument("--inject " + spec + ": " + value +
                                            " % of the frames; expected more than 0 and at "
                                            "most 100");
            }
            f.magnitude = pct / 100.0;
            break;
        }
        default:
            break;
    }
}

InjectedFault parseOne(const std::string& spec) {
    const auto at = spec.find('@');
    if (at == std::string::npos) {
        throw std::invalid_argument("--inject " + spec + ": no start (@T); " + kExpected);
    }
    const std::string head = spec.substr(0, at);
    const auto colon = head.find(':');
    const std::string kind = head.substr(0, colon);
    const KindName* k = nullptr;
    for (const KindName& candidate : kKinds) {
        if (kind == candidate.name) {
            k = &candidate;
        }
    }
    if (k == nullptr) {
        throw std::invalid_argument("--inject " + spec + ": unknown fault '" + kind + "'; " +
                                    kExpected);
    }
    InjectedFault f;
    f.kind = k->kind;
    if (k->has_value != (colon != std::string::npos)) {
        throw std::invalid_argument("--inject " + spec + ": " + kind +
                                    (k->has_value ? " needs a value (" : " takes no value (") +
                                    kExpected + ")");
    }
    if (k->has_value) {
        parseValue(head.substr(colon + 1), spec, f);
    }
    std::string when = spec.substr(at + 1);
    const auto plus = when.find('+');
    std::string start = when.substr(0, plus);
    const bool by_depth = start.size() > 2 && start.compare(start.size() - 2, 2, "mm") == 0;
    if (by_depth) {
        start.resize(start.size() - 2);
        f.at_depth_mm = number(start, spec, "the start depth");
    } else {
        f.from_s = number(start, spec, "the start time");
    }
    if (k->has_duration != (plus != std::string::npos)) {
        throw std::invalid_argument("--inject " + spec + ": " + kind +
                                    (k->has_duration
                                         ? " needs a duration (@T+D); "
                                         : " lasts for the rest of the run, no duration; ") +
                                    kExpected);
    }
    if (k->has_duration) {
        f.for_s = number(when.substr(plus + 1), spec, "the duration");
    }
    return f;
}

std::string shortNumber(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

}  // namespace

std::vector<InjectedFault> parseInjectedFaults(const std::string& text) {
    std::vector<InjectedFault> out;
    std::stringstream in(text);
    std::string spec;
    while (std::getline(in, spec, ',')) {
        out.push_back(parseOne(spec));
    }
    if (out.empty()) {
        throw std::invalid_argument(std::string("--inject: nothing to inject; ") + kExpected);
    }
    return out;
}

std::string describe(const InjectedFault& f) {
    const KindName& k = kindName(f.kind);
    std::string s = k.name;
    switch (f.kind) {
        case Kind::StuckJoint:
            s += ":" + std::to_string(f.joint + 1);
            break;
        case Kind::EncoderNoise:
            s += ":" + shortNumber(radToDeg(f.magnitude));
            break;
        case Kind::LatencySpike:
            s += ":" + shortNumber(f.magnitude * 1e3);
            break;
        case Kind::DroppedFrames:
            s += ":" + shortNumber(f.magnitude * 100.0);
            break;
        default:
            break;
    }
    s += "@" + (f.at_depth_mm >= 0.0 ? shortNumber(f.at_depth_mm) + "mm" : shortNumber(f.from_s));
    if (k.has_duration) {
        s += "+" + shortNumber(f.for_s);
    }
    return s;
}

std::string describe(const std::vector<InjectedFault>& faults) {
    std::string s;
    for (const InjectedFault& f : faults) {
        s += (s.empty() ? "" : ",") + describe(f);
    }
    return s;
}

InjectedFault randomInjectedFault(std::uint64_t seed, double depth_horizon_mm) {
    std::mt19937_64 draw(seed ^ 0x66617566746c7473ULL);
    auto uniform = [&draw](double lo, double hi) {
        return std::uniform_real_distribution<double>(lo, hi)(draw);
    };
    InjectedFault f;
    f.kind = static_cast<Kind>(std::uniform_int_distribution<int>(0, kKinds.size() - 1)(draw));
    // Rounded to 0.1 so that describe() gives back exactly the fault that ran.
    const double hi = std::max(5.0, 0.8 * depth_horizon_mm);
    f.at_depth_mm = std::round(uniform(5.0, hi) * 10.0) / 10.0;
    // Magnitudes each fault's watchdog detects (docs/safety.md): a burst of 0.5-2 deg is far
    // beyond the encoders' noise, 60-150 ms of latency lags the joints past the following
    // error limit (50 ms and less may stay under it), a frozen camera or a hung planner lasts
    // longer than its watchdog's limit. Whether it trips also depends on the run: a stuck
    // joint that the path does not move, a camera when no feedback uses it, a planner when
    // nothing asks it for a plan.
    switch (f.kind) {
        case Kind::StuckJoint:
            f.joint = std::uniform_int_distribution<int>(0, 5)(draw);
            break;
        case Kind::EncoderNoise:
            f.magnitude = degToRad(std::round(uniform(0.5, 2.0) * 10.0) / 10.0);
            f.for_s = 1.0;
            break;
        case Kind::LatencySpike:
            f.magnitude = std::round(uniform(60.0, 150.0)) * 1e-3;
            f.for_s = 1.0;
            break;
        case Kind::DroppedFrames:
            f.magnitude = std::round(uniform(30.0, 90.0)) / 100.0;
            f.for_s = 3.0;
            break;
        case Kind::FrozenCamera:
            f.for_s = 2.0;
            break;
        case Kind::PlannerHang:
            f.for_s = 20.0;  // long enough to meet a replan request (clicks are 10 mm apart)
            break;
        case Kind::OperatorStop:
            break;
    }
    return f;
}

InjectedFault randomInjectedFault(std::uint64_t seed, const Scenario& scenario) {
    // Somewhere along the way to the target: its distance from the entry.
    return randomInjectedFault(seed, (scenario.target.position - scenario.entry.position).norm());
}

InjectionSchedule::InjectionSchedule(std::vector<InjectedFault> faults, std::uint64_t seed)
    : faults_(std::move(faults)),
      started_(faults_.size(), false),
      draws_(seed ^ 0x6672616d65736f6bULL) {}

void InjectionSchedule::update(double t_s, double depth_mm, SimulatedViper& viper) {
    for (std::size_t i = 0; i < faults_.size(); ++i) {
        InjectedFault& f = faults_[i];
        if (started_[i]) {
            continue;
        }
        if (f.at_depth_mm >= 0.0) {
            if (depth_mm < f.at_depth_mm) {
                continue;
            }
            f.from_s = t_s;
        }
        // Time-triggered rig faults are handed over at once: the Viper starts them itself.
        started_[i] = true;
        switch (f.kind) {
            case Kind::StuckJoint:
                viper.injectStuckJoint(f.joint, f.from_s);
                break;
            case Kind::EncoderNoise:
                viper.injectEncoderNoiseBurst(f.magnitude, f.from_s, f.from_s + f.for_s);
                break;
            case Kind::LatencySpike:
                viper.injectLatencySpike(f.magnitude, f.from_s, f.from_s + f.for_s);
                break;
            default:
                break;
        }
    }
}

// Fault i is in force at t: started (by time, or by depth once reached) and not yet over
// (a stuck joint and an operator stop last for the rest of the run).
bool InjectionSchedule::inForce(std::size_t i, double t_s) const {
    const InjectedFault& f = faults_[i];
    if ((f.at_depth_mm >= 0.0 && !started_[i]) || t_s < f.from_s) {
        return false;
    }
    return f.kind == Kind::StuckJoint || f.kind == Kind::OperatorStop || t_s < f.from_s + f.for_s;
}

bool InjectionSchedule::active(Kind kind, double t_s) const {
    for (std::size_t i = 0; i < faults_.size(); ++i) {
        if (faults_[i].kind == kind && inForce(i, t_s)) {
            return true;
        }
    }
    return false;
}

bool InjectionSchedule::frameLost(double t_s) {
    if (active(Kind::FrozenCamera, t_s)) {
        return true;
    }
    for (std::size_t i = 0; i < faults_.size(); ++i) {
        if (faults_[i].kind == Kind::DroppedFrames && inForce(i, t_s) &&
            std::uniform_real_distribution<double>(0.0, 1.0)(draws_) < faults_[i].magnitude) {
            return true;
        }
    }
    return false;
}

bool InjectionSchedule::plannerHung(double t_s) const {
    return active(Kind::PlannerHang, t_s);
}

bool InjectionSchedule::operatorStops(double t_s) const {
    return active(Kind::OperatorStop, t_s);
}

}  // namespace needlesteer::sim
