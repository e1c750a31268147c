#include "widgets/calibration/board_page.h"

#include <QCheckBox>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>

#include "core/vision/chessboard.h"
#include "widgets/calibration/calibration_wizard.h"
#include "widgets/calibration/frame_preview.h"

namespace needlesteer::widgets {

BoardPage::BoardPage(CalibrationWizard& wizard) : QWizardPage(&wizard), wizard_(wizard) {
    setTitle(tr("Chessboard in the phantom plane"));
    setSubTitle(
        tr("Fix the chessboard flat in the phantom plane, enter its size and where its "
           "first inner corner (ringed in yellow) lies, and capture at least one view."));

    cols_ = new QSpinBox(this);
    cols_->setRange(3, 64);
    cols_->setObjectName(QStringLiteral("boardCols"));
    rows_ = new QSpinBox(this);
    rows_->setRange(3, 64);
    rows_->setObjectName(QStringLiteral("boardRows"));
    square_ = new QDoubleSpinBox(this);
    square_->setRange(1.0, 100.0);
    square_->setDecimals(2);
    square_->setSuffix(tr(" mm"));
    square_->setObjectName(QStringLiteral("boardSquare"));
    origin_x_ = new QDoubleSpinBox(this);
    origin_y_ = new QDoubleSpinBox(this);
    for (QDoubleSpinBox* o : {origin_x_, origin_y_}) {
        o->setRange(-1000.0, 1000.0);
        o->setDecimals(1);
        o->setSuffix(tr(" mm"));
    }
    auto* corners = new QHBoxLayout;
    corners->addWidget(cols_);
    corners->addWidget(new QLabel(QStringLiteral("×"), this));
    corners->addWidget(rows_);
    corners->addStretch(1);
    auto* origin = new QHBoxLayout;
    origin->addWidget(new QLabel(tr("x"), this));
    origin->addWidget(origin_x_);
    origin->addWidget(new QLabel(tr("y"), this));
    origin->addWidget(origin_y_);
    origin->addStretch(1);
    square_->setMaximumWidth(160);
    auto* form = new QFormLayout;
    form->addRow(tr("Inner corners"), corners);
    form->addRow(tr("Square size"), square_);
    form->addRow(tr("First inner corner at"), origin);

    show_board_ = new QCheckBox(tr("Show the chessboard (simulated camera)"), this);
    show_board_->setObjectName(QStringLiteral("showChessboard"));
    connect(show_board_, &QCheckBox::toggled, this, &BoardPage::setShowChessboard);

    preview_ = new FramePreview(this);
    preview_->setMessage(tr("Waiting for the camera…"));
    views_ = new QListWidget(this);
    views_->setMaximumHeight(90);
    capture_ = new QPushButton(tr("&Capture view"), this);
    capture_->setObjectName(QStringLiteral("captureView"));
    remove_ = new QPushButton(tr("&Remove view"), this);
    connect(capture_, &QPushButton::clicked, this, [this] { captureView(); });
    connect(remove_, &QPushButton::clicked, this, &BoardPage::removeView);
    message_ = new QLabel(this);
    message_->setWordWrap(true);
    message_->setObjectName(QStringLiteral("boardMessage"));

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(capture_);
    buttons->addWidget(remove_);
    buttons->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(show_board_);
    layout->addWidget(preview_, 1);
    layout->addLayout(buttons);
    layout->addWidget(views_);
    layout->addWidget(message_);

    connect(&wizard_, &CalibrationWizard::liveFrame, this, &BoardPage::onLiveFrame);
    connect(&watcher_, &QFutureWatcher<vision::ChessboardDetection>::finished, this,
            &BoardPage::onDetected);
    for (QSpinBox* s : {cols_, rows_}) {
        connect(s, QOverload<int>::of(&QSpinBox::valueChanged), this, [this] {
            // Views detected with another board cannot be combined with this one.
            if (!wizard_.draft().views.empty()) {
                wizard_.draft().views.clear();
                views_->clear();
                message_->setText(tr("The board changed: capture the views again."));
                emit completeChanged();
            }
        });
    }
}

void BoardPage::initializePage() {
    const BoardSetup suggested = wizard_.rig().suggestedBoard();
    cols_->setValue(suggested.spec.cols);
    rows_->setValue(suggested.spec.rows);
    square_->setValue(suggested.spec.square_mm);
    origin_x_->setValue(suggested.origin_mm.x());
    origin_y_->setValue(suggested.origin_mm.y());
    show_board_->setVisible(wizard_.rig().canShowChessboard());
    wizard_.rig().setLiveFramesWanted(true);
}

void BoardPage::cleanupPage() {
    setShowChessboard(false);
}

void BoardPage::setShowChessboard(bool shown) {
    if (!wizard_.rig().canShowChessboard()) {
        return;
    }
    if (show_board_->isChecked() != shown) {
        show_board_->setChecked(shown);  // comes back here through toggled
        return;
    }
    wizard_.rig().showChessboard(shown);
}

void BoardPage::readSpec() {
    CalibrationDraft& d = wizard_.draft();
    d.board.spec.cols = cols_->value();
    d.board.spec.rows = rows_->value();
    d.board.spec.square_mm = square_->value();
    d.board.origin_mm = {origin_x_->value(), origin_y_->value()};
}

void BoardPage::onLiveFrame() {
    // A captured view stays on screen a moment, with its corners, before the live image.
    if (!capturing() && QDateTime::currentMSecsSinceEpoch() >= hold_until_ms_) {
        preview_->setImage(wizard_.latestFrame());
        preview_->setCorners({}, false);
    }
}

bool BoardPage::captureView() {
    if (capturing()) {
        return false;
    }
    readSpec();
    const cv::Mat frame = wizard_.latestFrame().clone();
    if (frame.empty()) {
        message_->setText(tr("No camera frame yet: wait for the image, then capture."));
        return false;
    }
    CalibrationDraft& d = wizard_.draft();
    if (!d.views.empty() && frame.size() != d.image_size) {
        message_->setText(tr("The camera's image size changed (%1×%2, the views so far are %3×%4): "
                             "remove the views and capture again.")
                              .arg(frame.cols)
                              .arg(frame.rows)
                              .arg(d.image_size.width)
                              .arg(d.image_size.height));
        return false;
    }
    capturing_frame_ = frame;
    capture_->setEnabled(false);
    message_->setText(tr("Looking for the chessboard…"));
    const vision::ChessboardSpec spec = d.board.spec;
    watcher_.setFuture(
        QtConcurrent::run([frame, spec] { return vision::detectChessboard(frame, spec); }));
    return true;
}

void BoardPage::onDetected() {
    capture_->setEnabled(true);
    const vision::ChessboardDetection detection = watcher_.result();
    CalibrationDraft& d = wizard_.draft();
    preview_->setImage(capturing_frame_);
    preview_->setCorners(detection.corners, detection.found);
    hold_until_ms_ = QDateTime::currentMSecsSinceEpoch() + 2000;
    if (!detection.found) {
        message_->setText(
            tr("View not captured: %1. Expected a %2×%3 inner-corner board fully in view.")
                .arg(QString::fromStdString(detection.reason))
                .arg(d.board.spec.cols)
                .arg(d.board.spec.rows));
        emit captureFinished(false);
        return;
    }
    d.image_size = capturing_frame_.size();
    d.views.push_back(detection.corners);
    d.last_view = capturing_frame_;
    views_->addItem(
        tr("View %1: %2 corners found").arg(d.views.size()).arg(detection.corners.size()));
    message_->setText(tr("View %1 captured. Add views with the board moved in the plane for a "
                         "better fit, or go on.")
                          .arg(d.views.size()));
    emit completeChanged();
    emit captureFinished(true);
}

void BoardPage::removeView() {
    CalibrationDraft& d = wizard_.draft();
    const int row = views_->currentRow() >= 0 ? views_->currentRow() : views_->count() - 1;
    if (row < 0 || row >= static_cast<int>(d.views.size())) {
        return;
    }
    d.views.erase(d.views.begin() + row);
    delete views_->takeItem(row);
    emit completeChanged();
}

int BoardPage::viewCount() const {
    return static_cast<int>(wizard_.draft().views.size());
}

QString BoardPage::lastMessage() const {
    return message_->text();
}

bool BoardPage::isComplete() const {
    return !wizard_.draft().views.empty() && !capturing();
}

bool BoardPage::validatePage() {
    readSpec();
    setShowChessboard(false);  // the board is taken away before the insertions
    return true;
}

}  // namespace needlesteer::widgets
