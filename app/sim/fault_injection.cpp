#include "app/sim/fault_injection.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/common/angles.h"
#include "hw/robot/simulated_viper.h"

namespace needlesteer::sim {

namespace {

const char* const kExpected =
    "expected stuck-joint:J@T, encoder-noise:DEG@T+D or latency:MS@T+D (J 1-6, T and D "
    "seconds of simulated time)";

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

InjectedFault parseOne(const std::string& spec) {
    const auto colon = spec.find(':');
    const auto at = spec.find('@');
    if (colon == std::string::npos || at == std::string::npos || at < colon) {
        throw std::invalid_argument("--inject " + spec + ": " + kExpected);
    }
    const std::string kind = spec.substr(0, colon);
    const std::string value = spec.substr(colon + 1, at - colon - 1);
    const std::string when = spec.substr(at + 1);
    InjectedFault f;
    const auto plus = when.find('+');
    f.from_s = number(when.substr(0, plus), spec, "the start time");
    if (kind == "stuck-joint") {
        f.kind = InjectedFault::Kind::StuckJoint;
        const double j = number(value, spec, "the joint");
        if (j < 1.0 || j > 6.0 || j != std::floor(j)) {
            throw std::invalid_argument("--inject " + spec + ": joint " + value +
                                        "; expected 1 to 6");
        }
        f.joint = static_cast<int>(j) - 1;
        if (plus != std::string::npos) {
            throw std::invalid_argument("--inject " + spec +
                                        ": a stuck joint stays stuck; expected stuck-joint:J@T");
        }
        return f;
    }
    if (plus == std::string::npos) {
        throw std::invalid_argument("--inject " + spec + ": no duration; " + kExpected);
    }
    f.for_s = number(when.substr(plus + 1), spec, "the duration");
    if (kind == "encoder-noise") {
        f.kind = InjectedFault::Kind::EncoderNoise;
        f.magnitude = degToRad(number(value, spec, "the noise"));
    } else if (kind == "latency") {
        f.kind = InjectedFault::Kind::LatencySpike;
        f.magnitude = number(value, spec, "the latency") * 1e-3;
    } else {
        throw std::invalid_argument("--inject " + spec + ": unknown fault '" + kind + "'; " +
                                    kExpected);
    }
    return f;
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

void applyInjectedFaults(const std::vector<InjectedFault>& faults, SimulatedViper& viper) {
    for (const InjectedFault& f : faults) {
        switch (f.kind) {
            case InjectedFault::Kind::StuckJoint:
                viper.injectStuckJoint(f.joint, f.from_s);
                break;
            case InjectedFault::Kind::EncoderNoise:
                viper.injectEncoderNoiseBurst(f.magnitude, f.from_s, f.from_s + f.for_s);
                break;
            case InjectedFault::Kind::LatencySpike:
                viper.injectLatencySpike(f.magnitude, f.from_s, f.from_s + f.for_s);
                break;
        }
    }
}

}  // namespace needlesteer::sim
