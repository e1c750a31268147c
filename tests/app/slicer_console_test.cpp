// The console serving 3D Slicer (docs/slicer.md): with slicer.listen set, a client
// written against the plain OpenIGTLink library - as Slicer's OpenIGTLinkIF is - receives the
// planned target, the model's tip pose during an insertion and the rectified camera frame.
#include <igtlClientSocket.h>
#include <igtlImageMessage.h>
#include <igtlMessageHeader.h>
#include <igtlPointMessage.h>
#include <igtlTransformMessage.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>
#include <QLabel>
#include <QStandardPaths>
#include <QTest>

#include "app/console/main_window.h"

namespace needlesteer::console {
namespace {

// A Slicer stand-in on its own thread: reads every message with the library's two-step
// receive and keeps what the test checks.
class SlicerClient {
  public:
    explicit SlicerClient(int port) {
        socket_ = igtl::ClientSocket::New();
        connected_ = socket_->ConnectToServer("127.0.0.1", port) == 0;
        if (connected_) {
            socket_->SetReceiveTimeout(200);
            thread_ = std::thread([this] { run(); });
        }
    }
    ~SlicerClient() {
        stop_ = true;
        if (thread_.joinable()) {
            thread_.join();
        }
        socket_->CloseSocket();
    }
    bool connected() const { return connected_; }
    int tips() const { return tips_; }
    int frames() const { return frames_; }
    int targets() const { return targets_; }
    std::array<float, 3> lastTip() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return tip_;
    }
    std::array<float, 3> lastTarget() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return target_;
    }
    std::array<int, 3> frameSize() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return frame_size_;
    }

  private:
    void run() {
        while (!stop_) {
            auto header = igtl::MessageHeader::New();
            header->InitPack();
            if (socket_->Receive(header->GetPackPointer(), header->GetPackSize()) !=
                header->GetPackSize()) {
                continue;  // a quiet 200 ms
            }
            header->Unpack();
            const std::string type = header->GetDeviceType();
            const std::string device = header->GetDeviceName();
            igtl::MessageBase::Pointer message;
            if (type == "TRANSFORM") {
                message = igtl::TransformMessage::New();
            } else if (type == "POINT") {
                message = igtl::PointMessage::New();
            } else if (type == "IMAGE") {
                message = igtl::ImageMessage::New();
            } else {
                message = igtl::MessageBase::New();
            }
            message->SetMessageHeader(header);
            message->AllocatePack();
            socket_->SetReceiveTimeout(5000);  // the body follows its header at once
            socket_->Receive(message->GetPackBodyPointer(), message->GetPackBodySize());
            socket_->SetReceiveTimeout(200);
            if (!(message->Unpack(1) & igtl::MessageHeader::UNPACK_BODY)) {
                continue;  // a CRC failure: not counted
            }
            std::lock_guard<std::mutex> lock(mutex_);
            if (type == "TRANSFORM" && device == "NeedleTip") {
                igtl::Matrix4x4 m;
                static_cast<igtl::TransformMessage*>(message.GetPointer())->GetMatrix(m);
                tip_ = {m[0][3], m[1][3], m[2][3]};
                ++tips_;
            } else if (type == "POINT" && device == "Target") {
                igtl::PointElement::Pointer point;
                static_cast<igtl::PointMessage*>(message.GetPointer())->GetPointElement(0, point);
                igtlFloat32 p[3];
                point->GetPosition(p);
                target_ = {p[0], p[1], p[2]};
                ++targets_;
            } else if (type == "IMAGE" && device == "Frame") {
                int size[3];
                static_cast<igtl::ImageMessage*>(message.GetPointer())->GetDimensions(size);
                frame_size_ = {size[0], size[1], size[2]};
                ++frames_;
            }
        }
    }

    igtl::ClientSocket::Pointer socket_;
    bool connected_ = false;
    std::thread thread_;
    std::atomic<bool> stop_{false};
    mutable std::mutex mutex_;
    std::atomic<int> tips_{0}, frames_{0}, targets_{0};
    std::array<float, 3> tip_{}, target_{};
    std::array<int, 3> frame_size_{};
};

