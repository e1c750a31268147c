#pragma once

#include <array>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/arm/shipped_arms.h"
#include "core/common/input_error.h"
#include "core/procedure/procedure_policy.h"
#include "core/scenario/simulated_webcam.h"

// The rig configuration (`needlesteer.rig/1`, docs/rig-configuration.md): what the console
// drives — camera source, robot backend or controller address, the needle-holder tool
// transform, the insertion PID gains, omega_ref and delta_s of the duty-cycling, the
// control-loop rate and the safety limits. One JSON file, read strictly: an unknown key or
// a value out of range is an error naming its key path, never silently ignored.
namespace needlesteer {

inline constexpr const char* kRigConfigFormat = "needlesteer.rig/1";

enum class CameraSource { Simulated, Device, VideoFile };
enum class TipTracking { Manual, Automatic };
enum class RobotBackend { Simulated, Remote, Plugin };

struct CameraSettings {
    CameraSource source = CameraSource::Simulated;
    std::string device = "/dev/video0";  // path or index, for source == Device
    std::string video_file;              // for source == VideoFile
    int width = 1280;
    int height = 720;
    double fps = 30.0;
    // A live device's exposure-to-delivery delay (measure it: film a millisecond clock shown
    // on the screen, docs/vision.md): a frame's capture instant is its arrival minus this, so
    // the tracker's prior is the robot's depth at the exposure. 0: not compensated.
    double latency_ms = 0.0;
    std::string calibration_file;  // empty: the simulated camera's own calibration
    TipTracking tip_tracking = TipTracking::Manual;
    // No frame for 1 s during an insertion: pause it, or go on on the model with a warning.
    CameraStallPolicy stall_policy = CameraStallPolicy::Pause;
    // The simulated camera's webcam realism (`camera.simulated`); absent: the scenario's
    // `simulation.camera`, else SimulatedWebcam's defaults.
    std::optional<SimulatedWebcam> simulated;
};

struct RobotSettings {
    RobotBackend backend = RobotBackend::Simulated;
    std::string controller_address = "127.0.0.1:18944";  // needlesteer-controller (OpenIGTLink)
    std::string controller_token_file;  // the link's shared secret; empty: none (loopback)
    // Simulated rig only: 1 runs the control loop in real time on the real-time loop thread;
    // above 1 the same control cycle runs in simulated time, that many times faster than
    // the wall clock (demonstrations, tests). A real rig always runs in real time.
    double simulation_speed = 1.0;
    // backend "plugin": the driver plugin's shared library (hw/robot/robot_plugin.h) and the
    // free-form options string it is created with.
    std::string plugin;
    std::string plugin_options;
    // The arm's kinematics (core/arm/shipped_arms.h): robot.arm, robot.urdf, robot.base_link,
    // robot.tip_link. Every backend's controller uses it; the simulated rig simulates it.
    ArmChoice arm;
};

// The needle holder's frame in the tool-changer (flange) frame of the built-in Viper s650
// (robot.arm "viper_s650"): translation, then fixed-axis rotations about x, y and z (roll,
// pitch, yaw). A URDF arm's needle holder is its tip link: the section must then be the
// identity, which is its default for those arms (needleHolderDefault).
struct ToolTransform {
    std::array<double, 3> translation_mm{0.0, 0.0, 50.0};
    std::array<double, 3> rotation_deg{0.0, 0.0, 0.0};
};

struct PidTriple {
    double kp = 20.0;   // 1/s
    double ki = 100.0;  // 1/s^2
    double kd = 0.0;
};

// Gains of the discrete PID of section V-B over x = [beta, x, y, nu]: one set for the tilt
// beta, one shared by the lateral x and y, one for the insertion along the axis. The
// defaults are core/control's (a critically damped pole pair at 10 rad/s).
struct InsertionPidGains {
    PidTriple tilt;
    PidTriple lateral;
    PidTriple depth;
};

struct DutyCycleSettings {
    double omega_ref_deg_s = 360.0;  // spin speed of ROT+INS (section II)
    double delta_s_mm = 1.0;         // insertion per cycle, nu = delta_s / T of (3)
};

struct ControlLoopSettings {
    double rate_hz = 1000.0;
    double max_wake_latency_ms = 50.0;  // a later wake-up is a fault that stops motion
};

struct RigLimits {
    double max_insertion_speed_mm_s = 5.0;
    double max_spin_deg_s = 600.0;     // joint 6's speed limit
    double max_depth_mm = 250.0;       // hard cap above any scenario's max_depth_mm
    double following_error_deg = 0.3;  // joints 1-5; joint 6 spins behind its servo lag
};

// The needle as mounted in its holder. The bevel alignment of the calibration (section VI,
// core/vision/bevel_alignment.h) finds the roll the bevel sits at off the calibrated bevel side
// and stores its opposite here: joint 6 then turns the needle by bevel_roll_deg before the
// first insertion, every bevel angle of the duty-cycling (the calibrated side and the half turn
// from it) offset by it, so that the needle bends in the phantom plane.
struct NeedleSettings {
    double bevel_roll_deg = 0.0;  // in [-45, 45]
};

// The 3D Slicer server (docs/slicer.md): empty `listen` serves nothing.
struct SlicerSettings {
    std::string listen;  // "ADDR:PORT", e.g. "127.0.0.1:18945"
};

ToolTransform needleHolderDefault(const ArmChoice& arm);

struct RigConfig {
    CameraSettings camera;
    RobotSettings robot;
    ToolTransform needle_holder;
    NeedleSettings needle;
    InsertionPidGains insertion_pid;
    DutyCycleSettings duty_cycle;
    ControlLoopSettings control_loop;
    RigLimits limits;
    SlicerSettings slicer;
};

// "<source>: <key path>: <what was expected, got what>".
class RigConfigError : public InputError {
  public:
    RigConfigError(const std::string& source, const std::string& key_path,
                   const std::string& detail);
    const std::string& keyPath() const { return key_path_; }

  private:
    std::string key_path_;
};

RigConfig parseRigConfig(const std::string& json_text, const std::string& source_name);
RigConfig loadRigConfigFile(const std::string& path);
// Every key written explicitly; parseRigConfig(writeRigConfig(c)) == c.
std::string writeRigConfig(const RigConfig& config);

const char* toString(CameraSource source);
const char* toString(TipTracking tracking);
const char* toString(RobotBackend backend);

// The arm the configuration names, base frame to needle holder: what the controller and the
// simulated rig are built with. Throws RigConfigError (key path robot.arm or robot.urdf) when
// the URDF is refused, with the loader's reason. parseRigConfig has already checked this
// once; the file may have changed since.
SerialManipulator rigArm(const RigConfig& config);

}  // namespace needlesteer
