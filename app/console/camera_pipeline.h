#pragma once

#include <atomic>
#include <memory>

#include <QObject>
#include <QThread>

#include "app/console/camera_worker.h"

namespace needlesteer::console {

// The GUI thread's handle on the camera thread: it starts the QThread that the CameraWorker
// lives in, queues commands to it and passes its signals on. Every call returns at once;
// none waits on the camera (a camera's grab() blocks its own thread only). The destructor
// stops the thread (it waits for the frame being grabbed, at most one frame period).
class CameraPipeline : public QObject {
    Q_OBJECT

  public:
    CameraPipeline(const CameraSettings& settings, std::shared_ptr<SimulatedWorldHub> world,
                   QObject* parent = nullptr);
    ~CameraPipeline() override;

    void open(const Scenario& scenario);
    void beginInsertion(const Configuration& entry, double kappa_max_per_mm);
    void endInsertion();
    void useCalibration(const vision::CameraCalibration& calibration);
    void showChessboard(bool shown);
    void setRawFramesWanted(bool wanted);
    void injectFrozenCamera(bool frozen);  // fault injection (tests)
    // The insertion model's prediction, read by the tracker at its next frame (lock-free).
    // The depth also goes into the history of reported depths by arrival time, the prior at a
    // frame's capture for rigs without a simulated feed.
    void publishPrior(const TrackingPrior& prior);

    bool isOpen() const { return open_; }
    const std::optional<vision::CameraCalibration>& calibration() const { return calibration_; }
    // Frames received, and the camera's measured rate over the last second.
    std::uint64_t framesReceived() const { return frames_received_; }
    double measuredFps() const { return fps_; }
    double lastProcessingMs() const { return processing_ms_; }

  signals:
    void opened(const QString& description);
    void failed(const QString& what, const QString& todo);
    void frameReady(const needlesteer::console::ProcessedFrame& frame);
    void rawFrameReady(const cv::Mat& raw);

  private:
    void onFrame(const ProcessedFrame& frame);

    QThread thread_;
    CameraWorker* worker_ = nullptr;  // lives in thread_, deleted when it finishes
    std::shared_ptr<LatestValue<TrackingPrior>> prior_ =
        std::make_shared<LatestValue<TrackingPrior>>();
    // Written by the GUI thread only (publishPrior, beginInsertion), read by the camera thread.
    std::shared_ptr<TelemetryHistory> reported_depths_ = std::make_shared<TelemetryHistory>(2048);
    std::shared_ptr<std::atomic<int>> in_flight_;
    std::shared_ptr<std::atomic<int>> raw_in_flight_;
    bool open_ = false;
    std::optional<vision::CameraCalibration> calibration_;
    std::uint64_t frames_received_ = 0;
    double fps_ = 0.0;
    double processing_ms_ = 0.0;
    double window_start_s_ = -1.0;
    int window_frames_ = 0;
};

}  // namespace needlesteer::console
