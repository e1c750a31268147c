#include "widgets/review/review_timeline.h"

#include <QHBoxLayout>
#include <QSignalBlocker>

#include <cmath>

namespace needlesteer::review {

namespace {
constexpr double kSliderStepsPerSecond = 1000.0;  // the slider moves in milliseconds
}

ReviewTimeline::ReviewTimeline(ReplayClock& clock, const SessionReplay& replay, QWidget* parent)
    : QWidget(parent),
      clock_(clock),
      replay_(replay),
      play_(new QPushButton(tr("Play"))),
      back_(new QPushButton(tr("< Frame"))),
      forward_(new QPushButton(tr("Frame >"))),
      slider_(new QSlider(Qt::Horizontal)),
      speed_(new QComboBox),
      time_(new QLabel) {
    play_->setToolTip(tr("Play or pause the replay (Space)"));
    back_->setToolTip(tr("Step one frame back (Left)"));
    forward_->setToolTip(tr("Step one frame forward (Right)"));
    for (const double s : {0.1, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0}) {
        speed_->addItem(QStringLiteral("%1x").arg(s), s);
    }
    speed_->setCurrentIndex(speed_->findData(1.0));
    speed_->setToolTip(tr("Replay speed"));
    slider_->setRange(
        0, static_cast<int>(std::ceil((clock.end() - clock.start()) * kSliderStepsPerSecond)));
    time_->setMinimumWidth(150);

    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(play_);
    layout->addWidget(back_);
    layout->addWidget(forward_);
    layout->addWidget(slider_, 1);
    layout->addWidget(time_);
    layout->addWidget(speed_);

    connect(play_, &QPushButton::clicked, &clock_, &ReplayClock::togglePlay);
    connect(back_, &QPushButton::clicked, this, [this] { stepFrame(-1); });
    connect(forward_, &QPushButton::clicked, this, [this] { stepFrame(+1); });
    connect(slider_, &QSlider::valueChanged, this,
            [this](int value) { clock_.seek(clock_.start() + value / kSliderStepsPerSecond); });
    connect(speed_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
            [this](int index) { clock_.setSpeed(speed_->itemData(index).toDouble()); });
    connect(&clock_, &ReplayClock::timeChanged, this, &ReviewTimeline::showTime);
    connect(&clock_, &ReplayClock::playingChanged, this,
            [this](bool playing) { play_->setText(playing ? tr("Pause") : tr("Play")); });
    showTime(clock_.time());
}

void ReviewTimeline::stepFrame(int direction) {
    clock_.pause();
    const double t = clock_.time();
    const auto next = direction > 0 ? replay_.nextFrameTime(t) : replay_.previousFrameTime(t);
    if (next) {
        clock_.seek(*next);
    }
}

void ReviewTimeline::showTime(double t_s) {
    const QSignalBlocker block(slider_);  // showing the time must not seek again
    slider_->setValue(
        static_cast<int>(std::lround((t_s - clock_.start()) * kSliderStepsPerSecond)));
    time_->setText(QStringLiteral("%1 / %2 s").arg(t_s, 0, 'f', 3).arg(clock_.end(), 0, 'f', 3));
}

}  // namespace needlesteer::review
