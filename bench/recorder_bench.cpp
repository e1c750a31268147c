// Session recorder benchmark: a 5-minute simulated insertion with 1 kHz
// telemetry and 30 fps 1280x720 camera frames, produced by their own threads at those
// rates (or `--speed` times faster), recorded by hw/recording's Recorder. Prints the drops
// (must be zero), the recorder thread's CPU as a share of one core, the database size per
// minute, the longest commit, and the review's seek time (frame of an instant, decoded,
// plus the telemetry sample under the cursor).
//
//   bench_recorder [--minutes 5] [--speed 1] [--quality 85] [--dir DIR] [--keep]
//   bench_recorder --review-only SESSION    (time only the review of a kept session)

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/common/angles.h"
#include "core/session/event_payloads.h"
#include "core/session/frame_codec.h"
#include "core/session/session_replay.h"
#include "hw/recording/recorder.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace needlesteer;

struct Options {
    double minutes = 5.0;
    double speed = 1.0;
    int quality = 85;
    std::filesystem::path dir;
    bool keep = false;
    std::filesystem::path review_only;  // skip recording, time the review of this session
};

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const auto next = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "bench_recorder: %s needs a value\n", a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--minutes") {
            o.minutes = std::stod(next());
        } else if (a == "--speed") {
            o.speed = std::stod(next());
        } else if (a == "--quality") {
            o.quality = std::stoi(next());
        } else if (a == "--dir") {
            o.dir = next();
        } else if (a == "--keep") {
            o.keep = true;
        } else if (a == "--review-only") {
            o.review_only = next();
        } else {
            std::fprintf(stderr,
                         "usage: bench_recorder [--minutes M] [--speed S] [--quality Q] "
                         "[--dir DIR] [--keep] [--review-only SESSION]\n");
            std::exit(2);
        }
    }
    if (!(o.minutes > 0.0) || !(o.speed > 0.0)) {
        std::fprintf(stderr, "bench_recorder: --minutes and --speed must be positive\n");
        std::exit(2);
    }
    return o;
}

// What a webcam sees of the phantom: a lit translucent block with sensor noise (which is
// what makes JPEG frames as large as real ones), an obstacle, and the needle drawn anew in
// each frame as it goes deeper.
std::vector<cv::Mat> phantomBackgrounds() {
    std::vector<cv::Mat> out;
    for (int k = 0; k < 6; ++k) {
        cv::theRNG().state = static_cast<std::uint64_t>(7 + k);
        cv::Mat image(720, 1280, CV_8UC3);
        for (int y = 0; y < 720; ++y) {
            image.row(y).setTo(cv::Scalar(170 - y / 12, 180 - y / 14, 190 - y / 16));
        }
        cv::rectangle(image, {200, 40}, {1080, 700}, cv::Scalar(150, 165, 175), cv::FILLED);
        cv::circle(image, {700, 380}, 60, cv::Scalar(90, 100, 150), cv::FILLED, cv::LINE_AA);
        cv::Mat noise(720, 1280, CV_16SC3);
        cv::randn(noise, 0, 3.0);
        cv::Mat noisy;
        image.convertTo(noisy, CV_16SC3);
        noisy += noise;
        noisy.convertTo(image, CV_8UC3);
        out.push_back(image);
    }
    return out;
}

cv::Mat cameraFrame(const std::vector<cv::Mat>& backgrounds, int index, double depth_mm) {
    cv::Mat frame = backgrounds[static_cast<std::size_t>(index) % backgrounds.size()].clone();
    std::vector<cv::Point> needle;
    const double px_per_mm = 4.0;
    for (double s = 0.0; s <= depth_mm; s += 2.0) {
        // A gentle arc (kappa 0.002 /mm) going down the image.
        needle.emplace_back(static_cast<int>(640 + px_per_mm * 0.001 * s * s),
                            static_cast<int>(40 + px_per_mm * s));
    }
    if (needle.size() >= 2) {
        cv::polylines(frame, needle, false, cv::Scalar(35, 35, 40), 3, cv::LINE_AA);
    }
    return frame;
}

