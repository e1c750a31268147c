// MainWindow's 3D Slicer server (docs/slicer.md): with slicer.listen set (or
// --slicer ADDR:PORT), the console serves the model's tip pose, the planned target and the
// rectified camera frame to Slicer's OpenIGTLinkIF module on a second port. The server's own
// thread does the sending; the GUI only hands it the newest of each.
#include <opencv2/imgproc.hpp>

#include "app/console/main_window.h"
#include "hw/link/endpoint.h"

namespace needlesteer::console {

void MainWindow::buildSlicer() {
    const std::string& listen = parts_.config->slicer.listen;
    if (listen.empty()) {
        panel_->setSlicer(tr("off"));
        return;
    }
    std::string error;
    const auto endpoint = link::parseEndpoint(listen, error);
    link::SlicerServerConfig config;
    if (endpoint) {
        config.listen = *endpoint;
        slicer_ = std::make_unique<link::SlicerServer>(config);
        if (!slicer_->start(error)) {
            slicer_.reset();
        }
    }
    if (!slicer_) {
        panel_->setSlicer(tr("not serving"));
        log_->log(LogLevel::Warning,
                  tr("3D Slicer server not started on %1: %2.")
                      .arg(QString::fromStdString(listen), QString::fromStdString(error)));
        return;
    }
    slicer_address_ = QStringLiteral("%1:%2")
                          .arg(QString::fromStdString(config.listen.host))
                          .arg(slicer_->port());
    log_->log(LogLevel::Info, tr("Serving 3D Slicer on %1 (OpenIGTLinkIF: a client connector "
                                 "to this port; see docs/slicer.md).")
                                  .arg(slicer_address_));
    publishSlicerTarget();
    connect(&document_, &widgets::ScenarioDocument::changed, this,
            [this] { publishSlicerTarget(); });
    updateSlicerPanel();
}

void MainWindow::publishSlicerTarget() {
    if (slicer_) {
        const Target& t = document_.scenario().target;
        slicer_->publishTarget(t.position, t.radius_mm);
    }
}

void MainWindow::publishSlicerFrame(const ProcessedFrame& frame) {
    // Frames are large: at most 10 a second (the server would drop the rest anyway).
    if (!slicer_ || frame.rectified.empty() || frame.px_per_mm <= 0.0 ||
        (slicer_frame_clock_.isValid() && slicer_frame_clock_.elapsed() < 100)) {
        return;
    }
    slicer_frame_clock_.start();
    link::PlaneFrame out;
    out.width = frame.rectified.cols;
    out.height = frame.rectified.rows;
    out.channels = frame.rectified.channels() == 1 ? 1 : 3;
    cv::Mat pixels;
    if (out.channels == 3) {
        cv::cvtColor(frame.rectified, pixels, cv::COLOR_BGR2RGB);  // IMAGE RGB order
    } else {
        pixels = frame.rectified.isContinuous() ? frame.rectified : frame.rectified.clone();
    }
    out.pixels.assign(pixels.data, pixels.data + pixels.total() * pixels.elemSize());
    out.mm_per_pixel = 1.0 / frame.px_per_mm;
    // Rectified pixel (i, j) covers plane [i, i + 1) x [j, j + 1) / px_per_mm (as drawn).
    out.first_pixel_mm = Eigen::Vector2d::Constant(0.5 * out.mm_per_pixel);
    slicer_->publishFrame(out);
}

void MainWindow::updateSlicerPanel() {
    if (slicer_) {
        panel_->setSlicer(
            tr("%1, %n client(s)", nullptr, slicer_->clientCount()).arg(slicer_address_));
    }
}

}  // namespace needlesteer::console
