// `needlesteer align-bevel`: the bevel alignment of the calibration (section VI) -- pure
// insertions at a few holder roll offsets, the in-plane curvature of each from its tracked tip
// trajectory, the fit kappa cos(theta + phi) (core/vision/bevel_alignment.h), and the roll
// -phi to store as the rig's needle.bevel_roll_deg. The trajectories come from CSV files
// (`--run OFFSET_DEG:FILE.csv`, one per insertion) or from the simulated rig's camera
// (`--simulate SCENARIO.json`, the scenario's misalignment drawn from `--seed`).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/args/arguments.h"
#include "core/common/output_path.h"
#include "core/scenario/scenario_loader.h"
#include "core/scenario/simulation_draw.h"
#include "core/vision/bevel_alignment.h"
#include "core/vision/trajectory_file.h"
#include "hw/camera/pure_insertion_runs.h"
#include "hw/config/rig_config.h"

namespace needlesteer::cli {

int runAlignBevel(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

namespace {

using Json = nlohmann::ordered_json;

constexpr double kMaxRollDeg = 45.0;  // needle.bevel_roll_deg's range

Arguments alignArguments() {
    Arguments a;
    a.option("run", true,
             "OFFSET_DEG:TRAJECTORY.csv, one per pure insertion (give it 3 times or more): the "
             "holder's roll offset and the tracked tip (x_mm,y_mm per line)")
        .option("simulate", true, "SCENARIO.json: film the pure insertions on the simulated rig")
        .option("offsets", true, "with --simulate: roll offsets in deg (default -30,-15,0,15,30)")
        .option("seed", true, "with --simulate: the draw of the scenario's laws (default its own)")
        .option("depth", true, "with --simulate: depth of each insertion, mm (default 100)")
        .option("fps", true, "with --simulate: the camera's frame rate (default 30)")
        .option("config", true, "the rig configuration in force (its needle.bevel_roll_deg)")
        .option("write-rig", true, "write the configuration with the new roll to this file")
        .option("json", false, "print one JSON object")
        .option("help", false, "show this help");
    return a;
}

struct Inputs {
    std::vector<double> offsets_deg;
    std::vector<std::string> files;  // for --run
    std::vector<std::vector<Eigen::Vector2d>> trajectories;
    std::vector<double> true_out_of_plane_mm;  // for --simulate
    std::optional<double> true_misalignment_deg;
};

// "OFFSET:FILE": the offset is everything before the first ':'.
void readRun(const std::string& text, Inputs& in) {
    const auto colon = text.find(':');
    const std::optional<double> offset =
        colon == std::string::npos ? std::nullopt : parseNumber(text.substr(0, colon));
    if (!offset || colon + 1 >= text.size()) {
        throw UsageError("option --run: expected OFFSET_DEG:FILE.csv (e.g. -10:run1.csv), got '" +
                         text + "'");
    }
    const std::string file = text.substr(colon + 1);
    try {
        in.trajectories.push_back(vision::loadTrajectory(file));
    } catch (const vision::TrajectoryFileError& e) {
        throw UsageError(e.what());
    }
    in.offsets_deg.push_back(*offset);
    in.files.push_back(file);
}

void simulate(const Arguments& a, double rig_roll_deg, Inputs& in) {
    Scenario scenario = loadScenarioFile(*a.value("simulate"));
    if (!scenario.simulation) {
        throw UsageError("option --simulate: " + *a.value("simulate") +
                         " has no \"simulation\" block: the simulated rig has no tissue to insert "
                         "into");
    }
    const long seed = a.integer("seed", static_cast<long>(scenario.simulation->seed), 0,
                                std::numeric_limits<long>::max());
    scenario = drawSimulation(scenario, static_cast<std::uint64_t>(seed));
    const double fps = a.number("fps", 30.0, closedRange(1.0, 240.0));
    const double depth = a.number("depth", 100.0, closedRange(20.0, 250.0));
    in.offsets_deg = a.has("offsets") ? a.numberList("offsets")
                                      : std::vector<double>{-30.0, -15.0, 0.0, 15.0, 30.0};
    for (double o : in.offsets_deg) {
        if (std::abs(o + rig_roll_deg) > 90.0) {
            throw UsageError("option --offsets: " + std::to_string(o) +
                             " deg (with the configured roll) is beyond 90 deg; expected "
                             "offsets of a few tens of degrees");
        }
    }
    // The simulated camera calibrated as an operator would (a chessboard in the plane).
    const vision::CameraCalibration calibration =
        camera::calibrateSimulatedCameraFor(scenario, fps);
    std::vector<double> holder = in.offsets_deg;
    for (double& o : holder) {
        o += rig_roll_deg;  // the holder turns by the configured roll and the offset
    }
    for (camera::FilmedInsertion& f :
         camera::filmPureInsertions(scenario, fps, holder, depth, calibration)) {
        in.trajectories.push_back(std::move(f.tips_mm));
        in.true_out_of_plane_mm.push_back(f.true_out_of_plane_mm);
    }
    const MisalignmentEffect& m = scenario.simulation->tissue.misalignment;
    in.true_misalignment_deg = m.on ? m.bevel_deg : 0.0;
}

// Written beside the target and renamed over it: a crash never leaves half a file.
void writeAtomically(const std::string& path, const std::string& text) {
    const std::string part = path + ".part";
    {
        std::ofstream f(part, std::ios::binary | std::ios::trunc);
        f << text;
        f.flush();
        if (!f) {
            std::remove(part.c_str());
            throw UsageError("option --write-rig: cannot write " + path +
                             "; expected a writable path");
        }
    }
    if (std::rename(part.c_str(), path.c_str()) != 0) {
        std::remove(part.c_str());
        throw UsageError("option --write-rig: cannot replace " + path);
    }
}

Json toJson(const Inputs& in, const vision::BevelAlignmentRuns& r, double rig_roll_deg,
            double stored_roll_deg) {
    const vision::BevelAlignment& f = r.alignment;
    Json j;
    j["valid"] = f.valid;
    if (!f.valid) {
        j["reason"] = f.reason;
    }
    j["misalignment_deg"] = f.misalignment_deg;
    j["misalignment_sigma_deg"] = f.misalignment_sigma_deg;
    j["kappa_per_mm"] = f.kappa_per_mm;
    j["rms_residual_per_mm"] = f.rms_residual_per_mm;
    j["correction_deg"] = f.correction_deg;
    j["configured_roll_deg"] = rig_roll_deg;
    j["bevel_roll_deg"] = stored_roll_deg;
    if (in.true_misalignment_deg) {
        j["true_misalignment_deg"] = *in.true_misalignment_deg;  // simulation only
    }
    Json runs = Json::array();
    for (std::size_t i = 0; i < r.arcs.size(); ++i) {
        Json run;
        run["roll_offset_deg"] = in.offsets_deg[i];
        if (!in.files.empty()) {
            run["file"] = in.files[i];
        }
        run["kappa_per_mm"] = r.arcs[i].kappa_per_mm;
        run["in_plane_kappa_per_mm"] = std::abs(r.in_plane[i].kappa_per_mm);
        run["fitted_kappa_per_mm"] = f.seenKappaAt(in.offsets_deg[i]);
        run["residual_per_mm"] = f.residuals_per_mm.empty() ? 0.0 : f.residuals_per_mm[i];
        run["arc_rms_mm"] = r.arcs[i].rms_residual_mm;
        run["points"] = r.arcs[i].points;
        if (!in.true_out_of_plane_mm.empty()) {
            run["true_out_of_plane_mm"] = in.true_out_of_plane_mm[i];
        }
        runs.push_back(std::move(run));
    }
    j["insertions"] = std::move(runs);
    return j;
}

void printText(std::ostream& out, const Inputs& in, const vision::BevelAlignmentRuns& r,
               double stored_roll_deg) {
    const vision::BevelAlignment& f = r.alignment;
    out << std::fixed << std::setprecision(2);
    out << "misalignment_deg: " << f.misalignment_deg << " +- " << f.misalignment_sigma_deg
        << (f.valid ? "" : "  (REFUSED: " + f.reason + ")") << "\n";
    if (in.true_misalignment_deg) {
        out << "true_misalignment_deg: " << *in.true_misalignment_deg << " (simulation)\n";
    }
    out << "correction_deg: " << f.correction_deg << " (needle.bevel_roll_deg " << stored_roll_deg
        << ")\n"
        << std::setprecision(6) << "kappa_per_mm: " << f.kappa_per_mm
        << ", rms_residual_per_mm: " << f.rms_residual_per_mm << "\n";
    for (std::size_t i = 0; i < r.arcs.size(); ++i) {
        out << "  offset " << std::setprecision(1) << in.offsets_deg[i] << " deg: kappa "
            << std::setprecision(6) << r.arcs[i].kappa_per_mm << ", fitted "
            << f.seenKappaAt(in.offsets_deg[i]) << ", arc rms " << std::setprecision(3)
            << r.arcs[i].rms_residual_mm << " mm";
        if (!in.true_out_of_plane_mm.empty()) {
            out << ", true out of plane " << in.true_out_of_plane_mm[i] << " mm";
        }
        out << "\n";
    }
}

}  // namespace

int runAlignBevel(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    const auto usage_error = [&](const std::string& message) {
        err << "needlesteer align-bevel: " << message << "\n";
        return 2;
    };
    Arguments a = alignArguments();
    Inputs in;
    RigConfig rig;
    std::optional<std::string> write_path;
    vision::BevelAlignmentRuns result;
    try {
        a.parse(args);
        if (a.has("help")) {
            out << "Usage: needlesteer align-bevel --run OFFSET_DEG:FILE.csv... [options]\n"
                << "       needlesteer align-bevel --simulate SCENARIO.json [options]\n"
                << "Finds the roll of the bevel in the needle holder from pure insertions at a "
                   "few\n"
                << "holder roll offsets (the seen curvature is kappa cos(offset + phi)) and the\n"
                << "roll -phi to store as needle.bevel_roll_deg. Exit status: 0 aligned, 1 the "
                   "fit\n"
                << "is refused (the reason is printed), 2 bad input.\n\nOptions:\n"
                << a.help();
            return 0;
        }
        if (!a.positional().empty()) {
            throw UsageError("unexpected argument '" + a.positional().front() +
                             "'; expected --run OFFSET_DEG:FILE.csv or --simulate SCENARIO.json");
        }
        if (a.has("run") == a.has("simulate")) {
            throw UsageError(
                "expected either --run OFFSET_DEG:FILE.csv (3 or more) or --simulate "
                "SCENARIO.json");
        }
        if (a.has("run")) {
            for (const char* option : {"offsets", "seed", "depth", "fps"}) {
                if (a.has(option)) {
                    throw UsageError(std::string("option --") + option +
                                     " is for --simulate; with --run each file gives its offset");
                }
            }
        }
        std::vector<std::string> inputs;
        if (const auto config = a.value("config")) {
            try {
                rig = loadRigConfigFile(*config);
            } catch (const RigConfigError& e) {
                throw UsageError(std::string("option --config: ") + e.what());
            }
            inputs.push_back(*config);
        }
        for (const std::string& run : a.values("run")) {
            readRun(run, in);
            inputs.push_back(in.files.back());
        }
        if (const auto scenario = a.value("simulate")) {
            inputs.push_back(*scenario);
        }
        if ((write_path = a.value("write-rig"))) {
            if (const std::string input = inputOverwrittenBy(*write_path, inputs); !input.empty()) {
                throw UsageError("option --write-rig: " + *write_path +
                                 " would overwrite the input " + input +
                                 "; expected an output elsewhere");
            }
        }
        if (a.has("simulate")) {
            simulate(a, rig.needle.bevel_roll_deg, in);
        }
        result = vision::alignBevelFromTrajectories(in.offsets_deg, in.trajectories);
    } catch (const vision::InvalidTrajectory& e) {
        return usage_error(e.index() >= 0 && e.index() < static_cast<int>(in.files.size())
                               ? in.files[static_cast<std::size_t>(e.index())] + ": " + e.what()
                               : std::string(e.what()));
    } catch (const InputError& e) {
        return usage_error(e.what());
    }

    vision::BevelAlignment& f = result.alignment;
    const double stored = rig.needle.bevel_roll_deg + f.correction_deg;
    if (f.valid && std::abs(stored) > kMaxRollDeg) {
        f.valid = false;
        f.reason = "the configured roll plus the correction is " + std::to_string(stored) +
                   " deg, beyond needle.bevel_roll_deg's [-45, 45]: remount the needle";
    }
    if (a.has("json")) {
        out << toJson(in, result, rig.needle.bevel_roll_deg, stored).dump() << "\n";
    } else {
        printText(out, in, result, stored);
    }
    if (!f.valid) {
        err << "needlesteer align-bevel: " << f.reason << "\n";
        return 1;
    }
    if (write_path) {
        rig.needle.bevel_roll_deg = stored;
        try {
            writeAtomically(*write_path, writeRigConfig(rig));
        } catch (const UsageError& e) {
            return usage_error(e.what());
        }
        if (!a.has("json")) {
            out << "wrote " << *write_path << " (needle.bevel_roll_deg " << stored << ")\n";
        }
    }
    return 0;
}

}  // namespace needlesteer::cli