TelemetrySample sampleAt(long i) {
    TelemetrySample s;
    s.t_s = i * 0.001;
    const double depth = 0.5 * s.t_s;  // 0.5 mm/s: 150 mm in 5 minutes
    for (std::size_t j = 0; j < 6; ++j) {
        s.joint_measured[j] = 0.1 * static_cast<double>(j) + 1e-4 * std::sin(0.01 * i + j);
        s.joint_commanded[j] = s.joint_measured[j] + 1e-5;
    }
    s.joint_measured[5] = std::fmod(0.002 * i, 2 * kPi);
    s.task_value = {1e-4 * std::sin(0.003 * i), 0.4, 0.1, 0.0005};
    s.task_error = {1e-5, 2e-5, -1e-5, 1e-5};
    s.fsm_state = static_cast<DutyCycleState>(1 + (i / 700) % 3);
    s.dc_reference = 0.4;
    s.omega_rad_s = (i / 700) % 3 == 1 ? 2 * kPi : 0.0;
    s.nu_mm_s = 0.5;
    s.insertion_depth_mm = depth;
    s.model_tip_x_mm = 40.0 + 0.002 * depth * depth / 2;
    s.model_tip_y_mm = 5.0 + depth;
    s.model_tip_angle_rad = kPi / 2 - 0.004 * depth;
    s.measured_tip_valid = i % 33 == 0;
    s.measured_tip_x_mm = s.model_tip_x_mm + 0.1;
    s.measured_tip_y_mm = s.model_tip_y_mm - 0.1;
    s.measured_tip_angle_rad = s.model_tip_angle_rad;
    s.cycle_work_us = 18.0 + (i % 13);
    s.wake_latency_us = 4.0 + (i % 29);
    return s;
}

double percentile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1)));
    return v[k];
}

