// Clients written against the plain OpenIGTLink library (igtl::ClientSocket and the
// message classes, as 3D Slicer or PLUS use them), not the project's wrapper: what they
// receive is what any OpenIGTLink v2 peer receives.
#include <gtest/gtest.h>
#include <igtlClientSocket.h>
#include <igtlImageMessage.h>
#include <igtlMessageHeader.h>
#include <igtlPointMessage.h>
#include <igtlStatusMessage.h>
#include <igtlStringMessage.h>
#include <igtlTransformMessage.h>

#include <chrono>
#include <map>
#include <string>

#include "hw/link/slicer_server.h"
#include "tests/hw/link/link_test_support.h"

namespace needlesteer::link {
namespace {

using testing::ServerThread;
using testing::waitFor;

void sendString(igtl::ClientSocket::Pointer& socket, const char* device, const char* text) {
    auto message = igtl::StringMessage::New();
    message->SetDeviceName(device);
    message->SetString(text);
    message->Pack();
    ASSERT_EQ(socket->Send(message->GetPackPointer(), message->GetPackSize()), 1);
}

// Receives one message with the library's two-step read; false on time-out or close.
bool receive(igtl::ClientSocket::Pointer& socket, igtl::MessageHeader::Pointer& header,
             std::vector<unsigned char>& body) {
    header = igtl::MessageHeader::New();
    header->InitPack();
    if (socket->Receive(header->GetPackPointer(), header->GetPackSize()) != header->GetPackSize()) {
        return false;
    }
    header->Unpack();
    body.resize(static_cast<std::size_t>(header->GetBodySizeToRead()));
    return body.empty() || socket->Receive(body.data(), static_cast<int>(body.size())) ==
                               static_cast<int>(body.size());
}

template <typename Message>
typename Message::Pointer unpack(const igtl::MessageHeader::Pointer& header,
                                 const std::vector<unsigned char>& body) {
    auto message = Message::New();
    message->SetMessageHeader(header);
    message->AllocatePack();
    std::memcpy(message->GetPackBodyPointer(), body.data(), body.size());
    EXPECT_TRUE(message->Unpack(1) & igtl::MessageHeader::UNPACK_BODY) << "CRC check failed";
    return message;
}

TEST(PlainIgtlClient, ReceivesTheControllersTransformAndStatusStream) {
    ServerThread server("plain");
    ASSERT_TRUE(server.opened);
    auto socket = igtl::ClientSocket::New();
    ASSERT_EQ(socket->ConnectToServer("127.0.0.1", server.port), 0);
    socket->SetReceiveTimeout(2000);
    sendString(socket, "CMD_1", R"({"name":"auth","token":"plain"})");
    sendString(socket, "CMD_2",
               R"({"name":"set_schedule","schedule":{"plan_id":1,"segments":[)"
               R"({"from_mm":0,"to_mm":50,"duty_cycle":0.5,"direction":1}]}})");
    sendString(socket, "CMD_3", R"({"name":"start"})");

    std::map<std::string, std::string> acks;
    int tips = 0, statuses = 0, heartbeats = 0;
    std::string last_state;
    float tip_x = 0.0F;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(400);
    while (std::chrono::steady_clock::now() < deadline) {
        igtl::MessageHeader::Pointer header;
        std::vector<unsigned char> body;
        ASSERT_TRUE(receive(socket, header, body));
        const std::string type = header->GetDeviceType();
        const std::string device = header->GetDeviceName();
        if (type == "STRING") {
            acks[device] = unpack<igtl::StringMessage>(header, body)->GetString();
        } else if (type == "TRANSFORM" && device == "NeedleTip") {
            igtl::Matrix4x4 m;
            unpack<igtl::TransformMessage>(header, body)->GetMatrix(m);
            tip_x = m[0][3];
            ++tips;
        } else if (type == "STATUS") {
            auto status = unpack<igtl::StatusMessage>(header, body);
            if (device == "Controller") {
                ++statuses;
                last_state = status->GetErrorName();
                EXPECT_EQ(status->GetCode(), last_state == "IDLE"
                                                 ? igtl::StatusMessage::STATUS_NOT_READY
                                                 : igtl::StatusMessage::STATUS_OK);
            } else if (device == "Heartbeat") {
                ++heartbeats;
            }
        }
    }
    EXPECT_NE(acks["ACK_1"].find(R"("ok":true)"), std::string::npos) << acks["ACK_1"];
    EXPECT_NE(acks["ACK_3"].find(R"("state":"RUNNING")"), std::string::npos) << acks["ACK_3"];
    EXPECT_GE(tips, 5);      // 25 Hz over 0.4 s
    EXPECT_GT(tip_x, 0.0F);  // the fake rig inserted along +x
    EXPECT_GE(statuses, 2);  // on auth and on each state change
    EXPECT_EQ(last_state, "RUNNING");
    EXPECT_GE(heartbeats, 1);
    socket->CloseSocket();
}

TEST(PlainIgtlClient, ReceivesTipTargetAndFrameFromTheSlicerServer) {
    SlicerServer slicer(SlicerServerConfig{Endpoint{"127.0.0.1", 0}});
    std::string error;
    ASSERT_TRUE(slicer.start(error)) << error;
    auto socket = igtl::ClientSocket::New();
    ASSERT_EQ(socket->ConnectToServer("127.0.0.1", slicer.port()), 0);
    socket->SetReceiveTimeout(2000);
    ASSERT_TRUE(waitFor([&] { return slicer.clientCount() == 1; }, 2.0));

    Configuration tip;
    tip.position = {20.0, 35.0};
    tip.angle_rad = 0.5 * 3.14159265358979;  // heading +y, down the image
    slicer.publishTip(tip);
    slicer.publishTarget({42.0, 80.0});
    PlaneFrame frame;
    frame.width = 8;
    frame.height = 4;
    frame.pixels.assign(32, 100);
    frame.pixels[9] = 250;  // pixel (1, 1)
    frame.mm_per_pixel = 0.5;
    slicer.publishFrame(frame);

    bool got_tip = false, got_target = false, got_frame = false;
    for (int i = 0; i < 3; ++i) {
        igtl::MessageHeader::Pointer header;
        std::vector<unsigned char> body;
        ASSERT_TRUE(receive(socket, header, body));
        const std::string type = header->GetDeviceType();
        if (type == "TRANSFORM") {
            igtl::Matrix4x4 m;
            unpack<igtl::TransformMessage>(header, body)->GetMatrix(m);
            EXPECT_FLOAT_EQ(m[0][3], 20.0F);    // R = x
            EXPECT_FLOAT_EQ(m[2][3], -35.0F);   // S = -y
            EXPECT_NEAR(m[2][0], -1.0F, 1e-6);  // the heading (+y) points inferior
            got_tip = true;
        } else if (type == "POINT") {
            auto points = unpack<igtl::PointMessage>(header, body);
            ASSERT_EQ(points->GetNumberOfPointElement(), 1);
            igtl::PointElement::Pointer target;
            points->GetPointElement(0, target);
            float p[3];
            target->GetPosition(p);
            EXPECT_FLOAT_EQ(p[0], 42.0F);
            EXPECT_FLOAT_EQ(p[2], -80.0F);
            EXPECT_STREQ(target->GetName(), "Target");
            got_target = true;
        } else if (type == "IMAGE") {
            auto image = unpack<igtl::ImageMessage>(header, body);
            int size[3];
            image->GetDimensions(size);
            EXPECT_EQ(size[0], 8);
            EXPECT_EQ(size[1], 4);
            float origin[3];
            image->GetOrigin(origin);
            EXPECT_FLOAT_EQ(origin[0], 1.75F);   // centre x = 0.5 * (8 - 1) / 2
            EXPECT_FLOAT_EQ(origin[2], -0.75F);  // centre y = 0.5 * (4 - 1) / 2, S = -y
            const auto* voxels = static_cast<unsigned char*>(image->GetScalarPointer());
            EXPECT_EQ(voxels[9], 250);
            got_frame = true;
        }
    }
    EXPECT_TRUE(got_tip && got_target && got_frame);
    socket->CloseSocket();
    EXPECT_TRUE(waitFor([&] { return slicer.clientCount() == 0; }, 2.0));
}

}  // namespace
}  // namespace needlesteer::link
