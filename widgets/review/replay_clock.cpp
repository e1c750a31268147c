#include "widgets/review/replay_clock.h"

#include <algorithm>

namespace needlesteer::review {

ReplayClock::ReplayClock(QObject* parent) : QObject(parent) {}

void ReplayClock::setRange(double start_s, double end_s) {
    start_s_ = start_s;
    end_s_ = std::max(start_s, end_s);
    seek(t_s_);
}

void ReplayClock::seek(double t_s) {
    t_s_ = std::clamp(t_s, start_s_, end_s_);
    // Emitted also when the time did not change: a seek always refreshes the views.
    emit timeChanged(t_s_);
}

void ReplayClock::play() {
    if (t_s_ >= end_s_) {
        seek(start_s_);
    }
    if (!playing_) {
        playing_ = true;
        emit playingChanged(true);
    }
}

void ReplayClock::pause() {
    if (playing_) {
        playing_ = false;
        emit playingChanged(false);
    }
}

void ReplayClock::togglePlay() {
    if (playing_) {
        pause();
    } else {
        play();
    }
}

void ReplayClock::setSpeed(double speed) {
    if (speed > 0.0 && speed != speed_) {
        speed_ = speed;
        emit speedChanged(speed_);
    }
}

void ReplayClock::advance(double wall_s) {
    if (!playing_ || wall_s <= 0.0) {
        return;
    }
    const double next = t_s_ + wall_s * speed_;
    seek(next);
    if (next >= end_s_) {
        pause();
    }
}

ReplayTicker::ReplayTicker(ReplayClock& clock, int interval_ms, QObject* parent)
    : QObject(parent), clock_(clock) {
    timer_.setInterval(interval_ms);
    connect(&timer_, &QTimer::timeout, this, &ReplayTicker::tick);
    connect(&clock_, &ReplayClock::playingChanged, this, [this](bool playing) {
        if (playing) {
            elapsed_.start();
            timer_.start();
        } else {
            timer_.stop();
        }
    });
}

void ReplayTicker::tick() {
    const double wall_s = static_cast<double>(elapsed_.nsecsElapsed()) * 1e-9;
    elapsed_.restart();
    clock_.advance(wall_s);
}

}  // namespace needlesteer::review