TEST(SlicerConsole, ASlicerClientReceivesTheTargetTheTipAndTheFrame) {
    QStandardPaths::setTestModeEnabled(true);
    RigConfig config;
    config.robot.simulation_speed = 10.0;
    config.slicer.listen = "127.0.0.1:0";  // an ephemeral port
    MainWindow window(composeConsole(config, QString()));
    window.resize(1400, 900);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    ASSERT_NE(window.slicerServer(), nullptr);
    const auto sessions =
        std::filesystem::temp_directory_path() /
        ("needlesteer-slicer-test-" + std::to_string(QCoreApplication::applicationPid()));
    window.procedure()->setSessionFolder(sessions);

    SlicerClient slicer(window.slicerServer()->port());
    ASSERT_TRUE(slicer.connected());
    QTRY_VERIFY_WITH_TIMEOUT(window.slicerServer()->clientCount() == 1, 5000);
    QTRY_VERIFY_WITH_TIMEOUT(window.procedurePanel()
                                 ->findChild<QLabel*>(QStringLiteral("slicer"))
                                 ->text()
                                 .contains(QStringLiteral("1 client")),
                             2000);
    // The target: plane (x, y) is Slicer's RAS (x, 0, -y) (docs/slicer.md).
    const Target target = window.document()->scenario().target;
    QTRY_VERIFY_WITH_TIMEOUT(slicer.targets() >= 1, 5000);
    EXPECT_NEAR(slicer.lastTarget()[0], target.position.x(), 1e-3);
    EXPECT_NEAR(slicer.lastTarget()[1], 0.0, 1e-3);
    EXPECT_NEAR(slicer.lastTarget()[2], -target.position.y(), 1e-3);
    // The frame: the rectified camera image, pixel for pixel.
    QTRY_VERIFY_WITH_TIMEOUT(window.camera()->isOpen() && slicer.frames() >= 1, 20000);
    const auto& c = *window.camera()->calibration();
    const auto size = slicer.frameSize();
    EXPECT_NEAR(size[0], c.rectified_size_mm.x() * c.px_per_mm, 1.0);
    EXPECT_NEAR(size[1], c.rectified_size_mm.y() * c.px_per_mm, 1.0);
    EXPECT_EQ(size[2], 1);
    const int frames_before = slicer.frames();
    QTest::qWait(1000);
    EXPECT_LE(slicer.frames() - frames_before, 11) << "at most 10 frames a second";
    EXPECT_GE(slicer.frames() - frames_before, 5);

    // The tip: the model's, during the insertion.
    EXPECT_EQ(slicer.tips(), 0) << "no tip before an insertion";
    window.action("plan")->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(window.procedure()->phase() == RunPhase::Planned, 10000);
    window.action("start")->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(window.procedure()->digest().latest() &&
                                 window.procedure()->digest().latest()->insertion_depth_mm > 5.0,
                             30000);
    QTRY_VERIFY_WITH_TIMEOUT(slicer.tips() >= 10, 5000);
    // The tip a frame or two ago (at 10x simulated time the needle moves ~1 mm a frame):
    // it must lie on the path the model tip has taken, in the plane y = 0 of Slicer.
    const auto tip = slicer.lastTip();
    EXPECT_NEAR(tip[1], 0.0, 1e-4);
    const Eigen::Vector2d plane(tip[0], -tip[2]);
    double nearest = 1e9;
    for (const Eigen::Vector2d& p : window.procedure()->digest().modelTrace()) {
        nearest = std::min(nearest, (p - plane).norm());
    }
    EXPECT_LT(nearest, 0.5) << "Slicer's tip (" << plane.transpose()
                            << ") is off the needle's path";
    window.procedure()->stop();
    window.document()->markSaved(QString());
    std::filesystem::remove_all(sessions);
}

}  // namespace
}  // namespace needlesteer::console
