#include "app/console/screenshot_run.h"

#include <QApplication>
#include <QPixmap>

#include <iostream>

#include "app/console/main_window.h"

namespace needlesteer::console {

namespace {
constexpr int kPollMs = 100;
}

ScreenshotRun::ScreenshotRun(MainWindow& window, QString file, double depth_mm, double timeout_s)
    : window_(window), file_(std::move(file)), depth_mm_(depth_mm), timeout_s_(timeout_s) {
    connect(&timer_, &QTimer::timeout, this, &ScreenshotRun::poll);
    timer_.start(kPollMs);
}

void ScreenshotRun::poll() {
    elapsed_s_ += kPollMs / 1000.0;
    ProcedureController* procedure = window_.procedure();
    const RunPhase phase = procedure->phase();
    if (phase == RunPhase::Editing && procedure->can(RunAction::Plan)) {
        procedure->plan();
    } else if (phase == RunPhase::Planned && !started_) {
        started_ = true;
        procedure->start();
    } else if (phase == RunPhase::Faulted) {
        finish(1, "the insertion faulted before the picture was taken");
        return;
    }
    const auto& latest = procedure->digest().latest();
    const bool deep_enough = latest && latest->insertion_depth_mm >= depth_mm_;
    if (deep_enough || (started_ && phase == RunPhase::Done)) {
        if (!window_.grab().save(file_, "PNG")) {
            finish(1, "cannot write " + file_ + " (expected a writable .png path)");
            return;
        }
        finish(0, "saved " + file_);
    } else if (elapsed_s_ > timeout_s_) {
        finish(1, "the needle did not reach the requested depth in time");
    }
}

void ScreenshotRun::finish(int code, const QString& message) {
    timer_.stop();
    exit_code_ = code;
    (code == 0 ? std::cout : std::cerr)
        << "needlesteer --screenshot: " << message.toStdString() << "\n";
    QApplication::exit(code);
}

}  // namespace needlesteer::console
