#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "hw/robot/local_rig.h"
#include "hw/simulated/needle_tissue_model.h"
#include "hw/simulated/simulated_world.h"

// Publishes what the simulated camera films after every control cycle, without locking or
// allocating: the needle's truth (the tissue model's tip and depth), the controller's own
// depth and duty cycle (the tracker's prior at the capture instant), and the needle
// polyline's new points. The truth and the polyline belong to a NeedleTissueModel that
// outlives the tap (the simulated rig's, or the simulated tissue's of a plugin arm).
namespace needlesteer {

class WorldTap {
  public:
    WorldTap(const NeedleTissueModel& tissue, std::shared_ptr<SimulatedWorldFeed> feed)
        : tissue_(tissue), feed_(std::move(feed)) {}

    // Control thread, after the cycle that produced `sample`.
    void publish(const TelemetrySample& sample) noexcept;

  private:
    const NeedleTissueModel& tissue_;
    std::shared_ptr<SimulatedWorldFeed> feed_;
    std::size_t needle_sent_ = 0;  // control thread only
};

}  // namespace needlesteer
