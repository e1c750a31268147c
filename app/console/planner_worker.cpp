#include "app/console/planner_worker.h"

#include <QElapsedTimer>

namespace needlesteer::console {

namespace {

void registerPlanTypes() {
    qRegisterMetaType<PlanRequest>("needlesteer::console::PlanRequest");
    qRegisterMetaType<PlanOutcome>("needlesteer::console::PlanOutcome");
}

}  // namespace

PlannerWorker::PlannerWorker(std::unique_ptr<PlanningBackend> backend,
                             const std::atomic<std::uint64_t>* latest)
    : backend_(std::move(backend)), latest_(latest) {}

void PlannerWorker::plan(const PlanRequest& request) {
    if (request.id != latest_->load()) {
        return;  // superseded while queued
    }
    const std::uint64_t id = request.id;
    static const std::atomic<bool> kNeverCancelled{false};
    const std::atomic<bool>& cancel = request.cancel ? *request.cancel : kNeverCancelled;
    QElapsedTimer timer;
    timer.start();
    PlanOutcome outcome;
    try {
        outcome = backend_->plan(request, cancel);
    } catch (const std::exception& e) {
        outcome = PlanOutcome{};
        outcome.reason = std::string("planner error: ") + e.what();
    }
    outcome.request_id = id;
    outcome.kind = request.kind;
    if (outcome.planning_time_ms <= 0.0) {
        outcome.planning_time_ms = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
    }
    emit planned(outcome);
}

PlannerThread::PlannerThread(std::unique_ptr<PlanningBackend> backend, QObject* parent)
    : QObject(parent) {
    registerPlanTypes();
    worker_ = new PlannerWorker(std::move(backend), &latest_);
    worker_->moveToThread(&thread_);
    thread_.setObjectName(QStringLiteral("planner"));
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    connect(worker_, &PlannerWorker::planned, this, &PlannerThread::onPlanned,
            Qt::QueuedConnection);
    thread_.start();
}

PlannerThread::~PlannerThread() {
    cancel();
    thread_.quit();
    if (!thread_.wait(5000)) {
        // A planner that ignores its termination condition: do not hang the console's exit.
        qWarning("planner thread did not stop within 5 s; terminating it");
        thread_.terminate();
        thread_.wait(1000);
    }
}

std::uint64_t PlannerThread::request(PlanRequest request) {
    request.id = ++next_id_;
    if (latest_cancel_) {
        latest_cancel_->store(true);  // the running request stops at its next check
    }
    latest_cancel_ = std::make_shared<std::atomic<bool>>(false);
    request.cancel = latest_cancel_;
    latest_.store(request.id);
    QMetaObject::invokeMethod(worker_, "plan", Qt::QueuedConnection,
                              Q_ARG(needlesteer::console::PlanRequest, request));
    if (!busy_) {
        busy_ = true;
        busy_since_.start();
        emit busyChanged(true);
    }
    return request.id;
}

void PlannerThread::cancel() {
    if (latest_cancel_) {
        latest_cancel_->store(true);
        latest_cancel_.reset();
    }
    latest_.store(++next_id_);  // an id no request carries
    if (busy_) {
        busy_ = false;
        emit busyChanged(false);
    }
}

void PlannerThread::onPlanned(const PlanOutcome& outcome) {
    if (outcome.request_id != latest_.load()) {
        return;  // a stale answer: a newer request is on its way
    }
    busy_ = false;
    emit busyChanged(false);
    emit planned(outcome);
}

}  // namespace needlesteer::console
