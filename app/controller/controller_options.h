#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/arm/shipped_arms.h"
#include "core/scenario/scenario.h"
#include "hw/link/endpoint.h"

// The command line of `needlesteer-controller`:
//   --listen ADDR:PORT   where to serve the console (default 127.0.0.1:18944); an address
//                        other than loopback needs --token-file
//   --token-file FILE    the shared secret a console must send in `auth` (16 characters
//                        at least, the file readable by its owner only)
//   --rate HZ            control loop rate (default 1000)
//   --robot NAME         robot backend: simulated (default, the simulated Viper s650) or
//                        plugin:PATH, a robot driver plugin (hw/robot/robot_plugin.h),
//                        checked when the options are parsed (loadable, ABI version)
//   --plugin-options S   the options string the plugin is created with
//   --arm NAME           the arm's kinematics (core/arm/shipped_arms.h): viper_s650 (default),
//                        viper_s650_urdf, ur5e, or urdf:FILE (the lab's own URDF, its root link
//                        to its only leaf); the plugin is created with it and the simulated rig
//                        simulates it
//   --bevel-roll-deg D   the bevel alignment's roll correction, [-45, 45] deg (the console's
//                        needle.bevel_roll_deg: `needlesteer align-bevel` finds it)
//   --scenario FILE      the scenario the simulated rig is built from (default: the
//                        simulation defaults)
//   --log FILE           append every state change and link event to FILE
//   --sessions DIR       where each insertion's session is recorded (default: as the
//                        console, $NEEDLESTEER_SESSION_DIR or ~/.local/share/needlesteer/sessions)
//   --no-record          do not record sessions
//   --no-realtime-priority  the control loop at normal priority (no SCHED_FIFO request:
//                        a desktop test, or a system that refuses it noisily)
//   --no-memory-lock     no mlockall (a machine with a low RLIMIT_MEMLOCK)
namespace needlesteer::controller {

struct ControllerOptions {
    link::Endpoint listen{"127.0.0.1", link::kDefaultIgtlPort};
    std::string token;  // read from --token-file; empty without one
    std::optional<std::string> token_file;
    double rate_hz = 1000.0;
    std::string robot = "simulated";  // "simulated" or "plugin"
    std::string robot_plugin;         // for "plugin": the absolute path of the library
    std::string robot_plugin_name;    // as the plugin names itself
    std::string plugin_options;
    ArmChoice arm;
    double bevel_roll_deg = 0.0;  // the duty cycling turns the bevel by it (rig's needle key)
    std::optional<std::string> scenario_file;
    std::optional<Scenario> scenario;  // loaded from scenario_file
    std::optional<std::string> log_file;
    std::optional<std::string> sessions_dir;  // nullopt: the default folder
    bool record = true;
    bool realtime_priority = true;  // SCHED_FIFO for the control loop, when granted
    bool lock_memory = true;        // mlockall, when granted
    bool help = false;
};

// Parses the arguments (without the program name). Throws cli::UsageError naming the
// option and what was expected.
ControllerOptions parseControllerOptions(const std::vector<std::string>& args);
std::string controllerUsage();

// Reads a token file: its first line, without surrounding white space. Throws
// cli::UsageError when the file is missing, too short, or readable by others.
std::string readTokenFile(const std::string& path);

}  // namespace needlesteer::controller
