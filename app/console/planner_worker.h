#pragma once

#include <atomic>
#include <memory>

#include <QElapsedTimer>
#include <QObject>
#include <QThread>

#include "app/console/plan_types.h"

namespace needlesteer::console {

// Runs the planning backend in the planner thread. Its slot is called through a queued
// connection only; it never touches GUI objects.
class PlannerWorker : public QObject {
    Q_OBJECT

  public:
    PlannerWorker(std::unique_ptr<PlanningBackend> backend,
                  const std::atomic<std::uint64_t>* latest);

  public slots:
    void plan(const needlesteer::console::PlanRequest& request);

  signals:
    void planned(const needlesteer::console::PlanOutcome& outcome);

  private:
    std::unique_ptr<PlanningBackend> backend_;
    const std::atomic<std::uint64_t>* latest_;
};

// The GUI side of the planner: owns the worker and its thread ("planner"). The latest
// request wins: a new request raises the running one's cancel flag (it stops at its next
// termination check),
// queued older requests are skipped, and a result for anything but the latest request is
// dropped. Results are delivered on the GUI thread through `planned`.
class PlannerThread : public QObject {
    Q_OBJECT

  public:
    explicit PlannerThread(std::unique_ptr<PlanningBackend> backend, QObject* parent = nullptr);
    ~PlannerThread() override;  // cancels, then waits for the thread (bounded)

    // Returns the id given to the request.
    std::uint64_t request(PlanRequest request);
    // Abandons whatever is running or queued; no result will arrive for it.
    void cancel();
    std::uint64_t latestRequest() const { return latest_.load(); }
    bool busy() const { return busy_; }
    // How long the planner has been busy without answering (ms; 0 when idle). Newer
    // requests do not restart it: a planner that never answers stays visible (the console's
    // planner watchdog, docs/safety.md).
    qint64 busyForMs() const { return busy_ ? busy_since_.elapsed() : 0; }

  signals:
    void planned(const needlesteer::console::PlanOutcome& outcome);
    void busyChanged(bool busy);

  private:
    void onPlanned(const PlanOutcome& outcome);

    QThread thread_;
    PlannerWorker* worker_ = nullptr;
    std::atomic<std::uint64_t> latest_{0};
    std::shared_ptr<std::atomic<bool>> latest_cancel_;
    std::uint64_t next_id_ = 0;
    bool busy_ = false;
    QElapsedTimer busy_since_;
};

}  // namespace needlesteer::console
