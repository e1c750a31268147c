#include "widgets/review/review_window.h"

#include <QDockWidget>
#include <QFileInfo>
#include <QShortcut>
#include <QSplitter>
#include <QStatusBar>
#include <QVBoxLayout>

#include "widgets/review/review_chart.h"
#include "widgets/review/review_event_list.h"
#include "widgets/review/review_frame_view.h"
#include "widgets/review/review_timeline.h"
#include "widgets/review/session_summary_view.h"

namespace needlesteer::review {

namespace {

QImage toImage(const cv::Mat& bgr) {
    if (bgr.empty() || bgr.type() != CV_8UC3) {
        return {};
    }
    return QImage(bgr.data, bgr.cols, bgr.rows, static_cast<int>(bgr.step), QImage::Format_BGR888)
        .copy();
}

}  // namespace

ReviewWindow::ReviewWindow(std::unique_ptr<SessionReplay> replay, ReplayClock& clock,
                           QWidget* parent)
    : QMainWindow(parent), replay_(std::move(replay)), clock_(clock) {
    const SessionInfo& info = replay_->info();
    setWindowTitle(tr("Review %1 - needlesteer")
                       .arg(QFileInfo(QString::fromStdString(info.file.string())).fileName()));
    clock_.setRange(replay_->startTime(), replay_->endTime());

    frame_view_ = new ReviewFrameView;
    timeline_ = new ReviewTimeline(clock_, *replay_);
    const auto& plots = replay_->plots();
    dc_chart_ = new ReviewChart(tr("Duty cycle and spin (Fig. 9)"), tr("DC"), replay_->startTime(),
                                replay_->endTime());
    error_chart_ =
        new ReviewChart(tr("Insertion control errors (Fig. 10)"), tr("error (deg, mm, mm/s)"),
                        replay_->startTime(), replay_->endTime());
    if (plots.size() == 6) {
        dc_chart_->setRightAxis(tr("omega (rad/s)"));
        dc_chart_->setFixedRange(ReviewChart::Axis::Left, -0.05, 1.05);
        dc_chart_->addSeries(plots[0], QColor(40, 110, 200), ReviewChart::Axis::Left, tr("DC"));
        dc_chart_->addSeries(plots[1], QColor(230, 140, 30), ReviewChart::Axis::Right, tr("omega"));
        const QColor colours[] = {QColor(200, 60, 60), QColor(40, 150, 80), QColor(120, 80, 200),
                                  QColor(60, 60, 60)};
        const QString labels[] = {tr("beta (deg)"), tr("x (mm)"), tr("y (mm)"), tr("nu (mm/s)")};
        for (int i = 0; i < 4; ++i) {
            error_chart_->addSeries(plots[static_cast<std::size_t>(2 + i)], colours[i],
                                    ReviewChart::Axis::Left, labels[i]);
        }
    }
    // The arrows of Fig. 9: where the operator (or the tracker) fed the tip back.
    std::vector<double> updates;
    for (const SessionEvent& e : replay_->events()) {
        if (e.kind == EventKind::TipUpdate) {
            updates.push_back(e.t_s);
        }
    }
    dc_chart_->addMarkers(updates);

    events_ = new ReviewEventList(replay_->events());
    summary_ = new SessionSummaryView(info, replay_->summary(), replay_->warnings());

    auto* video = new QWidget;
    auto* video_layout = new QVBoxLayout(video);
    video_layout->setContentsMargins(4, 4, 4, 4);
    video_layout->addWidget(frame_view_, 1);
    video_layout->addWidget(timeline_);
    auto* charts = new QSplitter(Qt::Vertical);
    charts->addWidget(dc_chart_);
    charts->addWidget(error_chart_);
    auto* main = new QSplitter(Qt::Horizontal);
    main->addWidget(video);
    main->addWidget(charts);
    main->setStretchFactor(0, 3);
    main->setStretchFactor(1, 2);
    main->setSizes({700, 480});
    setCentralWidget(main);

    auto* events_dock = new QDockWidget(tr("Events"));
    events_dock->setObjectName(QStringLiteral("events"));
    events_dock->setWidget(events_);
    addDockWidget(Qt::RightDockWidgetArea, events_dock);
    auto* summary_dock = new QDockWidget(tr("Session"));
    summary_dock->setObjectName(QStringLiteral("summary"));
    summary_dock->setWidget(summary_);
    addDockWidget(Qt::RightDockWidgetArea, summary_dock);
    status_ = new QLabel;
    statusBar()->addWidget(status_, 1);
    resize(1400, 860);

    connect(&clock_, &ReplayClock::timeChanged, this, &ReviewWindow::showInstant);
    connect(events_, &ReviewEventList::seekRequested, this, [this](double t) {
        clock_.pause();
        clock_.seek(t);
    });
    auto* space = new QShortcut(QKeySequence(Qt::Key_Space), this);
    connect(space, &QShortcut::activated, &clock_, &ReplayClock::togglePlay);
    auto* left = new QShortcut(QKeySequence(Qt::Key_Left), this);
    connect(left, &QShortcut::activated, this, [this] { timeline_->stepFrame(-1); });
    auto* right = new QShortcut(QKeySequence(Qt::Key_Right), this);
    connect(right, &QShortcut::activated, this, [this] { timeline_->stepFrame(+1); });
    auto* home = new QShortcut(QKeySequence(Qt::Key_Home), this);
    connect(home, &QShortcut::activated, this, [this] { clock_.seek(clock_.start()); });
    auto* end = new QShortcut(QKeySequence(Qt::Key_End), this);
    connect(end, &QShortcut::activated, this, [this] { clock_.seek(clock_.end()); });

    showInstant(clock_.time());
}

ReviewWindow::~ReviewWindow() = default;

void ReviewWindow::showInstant(double t_s) {
    // The frame: decoded only when the instant moved to another one.
    const auto index = replay_->frameIndexAt(t_s);
    if (!index) {
        frame_view_->setFrame({}, std::nullopt, std::nullopt,
                              replay_->info().file.empty() ? QString() : tr("no video recorded"));
    } else if (index != shown_frame_) {
        const FrameEntry& entry = replay_->frames()[*index];
        const QImage picture = toImage(replay_->frameImage(*index));
        frame_view_->setFrame(picture, entry.frame_index, entry.t_s,
                              picture.isNull() ? tr("frame damaged or missing") : QString());
    }
    shown_frame_ = index;
    const auto sample = replay_->sampleAt(t_s);
    frame_view_->setOverlay(replay_->sceneAt(t_s), replay_->plansUpTo(t_s), sample,
                            replay_->info().pixels_per_mm);
    dc_chart_->setCursor(t_s);
    error_chart_->setCursor(t_s);
    events_->setTime(t_s);
    QString status = tr("t = %1 s").arg(t_s, 0, 'f', 3);
    if (sample) {
        status += tr("   %1   DC %2   omega %3 rad/s   depth %4 mm")
                      .arg(QString::fromLatin1(toString(sample->fsm_state)))
                      .arg(sample->dc_reference, 0, 'f', 2)
                      .arg(sample->omega_rad_s, 0, 'f', 2)
                      .arg(sample->insertion_depth_mm, 0, 'f', 1);
    }
    if (!replay_->lastError().empty()) {
        status += "   " + tr("read error: %1").arg(QString::fromStdString(replay_->lastError()));
    }
    status_->setText(status);
}

}  // namespace needlesteer::review
