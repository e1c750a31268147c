// Every reader of a user's file, fed what is not a file of its kind: devices, a FIFO, a
// directory, a symbolic link loop, a missing, empty, oversized or garbage file, and the other
// readers' good files. Each must refuse, quickly, naming the file and what it is, with its own
// error type (readers.h): never a crash, a hang or an exception of another type.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <map>
#include <random>
#include <set>

#include "core/session/event_payloads.h"
#include "core/session/session_writer.h"
#include "tests/robustness/readers.h"
#include "tests/robustness/robustness_support.h"

namespace needlesteer::robustness {
namespace {

struct FileClass {
    std::string name;
    std::string path;
    std::string expected;  // in every refusal, unless the reader is exempted below
};

std::string garbage(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::string bytes(n, '\0');
    for (char& c : bytes) {
        c = static_cast<char>(rng());
    }
    return bytes;
}

TEST(BadFiles, EveryReaderRefusesWhatIsNotAFileOfItsKind) {
    Scratch dir;
    const std::vector<FileClass> classes = {
        {"/dev/zero", "/dev/zero", "a character device"},
        {"/dev/full", "/dev/full", "a character device"},
        {"a FIFO", dir.fifo("pipe"), "a FIFO"},
        {"a directory", (fs::create_directories(dir.path() / "folder"), dir / "folder"),
         "a directory"},
        {"a symbolic link loop", dir.symlinkLoop("loop"), "Too many levels of symbolic links"},
        {"a missing file", dir / "missing.json", "o such file or directory"},
        // Over every limit (the largest is 64 GiB); sparse, so it costs nothing.
        {"a 65 GiB file", dir.sparse("huge.bin", 65ULL << 30), "over the limit"},
        {"an empty file", dir.write("empty", ""), ""},
        {"garbage", dir.write("garbage.bin", garbage(4096, 1)), ""},
        {"text garbage", dir.write("garbage.txt", "{{{{ \"a\": [1, 2, , ]]] 1e999 \x01\x02"), ""},
    };
    for (const FileClass& c : classes) {
        for (const Reader& r : readers()) {
            const std::string what = r.kind + " reader on " + c.name;
            const auto start = std::chrono::steady_clock::now();
            std::string refusal;
            try {
                refusal = r.read(c.path);
            } catch (const std::exception& e) {
                ADD_FAILURE() << what << ": an exception escaped: " << e.what();
                continue;
            }
            const double seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            EXPECT_LT(seconds, 5.0) << what;
            EXPECT_FALSE(refusal.empty()) << what << " was accepted";
            EXPECT_NE(refusal.find(c.path), std::string::npos) << what << ": " << refusal;
            // The token reader checks the permissions first (a device is readable by all), and
            // a directory is what the camera reader takes for an image sequence.
            const bool exempt = r.kind == "token" ||
                                (r.kind == "video or image directory" && c.name == "a directory");
            if (!c.expected.empty() && !exempt) {
                EXPECT_NE(refusal.find(c.expected), std::string::npos) << what << ": " << refusal;
            }
        }
    }
}

// A good file of each kind, as the project writes them.
std::map<std::string, std::string> goodFiles(const Scratch& dir) {
    std::map<std::string, std::string> files;
    files["scenario"] = dir.write("good.scenario.json", shortScenario());
    files["rig configuration"] = dir.write("good.rig.json", goodRigConfig());
    files["calibration"] = dir.write("good.calibration.json", goodCalibration());
    files["tool"] = dir.write("good.tool.json", goodTool());
    files["trajectory CSV"] = dir.write("good.trajectory.csv", goodTrajectory());
    const std::string session = dir / "good.nsession.sqlite";
    {
        SessionSetup setup;
        setup.scenario_name = "good";
        SessionWriter writer(session, setup);
        TelemetrySample s;
        writer.writeTelemetry(s);
        writer.writeEvent(logEvent(0.0, "info", "hello"));
        writer.finish(SessionOutcome{"plan_complete", 0.5}, RecordingCounts{1, 0, 1});
    }
    files["session"] = session;
    cv::Mat image(48, 64, CV_8UC3, cv::Scalar(120, 130, 140));
    std::vector<unsigned char> png;
    cv::imencode(".png", image, png);
    files["image"] = dir.write("good.png", std::string(png.begin(), png.end()));
    dir.write("frames/000.png", std::string(png.begin(), png.end()));
    files["video or image directory"] = (dir.path() / "frames").string();
    const std::string token = dir.write("good.token", "0123456789abcdef0123456789abcdef\n");
    ::chmod(token.c_str(), 0600);
    files["token"] = token;
    return files;
}

TEST(BadFiles, EachReaderAcceptsItsOwnFilesAndRefusesTheOthers) {
    Scratch dir;
    const std::map<std::string, std::string> files = goodFiles(dir);
    const std::set<std::pair<std::string, std::string>> also_accepted = {};
    for (const Reader& r : readers()) {
        for (const auto& [kind, path] : files) {
            const std::string what = r.kind + " reader fed a " + kind + " file";
            std::string refusal;
            try {
                refusal = r.read(path);
            } catch (const std::exception& e) {
                ADD_FAILURE() << what << ": an exception escaped: " << e.what();
                continue;
            }
            if (kind == r.kind || also_accepted.count({r.kind, kind}) != 0) {
                EXPECT_TRUE(refusal.empty()) << what << ": " << refusal;
            } else {
                EXPECT_FALSE(refusal.empty()) << what << " was accepted";
                EXPECT_NE(refusal.find(path), std::string::npos) << what << ": " << refusal;
            }
        }
    }
}

}  // namespace
}  // namespace needlesteer::robustness

namespace needlesteer::robustness {
namespace {

// A PNG whose text chunk claims 2 GB in a file of a few hundred bytes (what the image
// directory's fuzz target found): libpng would allocate the claim. Refused, by the chunk,
// before the decoder sees it; the same PNG without the lie reads.
TEST(BadFiles, APngWhoseChunkClaimsMoreBytesThanTheFileHasIsRefused) {
    Scratch dir;
    const cv::Mat image(12, 16, CV_8UC1, cv::Scalar(128));
    std::vector<unsigned char> encoded;
    cv::imencode(".png", image, encoded);
    const std::string good(encoded.begin(), encoded.end());
    const std::size_t iend = good.rfind("IEND") - 4;  // its length field
    const std::string lie = bigEndian32(0x7A000025U) + "tEXtdate:create" + bigEndian32(0);
    const std::string liar = good.substr(0, iend) + lie + good.substr(iend);
    const std::string good_path = dir.write("good.png", good);
    const std::string liar_path = dir.write("liar.png", liar);
    EXPECT_EQ(vision::loadImageFile(good_path, cv::IMREAD_GRAYSCALE).cols, 16);
    try {
        (void)vision::loadImageFile(liar_path, cv::IMREAD_GRAYSCALE);
        ADD_FAILURE() << "the lying PNG was read";
    } catch (const vision::ImageFileError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(liar_path), std::string::npos) << what;
        EXPECT_NE(
            what.find("chunk 'tEXt' at byte " + std::to_string(iend) + " claims 2046820389 bytes"),
            std::string::npos)
            << what;
    }
}

}  // namespace
}  // namespace needlesteer::robustness
