#pragma once

#include <array>
#include <cstdint>

// The duty-cycle references of section IV-C, parametrised by insertion depth: what the
// reference selector makes of a planned path and what the duty-cycle controller reads at
// the current depth. Fixed capacity and trivially copyable, so a new schedule crosses to
// the control thread through a lock-free channel without allocating.
namespace needlesteer {

struct DutyCycleSegment {
    double from_depth_mm = 0.0;
    double to_depth_mm = 0.0;
    double duty_cycle = 1.0;  // (2): DC = 1 - |kappa| / kappa_max; 1 is straight
    int direction = 1;        // bevel side: +1 turns towards +y (kappa > 0), -1 the other way
};

struct DutyCycleSchedule {
    static constexpr int kCapacity = 64;

    std::array<DutyCycleSegment, kCapacity> segments{};
    int count = 0;
    std::uint64_t plan_id = 0;  // which plan this schedule came from

    bool empty() const { return count == 0; }
    double endDepthMm() const { return count == 0 ? 0.0 : segments[count - 1].to_depth_mm; }

    // The segment in force at `depth_mm`: the first whose [from, to) holds it; the last one
    // beyond its end, the first one before its start. Null when the schedule is empty.
    const DutyCycleSegment* at(double depth_mm) const {
        if (count == 0) {
            return nullptr;
        }
        for (int i = 0; i < count; ++i) {
            if (depth_mm < segments[i].to_depth_mm) {
                return &segments[i];
            }
        }
        return &segments[count - 1];
    }
};

}  // namespace needlesteer
