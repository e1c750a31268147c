#include "app/console/planner_worker.h"

#include <QElapsedTimer>

namespace needlesteer::console {

namespace {

void registerPlanTypes() {
    qRegisterMetaType<PlanJob>("needlesteer::console::PlanJob");
    qRegisterMetaType<PlanOutcome>("needlesteer::PlanOutcome");
}

}  // namespace

PlannerWorker::PlannerWorker(std::unique_ptr<PlanningBackend> backend,
                             const std::atomic<std::uint64_t>* latest)
    : backend_(std::move(backend)), latest_(latest) {}

void PlannerWorker::plan(const PlanJob& job) {
    if (job.request.id != latest_->load()) {
        return;  // superseded while queued
    }
    static const std::atomic<bool> kNeverCancelled{false};
    const std::atomic<bool>& cancel = job.cancel ? *job.cancel : kNeverCancelled;
    QElapsedTimer timer;
    timer.start();
    PlanOutcome outcome;
    try {
        outcome = backend_->plan(job.request, cancel);
    } catch (const std::exception& e) {
        outcome = PlanOutcome{};
        outcome.reason = std::string("planner error: ") + e.what();
    }
    outcome.request_id = job.request.id;
    outcome.kind = job.request.kind;
    outcome.request_depth_mm = job.request.depth_mm;
    if (outcome.planning_time_ms <= 0.0) {
        outcome.planning_time_ms = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
    }
    emit planned(outcome);
}

PlannerThread::PlannerThread(std::unique_ptr<PlanningBackend> backend, QObject* parent)
    : QObject(parent), thread_(new QThread) {
    registerPlanTypes();
    worker_ = new PlannerWorker(std::move(backend), &latest_);
    worker_->moveToThread(thread_);
    thread_->setObjectName(QStringLiteral("planner"));
    connect(thread_, &QThread::finished, worker_, &QObject::deleteLater);
    connect(worker_, &PlannerWorker::planned, this, &PlannerThread::onPlanned,
            Qt::QueuedConnection);
    thread_->start();
}

PlannerThread::~PlannerThread() {
    cancel();
    thread_->quit();
    if (!thread_->wait(5000)) {
        // A planner that ignores its termination condition: do not hang the console's exit,
        // and do not kill the thread where it stands (it may hold a lock of the allocator).
        // It ends with the process.
        qWarning("planner thread did not stop within 5 s after being cancelled; leaving it");
        disconnect(worker_, nullptr, this, nullptr);
        return;
    }
    delete thread_;
}

void PlannerThread::request(const PlanRequest& request) {
    if (latest_cancel_) {
        latest_cancel_->store(true);  // the running request stops at its next check
    }
    latest_cancel_ = std::make_shared<std::atomic<bool>>(false);
    latest_.store(request.id);
    PlanJob job{request, latest_cancel_};
    QMetaObject::invokeMethod(worker_, "plan", Qt::QueuedConnection,
                              Q_ARG(needlesteer::console::PlanJob, job));
    if (!busy_) {
        busy_ = true;
        emit busyChanged(true);
    }
}

void PlannerThread::cancel() {
    if (latest_cancel_) {
        latest_cancel_->store(true);
        latest_cancel_.reset();
    }
    latest_.store(0);  // no request carries id 0: whatever is answered now is dropped
    answers_.clear();
    if (busy_) {
        busy_ = false;
        emit busyChanged(false);
    }
}

void PlannerThread::takeAnswers(double, std::vector<PlanOutcome>& out) {
    for (PlanOutcome& a : answers_) {
        out.push_back(std::move(a));
    }
    answers_.clear();
}

void PlannerThread::onPlanned(const PlanOutcome& outcome) {
    if (outcome.request_id != latest_.load()) {
        return;  // a stale answer: a newer request is on its way
    }
    busy_ = false;
    emit busyChanged(false);
    answers_.push_back(outcome);
    emit answered();
}

}  // namespace needlesteer::console
