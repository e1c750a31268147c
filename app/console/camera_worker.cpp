#include "app/console/camera_worker.h"

#include <chrono>
#include <cmath>
#include <exception>

#include "core/vision/calibration_file.h"
#include "core/vision/plane_rectification.h"
#include "core/vision/tip_tracker.h"
#include "hw/camera/camera_factory.h"
#include "hw/camera/phantom_scene.h"
#include "hw/camera/simulated_calibration.h"
#include "hw/camera/simulated_camera.h"

namespace needlesteer::console {

namespace {

// Frames handed to the GUI and not yet taken: beyond this the GUI is behind; skip.
constexpr int kMaxFramesInFlight = 2;

std::string cameraSpec(const CameraSettings& s) {
    switch (s.source) {
        case CameraSource::Simulated:
            return "sim";
        case CameraSource::Device:
            return s.device;
        case CameraSource::VideoFile:
            return s.video_file;
    }
    return "sim";
}

}  // namespace

CameraWorker::CameraWorker(CameraSettings settings, std::shared_ptr<SimulatedWorldHub> world,
                           std::shared_ptr<LatestValue<TrackingPrior>> prior,
                           std::shared_ptr<const TelemetryHistory> reported_depths)
    : settings_(std::move(settings)),
      world_(std::move(world)),
      prior_(std::move(prior)),
      reported_depths_(std::move(reported_depths)),
      timer_(this) {
    timer_.setSingleShot(true);
    connect(&timer_, &QTimer::timeout, this, &CameraWorker::grabNext);
}

CameraWorker::~CameraWorker() = default;

void CameraWorker::open(const Scenario& scenario) {
    close();
    QString what, todo;
    if (!openSource(scenario, what, todo)) {
        close();
        emit failed(what, todo);
        return;
    }
    failed_reported_ = false;
    emit opened(QString::fromStdString(source_->id()), *calibration_);
    timer_.start(0);
}

bool CameraWorker::openSource(const Scenario& scenario, QString& what, QString& todo) {
    const std::string spec = cameraSpec(settings_);
    camera::CameraOpenOptions options;
    options.image_size = {settings_.width, settings_.height};
    options.fps = settings_.fps;
    options.device_latency_ms = settings_.latency_ms;
    try {
        if (settings_.source == CameraSource::Simulated) {
            const std::uint64_t seed = scenario.simulation ? scenario.simulation->seed : 1;
            options.simulated = camera::simulatedCameraFor(scenario, seed, settings_.fps);
            options.simulated.real_time = true;  // a webcam: one frame per period
            if (settings_.simulated) {
                options.simulated.webcam = *settings_.simulated;  // the rig's own camera
            }
            options.simulated_scene =
                camera::phantomSceneFor(scenario, options.simulated.webcam, seed);
            // The board the calibration wizard asks the simulated camera to show.
            options.simulated_scene.chessboard = camera::boardFor(scenario.workspace);
        }
        source_ = camera::openCamera(spec, options);
    } catch (const std::exception& e) {
        what = tr("The camera could not be opened: %1.").arg(QString::fromStdString(e.what()));
        todo =
            tr("Check camera.source and its device or file in the rig configuration "
               "(Settings > Rig configuration).");
        return false;
    }
    simulated_ = dynamic_cast<camera::SimulatedCamera*>(source_.get());
    if (simulated_ != nullptr) {
        // Each exposure films the needle of its instant, not of the frame's delivery.
        simulated_->setExposureHook([this] { feedSimulatedNeedle(); });
    }

    try {
        if (!settings_.calibration_file.empty()) {
            calibration_ = vision::loadCalibration(settings_.calibration_file);
        } else if (simulated_ != nullptr) {
            // The simulated camera calibrates itself as an operator would: a chessboard in
            // the plane, detected and fitted (hw/camera/simulated_calibration.h).
            camera::SimulatedCalibrationRequest request;
            request.board = camera::boardFor(scenario.workspace);
            request.rectified_size_mm =
                camera::rectifiedAreaFor(scenario.workspace, CameraWorker::kViewMarginMm);
            calibration_ =
                camera::calibrateSimulatedCamera(*simulated_, options.simulated_scene, request);
        } else {
            what = tr("The camera %1 has no calibration, so its image cannot be shown in plane "
                      "millimetres.")
                       .arg(QString::fromStdString(spec));
            todo =
                tr("Run Tools > Calibrate camera, or set camera.calibration_file in the rig "
                   "configuration.");
            return false;
        }
        const std::string mismatch = vision::imageSizeMismatch(*calibration_, source_->imageSize());
        if (!mismatch.empty()) {
            what = tr("The calibration does not fit the camera: %1.")
                       .arg(QString::fromStdString(mismatch));
            todo = tr("Calibrate this camera again (Tools > Calibrate camera).");
            return false;
        }
        rectifier_ = std::make_unique<vision::Rectifier>(calibration_->rectification());
    } catch (const std::exception& e) {
        what =
            tr("The camera calibration cannot be used: %1.").arg(QString::fromStdString(e.what()));
        todo =
            tr("Calibrate the camera (Tools > Calibrate camera) or fix camera.calibration_file.");
        return false;
    }
    return true;
}

void CameraWorker::close() {
    timer_.stop();
    tracker_.reset();
    rectifier_.reset();
    simulated_ = nullptr;
    source_.reset();
    calibration_.reset();
    empty_phantom_.release();
    feed_.reset();
    needle_.clear();
}

void CameraWorker::useCalibration(const vision::CameraCalibration& calibration) {
    if (!source_) {
        return;
    }
    const std::string mismatch = vision::imageSizeMismatch(calibration, source_->imageSize());
    if (!mismatch.empty()) {
        emit failed(tr("The new calibration does not fit the camera: %1.")
                        .arg(QString::fromStdString(mismatch)),
                    tr("Calibrate with this camera's frames."));
        return;
    }
    calibration_ = calibration;
    rectifier_ = std::make_unique<vision::Rectifier>(calibration.rectification());
    empty_phantom_.release();
    if (tracker_ && insertion_entry_) {
        tracker_ = std::make_unique<vision::TipTracker>(vision::TipTrackerConfig{},
                                                        calibration.px_per_mm, *insertion_entry_);
    }
    emit opened(QString::fromStdString(source_->id()), calibration);
}

void CameraWorker::beginInsertion(const Configuration& entry, double kappa_max_per_mm) {
    insertion_entry_ = entry;
    kappa_max_per_mm_ = kappa_max_per_mm;
    last_report_ = ControllerReport{};
    if (calibration_) {
        tracker_ = std::make_unique<vision::TipTracker>(vision::TipTrackerConfig{},
                                                        calibration_->px_per_mm, entry);
        // The last frame before the insertion shows the empty phantom: the reference.
        if (!empty_phantom_.empty()) {
            tracker_->addReferenceFrame(empty_phantom_);
        }
    }
    depth_at_last_frame_ = 0.0;
    last_prior_ = TrackingPrior{};
}

void CameraWorker::endInsertion() {
    insertion_entry_.reset();
    tracker_.reset();
}

void CameraWorker::showChessboard(bool shown) {
    if (simulated_ != nullptr) {
        simulated_->showChessboard(shown);
    }
}

void CameraWorker::setRawFramesWanted(bool wanted) {
    raw_wanted_ = wanted;
}

// The simulated rig publishes the needle's polyline point by point; a new insertion comes
// with a new feed, whose needle starts empty.
void CameraWorker::feedSimulatedNeedle() {
    if (simulated_ == nullptr || !world_) {
        return;
    }
    std::shared_ptr<SimulatedWorldFeed> current = world_->current();
    if (current != feed_) {
        feed_ = std::move(current);
        report_seen_ = 0;
        last_report_ = ControllerReport{};
        needle_.clear();
        simulated_->setNeedle(needle_);
        if (feed_ && feed_->camera_latency_ms && !settings_.simulated) {
            simulated_->setLatencyMs(*feed_->camera_latency_ms);  // this insertion's draw
        }
    }
    if (feed_ && feed_->drainNeedle(needle_)) {
        simulated_->setNeedle(needle_);
    }
}

void CameraWorker::grabNext() {
    if (!source_) {
        return;
    }
    feedSimulatedNeedle();
    const camera::GrabResult grab = source_->grab();
    if (!grab.ok()) {
        if (!failed_reported_) {
            failed_reported_ = true;
            emit failed(grab.status == camera::GrabStatus::EndOfStream
                            ? tr("The camera recording has ended.")
                            : tr("The camera stopped delivering frames: %1.")
                                  .arg(QString::fromStdString(grab.message)),
                        tr("The insertion continues on the model only; check the camera and "
                           "reopen it (Settings > Rig configuration)."));
        }
        if (grab.status == camera::GrabStatus::Failed) {
            timer_.start(500);  // try again, without spinning
        }
        return;
    }
    if (!frozen_) {
        process(grab.frame);
    }
    // A live device or the simulated camera blocks in grab() until its next frame; a
    // recording is paced here at its frame rate.
    const bool paced_by_source = simulated_ != nullptr || settings_.source == CameraSource::Device;
    timer_.start(paced_by_source ? 0 : static_cast<int>(1000.0 / source_->framesPerSecond()));
}

void CameraWorker::priorAtCapture(double steady_s) {
    // On the simulated rig the control loop reports its depth and duty cycle directly;
    // elsewhere the GUI's telemetry is the prior.
    if (feed_) {
        if (auto report = feed_->controller.readIfNew(report_seen_)) {
            last_report_ = *report;
        }
        if (last_report_.inserting) {
            last_prior_.depth_mm = last_report_.depth_mm;
            last_prior_.curvature_per_mm =
                kappa_max_per_mm_ * (1.0 - last_report_.dc_reference) * last_report_.direction;
        }
    }
    if (!std::isfinite(steady_s)) {
        return;  // a recording: no capture instant on the robot's clock
    }
    // The frame was exposed its latency ago: the depth (and, on the simulated rig, the duty
    // cycle, (2)) the robot had then.
    if (feed_) {
        if (const auto then = feed_->history.at(steady_s)) {
            last_prior_.depth_mm = then->depth_mm;
            last_prior_.curvature_per_mm =
                kappa_max_per_mm_ * (1.0 - then->duty_cycle) * then->direction;
        }
    } else if (reported_depths_) {
        if (const auto then = reported_depths_->at(steady_s)) {
            last_prior_.depth_mm = then->depth_mm;
        }
    }
}

void CameraWorker::process(const vision::CameraFrame& frame) {
    if (raw_wanted_ && raw_in_flight_->load(std::memory_order_acquire) < 1) {
        raw_in_flight_->fetch_add(1, std::memory_order_acq_rel);
        emit rawFrameReady(frame.image.clone());  // the wizard shows the latest; a slow GUI skips
    }
    if (!rectifier_) {
        return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    ProcessedFrame out;
    rectifier_->rectify(frame.image, out.rectified);  // a fresh Mat per frame: handed over whole
    out.px_per_mm = calibration_->px_per_mm;
    out.capture_t_s = frame.t_s;
    out.index = frame.index;

    if (auto fresh = prior_->readIfNew(prior_seen_)) {
        last_prior_ = *fresh;
    }
    if (last_prior_.inserting) {
        priorAtCapture(frame.steady_s);
    }
    if (!last_prior_.inserting) {
        empty_phantom_ = out.rectified;  // shared, never written again
    }
    if (tracker_ && last_prior_.inserting) {
        vision::InsertionPrior prior;
        prior.depth_increment_mm = last_prior_.depth_mm - depth_at_last_frame_;
        prior.curvature_per_mm = last_prior_.curvature_per_mm;
        depth_at_last_frame_ = last_prior_.depth_mm;
        out.depth_mm = last_prior_.depth_mm;
        const vision::TipEstimate estimate = tracker_->update(out.rectified, prior);
        const cv::Rect& region = estimate.region;
        if (region != cv::Rect(cv::Point(0, 0), out.rectified.size())) {
            // Rectified pixel (c, r) covers plane [c, c + 1) / px_per_mm (docs/vision.md).
            const double mm = 1.0 / out.px_per_mm;
            out.tracker_region_mm = Eigen::AlignedBox2d(
                Eigen::Vector2d(region.x, region.y) * mm,
                Eigen::Vector2d(region.x + region.width, region.y + region.height) * mm);
        }
        out.tracked = true;
        out.tip_found = estimate.found;
        out.tip = estimate.tip;
        out.confidence = estimate.confidence;
        out.track_state = QString::fromLatin1(vision::toString(estimate.state));
        out.reason = QString::fromStdString(estimate.reason);
    }
    out.processing_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

    // A slow GUI skips frames; a tracked tip is never skipped, the image may be.
    if (in_flight_->load(std::memory_order_acquire) >= kMaxFramesInFlight && !out.tip_found) {
        return;
    }
    in_flight_->fetch_add(1, std::memory_order_acq_rel);
    emit frameReady(out);
}

}  // namespace needlesteer::console