// What the review does when it opens a session and when the operator seeks: the open
// (index, events, decimated plots), then per seek the frame of the instant decoded, the
// sample under the cursor, the plan and scene in force.
bool reviewBenchmark(const std::filesystem::path& file, double recorded_s) {
    std::printf("\n-- review --\n");
    const auto open_start = Clock::now();
    SessionReplay replay(file);
    const double open_ms =
        std::chrono::duration<double, std::milli>(Clock::now() - open_start).count();
    std::printf(
        "open for review (frame index of %zu frames, %zu events, decimated plots of %llu "
        "samples): %.0f ms\n",
        replay.frames().size(), replay.events().size(),
        static_cast<unsigned long long>(replay.summary().telemetry_samples), open_ms);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> instant(0.0, recorded_s);
    std::vector<double> seek_ms;
    for (int k = 0; k < 300; ++k) {
        const double t = instant(rng);
        const auto s0 = Clock::now();
        const auto index = replay.frameIndexAt(t);
        const cv::Mat picture = index ? replay.frameImage(*index) : cv::Mat();
        const auto sample = replay.sampleAt(t);
        const auto plans = replay.plansUpTo(t);
        const auto scene = replay.sceneAt(t);
        seek_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - s0).count());
        if (picture.empty() || !sample) {
            std::printf("seek to %.3f s found no frame or sample\n", t);
            return false;
        }
    }
    std::printf(
        "seek to a random instant (frame found and decoded, sample under the cursor, "
        "plan and scene in force), 300 seeks: p50 %.1f ms, p95 %.1f ms, max %.1f ms "
        "(target < 100 ms)\n",
        percentile(seek_ms, 0.5), percentile(seek_ms, 0.95), percentile(seek_ms, 1.0));
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    const Options o = parse(argc, argv);
    if (!o.review_only.empty()) {
        return reviewBenchmark(o.review_only, SessionReader(o.review_only).summary().end_s) ? 0 : 1;
    }
    std::filesystem::path dir = o.dir;
    if (dir.empty()) {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "bench-recorder-XXXXXX").string();
        if (mkdtemp(pattern.data()) == nullptr) {
            std::perror("mkdtemp");
            return 1;
        }
        dir = pattern;
    }
    std::filesystem::create_directories(dir);
    const auto file = dir / "bench.nsession.sqlite";
    std::filesystem::remove(file);

    const long samples = std::lround(o.minutes * 60.0 * 1000.0);
    const long frames = std::lround(o.minutes * 60.0 * 30.0);
    std::printf(
        "recording %.1f min: %ld telemetry samples at 1 kHz, %ld frames 1280x720 at 30 fps, "
        "%.1fx real time, JPEG quality %d\n",
        o.minutes, samples, frames, o.speed, o.quality);
    const std::vector<cv::Mat> backgrounds = phantomBackgrounds();

    SessionSetup setup;
    setup.source = "bench_recorder";
    setup.scenario_name = "bench";
    setup.pixels_per_mm = 4.0;
    RecorderSettings settings;
    settings.jpeg_quality = o.quality;
    const auto wall_start = Clock::now();
    RecorderStats stats;
    {
        Recorder recorder(file, setup, settings);
        const auto period = [&](double seconds) {
            return std::chrono::duration_cast<Clock::duration>(
                std::chrono::duration<double>(seconds / o.speed));
        };
        const auto start = Clock::now();
        std::thread control([&] {
            for (long i = 0; i < samples; ++i) {
                std::this_thread::sleep_until(start + period(0.001) * i);
                recorder.pushTelemetry(sampleAt(i));
            }
        });
        std::thread camera([&] {
            for (long f = 0; f < frames; ++f) {
                std::this_thread::sleep_until(start + period(1.0 / 30.0) * f);
                const double t = f / 30.0;
                recorder.pushFrame(cameraFrame(backgrounds, static_cast<int>(f), 0.5 * t), t, f);
            }
        });
        std::thread gui([&] {
            const long seconds = std::lround(o.minutes * 60.0);
            for (long s = 0; s < seconds; ++s) {
                std::this_thread::sleep_until(start + period(1.0) * s);
                recorder.pushEvent(logEvent(s, "info", "second " + std::to_string(s)));
                if (s % 10 == 5) {
                    Configuration tip{{40.0, 5.0 + 0.5 * s}, kPi / 2};
                    recorder.pushEvent(tipUpdateEvent(s + 0.1, tip, "operator"));
                    RecordedPlan plan;
                    plan.plan_id = static_cast<std::uint64_t>(s);
                    plan.arcs.push_back({tip, 0.003, 150.0 - 0.5 * s});
                    plan.schedule.count = 1;
                    plan.schedule.segments[0] = {0.5 * s, 150.0, 0.25, 1};
                    recorder.pushEvent(planEvent(s + 0.12, plan, true));
                }
            }
        });
        control.join();
        camera.join();
        gui.join();
        recorder.stop();
        stats = recorder.stats();
    }
    const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
    const double recorded_s = o.minutes * 60.0;
    const double size_mb = static_cast<double>(std::filesystem::file_size(file)) / 1e6;

    std::printf("\n-- recording --\n");
    std::printf("written      telemetry %llu, frames %llu, events %llu\n",
                static_cast<unsigned long long>(stats.telemetry_written),
                static_cast<unsigned long long>(stats.frames_written),
                static_cast<unsigned long long>(stats.events_written));
    std::printf("dropped      telemetry %llu, frames %llu, events %llu%s\n",
                static_cast<unsigned long long>(stats.telemetry_dropped),
                static_cast<unsigned long long>(stats.frames_dropped),
                static_cast<unsigned long long>(stats.events_dropped),
                stats.telemetry_dropped + stats.frames_dropped + stats.events_dropped == 0
                    ? "  (zero: OK)"
                    : "  (NOT ZERO)");
    if (stats.failed) {
        std::printf("FAILED       %s\n", stats.error.c_str());
    }
    std::printf(
        "recorder CPU %.2f s over %.1f s wall = %.1f%% of one core while recording "
        "(%.1f%% of one core at the real rates)\n",
        stats.recorder_cpu_s, wall_s, 100.0 * stats.recorder_cpu_s / wall_s,
        100.0 * stats.recorder_cpu_s / recorded_s);
    std::printf("batches      %llu, longest commit %.1f ms, fullest telemetry backlog %zu of %zu\n",
                static_cast<unsigned long long>(stats.batches), stats.max_commit_ms,
                stats.max_telemetry_backlog, Recorder::kTelemetryCapacity - 1);
    std::printf("database     %.1f MB = %.1f MB per minute of insertion\n", size_mb,
                size_mb / o.minutes);

    const bool review_ok = reviewBenchmark(file, recorded_s);
    if (!o.keep) {
        std::filesystem::remove_all(dir);
    } else {
        std::printf("kept %s\n", file.c_str());
    }
    const bool no_drops =
        stats.telemetry_dropped + stats.frames_dropped + stats.events_dropped == 0;
    return no_drops && review_ok ? 0 : 1;
}
