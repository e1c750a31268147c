#include "app/console/camera_pipeline.h"

#include <chrono>

#include <QMetaObject>

namespace needlesteer::console {

CameraPipeline::CameraPipeline(const CameraSettings& settings,
                               std::shared_ptr<SimulatedWorldHub> world, QObject* parent)
    : QObject(parent) {
    qRegisterMetaType<ProcessedFrame>("needlesteer::console::ProcessedFrame");
    qRegisterMetaType<vision::CameraCalibration>("needlesteer::vision::CameraCalibration");
    qRegisterMetaType<cv::Mat>("cv::Mat");
    thread_.setObjectName(QStringLiteral("camera"));
    worker_ = new CameraWorker(settings, std::move(world), prior_, reported_depths_);
    in_flight_ = worker_->framesInFlight();
    raw_in_flight_ = worker_->rawFramesInFlight();
    worker_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    connect(worker_, &CameraWorker::opened, this,
            [this](const QString& description, const vision::CameraCalibration& calibration) {
                open_ = true;
                calibration_ = calibration;
                emit opened(description);
            });
    connect(worker_, &CameraWorker::failed, this,
            [this](const QString& what, const QString& todo) { emit failed(what, todo); });
    connect(worker_, &CameraWorker::frameReady, this, &CameraPipeline::onFrame);
    connect(worker_, &CameraWorker::rawFrameReady, this, [this](const cv::Mat& raw) {
        raw_in_flight_->fetch_sub(1, std::memory_order_acq_rel);
        emit rawFrameReady(raw);
    });
    thread_.start();
}

CameraPipeline::~CameraPipeline() {
    thread_.quit();
    thread_.wait();
}

void CameraPipeline::open(const Scenario& scenario) {
    open_ = false;
    calibration_.reset();  // the new phantom's comes with `opened`
    QMetaObject::invokeMethod(
        worker_, [w = worker_, scenario] { w->open(scenario); }, Qt::QueuedConnection);
}

namespace {

double steadyNowS() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

}  // namespace

void CameraPipeline::publishPrior(const TrackingPrior& prior) {
    if (prior.inserting) {
        reported_depths_->record({steadyNowS(), prior.depth_mm, 0.0, 1.0});
    }
    prior_->publish(prior);
}

void CameraPipeline::beginInsertion(const Configuration& entry, double kappa_max_per_mm) {
    // A new insertion starts from depth 0: frames exposed from now on are not the last one's.
    reported_depths_->record({steadyNowS(), 0.0, 0.0, 1.0});
    prior_->publish(TrackingPrior{});
    QMetaObject::invokeMethod(
        worker_,
        [w = worker_, entry, kappa_max_per_mm] { w->beginInsertion(entry, kappa_max_per_mm); },
        Qt::QueuedConnection);
}

void CameraPipeline::endInsertion() {
    prior_->publish(TrackingPrior{});
    QMetaObject::invokeMethod(
        worker_, [w = worker_] { w->endInsertion(); }, Qt::QueuedConnection);
}

void CameraPipeline::useCalibration(const vision::CameraCalibration& calibration) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, calibration] { w->useCalibration(calibration); },
        Qt::QueuedConnection);
}

void CameraPipeline::showChessboard(bool shown) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, shown] { w->showChessboard(shown); }, Qt::QueuedConnection);
}

void CameraPipeline::setRawFramesWanted(bool wanted) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, wanted] { w->setRawFramesWanted(wanted); }, Qt::QueuedConnection);
}

void CameraPipeline::injectFrozenCamera(bool frozen) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, frozen] { w->setFrozen(frozen); }, Qt::QueuedConnection);
}

void CameraPipeline::onFrame(const ProcessedFrame& frame) {
    in_flight_->fetch_sub(1, std::memory_order_acq_rel);
    ++frames_received_;
    processing_ms_ = frame.processing_ms;
    if (window_start_s_ < 0.0) {
        window_start_s_ = frame.capture_t_s;
        window_frames_ = 0;
    }
    ++window_frames_;
    if (frame.capture_t_s - window_start_s_ >= 1.0) {
        fps_ = (window_frames_ - 1) / (frame.capture_t_s - window_start_s_);
        window_start_s_ = frame.capture_t_s;
        window_frames_ = 1;
    }
    emit frameReady(frame);
}

}  // namespace needlesteer::console
