#pragma once

#include <atomic>
#include <memory>
#include <vector>

#include <QElapsedTimer>
#include <QMetaType>
#include <QObject>
#include <QThread>

#include "core/procedure/plan_request.h"

namespace needlesteer::console {

// A planning request as it travels to the planner thread: the request and the flag that
// cancels it (raised when a newer request supersedes it, or on shutdown).
struct PlanJob {
    PlanRequest request;
    std::shared_ptr<std::atomic<bool>> cancel;
};

// Runs the planning backend in the planner thread. Its slot is called through a queued
// connection only; it never touches GUI objects.
class PlannerWorker : public QObject {
    Q_OBJECT

  public:
    PlannerWorker(std::unique_ptr<PlanningBackend> backend,
                  const std::atomic<std::uint64_t>* latest);

  public slots:
    void plan(const needlesteer::console::PlanJob& job);

  signals:
    void planned(const needlesteer::PlanOutcome& outcome);

  private:
    std::unique_ptr<PlanningBackend> backend_;
    const std::atomic<std::uint64_t>* latest_;
};

// The console's planner port (core/procedure/plan_request.h): the planning backend on its own
// thread ("planner"), so that the GUI never waits on the planner. The latest request wins: a
// new request raises the running one's cancel flag (it stops at its next termination check),
// queued older requests are skipped, and an answer to anything but the latest request is
// dropped. Answers wait, on the GUI thread, for the procedure's next step (takeAnswers);
// `answered` says one is there.
class PlannerThread : public QObject, public PlannerPort {
    Q_OBJECT

  public:
    explicit PlannerThread(std::unique_ptr<PlanningBackend> backend, QObject* parent = nullptr);
    // Cancels, then waits for the thread at most 5 s; a planner that ignores its termination
    // condition is left behind (and reported), never killed mid-write.
    ~PlannerThread() override;

    void request(const PlanRequest& request) override;
    void cancel() override;
    void takeAnswers(double t_s, std::vector<PlanOutcome>& out) override;

    std::uint64_t latestRequest() const { return latest_.load(); }
    bool busy() const { return busy_; }

  signals:
    void answered();
    void busyChanged(bool busy);

  private:
    void onPlanned(const PlanOutcome& outcome);

    QThread* thread_;  // owned; leaked on purpose if it never stops (see the destructor)
    PlannerWorker* worker_ = nullptr;
    std::atomic<std::uint64_t> latest_{0};
    std::shared_ptr<std::atomic<bool>> latest_cancel_;
    bool busy_ = false;
    std::vector<PlanOutcome> answers_;
};

}  // namespace needlesteer::console

Q_DECLARE_METATYPE(needlesteer::console::PlanJob)
Q_DECLARE_METATYPE(needlesteer::PlanOutcome)
