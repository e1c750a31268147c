#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

// The one replay clock of the review mode (STYLE.md "Recording and replay"): the video
// frame, the plot cursors and the event list all follow its time. It has no timer of its
// own: a ReplayTicker advances it from wall time in the application, a test advances or
// seeks it directly, so what is shown at an instant is deterministic.
namespace needlesteer::review {

class ReplayClock : public QObject {
    Q_OBJECT

  public:
    explicit ReplayClock(QObject* parent = nullptr);

    // The session's time span; the time is kept inside it.
    void setRange(double start_s, double end_s);
    double start() const { return start_s_; }
    double end() const { return end_s_; }
    double time() const { return t_s_; }
    bool playing() const { return playing_; }
    double speed() const { return speed_; }

  public slots:
    void seek(double t_s);
    void play();  // from the start again when at the end
    void pause();
    void togglePlay();
    void setSpeed(double speed);  // replay seconds per wall second, > 0
    // Moves the time on by `wall_s` x speed while playing; pauses at the end.
    void advance(double wall_s);

  signals:
    void timeChanged(double t_s);
    void playingChanged(bool playing);
    void speedChanged(double speed);

  private:
    double start_s_ = 0.0, end_s_ = 0.0, t_s_ = 0.0;
    double speed_ = 1.0;
    bool playing_ = false;
};

// Advances a ReplayClock by the wall time elapsed, about 30 times a second, while it plays.
class ReplayTicker : public QObject {
    Q_OBJECT

  public:
    explicit ReplayTicker(ReplayClock& clock, int interval_ms = 33, QObject* parent = nullptr);

  private:
    void tick();

    ReplayClock& clock_;
    QTimer timer_;
    QElapsedTimer elapsed_;
};

}  // namespace needlesteer::review
