#pragma once

#include <array>

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace needlesteer::console {

// Measures how late the GUI event loop serves a timer (the "event-loop latency"):
// a precise 20 ms timer whose lateness is kept over the last 256 ticks.
class EventLoopProbe : public QObject {
    Q_OBJECT

  public:
    static constexpr int kIntervalMs = 20;
    explicit EventLoopProbe(QObject* parent = nullptr);

    double latencyP99Ms() const;
    double latencyMaxMs() const;
    int samples() const { return filled_; }

  private:
    void onTick();

    QTimer timer_;
    QElapsedTimer clock_;
    qint64 last_ns_ = 0;
    std::array<double, 256> lateness_ms_{};
    int next_ = 0;
    int filled_ = 0;
};

}  // namespace needlesteer::console
