#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "widgets/calibration/calibration_diagnostics.h"
#include "widgets/calibration/calibration_rig.h"
#include "widgets/calibration/calibration_wizard.h"
#include "widgets/calibration/rectification_page.h"

// The wizard's lens page on corners of a known barrel-distorted webcam (k1 = -0.30): with
// the board moved over the whole image the lens is fitted and the coverage bars are full;
// with the board only along the middle of the image the fit is refused, and the page says
// why and what to do.
namespace needlesteer::widgets {
namespace {

class NoRig : public CalibrationRig {
  public:
    QString cameraId() const override { return QStringLiteral("test"); }
    BoardSetup suggestedBoard() const override { return {}; }
    Eigen::Vector2d rectifiedAreaMm() const override { return {0.0, 0.0}; }  // whole image
    void setLiveFramesWanted(bool) override {}
    bool canShowChessboard() const override { return false; }
    void showChessboard(bool) override {}
    QString pureInsertionsUnavailable() const override { return QStringLiteral("no rig"); }
    void runPureInsertions(int, double, const vision::CameraCalibration&,
                           TrajectoriesDone done) override {
        done({}, QStringLiteral("no rig"));
    }
    void runRolledPureInsertions(const std::vector<double>&, double,
                                 const vision::CameraCalibration&, TrajectoriesDone done) override {
        done({}, QStringLiteral("no rig"));
    }
};

// The paper's webcam (1403 px focal length) looking straight at the plane from 380 mm,
// centred on plane (170, 95) mm, with k1 = -0.30.
std::vector<cv::Point2f> film(const vision::ChessboardSpec& spec, const Eigen::Vector2d& origin,
                              std::mt19937& rng) {
    std::normal_distribution<double> noise(0.0, 0.05);
    std::vector<cv::Point2f> corners;
    for (int k = 0; k < spec.cornerCount(); ++k) {
        const Eigen::Vector2d p = origin + spec.cornerInBoard(k);
        const Eigen::Vector2d n = (p - Eigen::Vector2d(170.0, 95.0)) / 380.0;
        const double r2 = n.squaredNorm();
        const Eigen::Vector2d d = n * (1.0 - 0.30 * r2);
        corners.emplace_back(static_cast<float>(1403.0 * d.x() + 639.5 + noise(rng)),
                             static_cast<float>(1403.0 * d.y() + 359.5 + noise(rng)));
    }
    return corners;
}

TEST(RectificationPage, ShowsTheFittedLensAndRefusesWhatTheViewsDoNotSupport) {
    NoRig rig;
    CalibrationWizard wizard(rig, QStringLiteral("/tmp/unused.json"));
    CalibrationDraft& d = wizard.draft();
    d.board.spec = {11, 7, 15.0};
    d.image_size = {1280, 720};
    std::mt19937 rng(5);
    // Only along the middle of the image.
    for (int i = 0; i < 3; ++i) {
        d.views.push_back(film(d.board.spec, {5.0 + 95.0 * i, 53.0}, rng));
    }
    d.board.origin_mm = {5.0, 53.0};
    wizard.rectificationPage()->initializePage();
    EXPECT_FALSE(wizard.rectificationPage()->isComplete());
    const QString refused = wizard.rectificationPage()->resultText();
    EXPECT_NE(refused.indexOf(QStringLiteral("Refused (fit not supported by the views)")), -1)
        << refused.toStdString();
    EXPECT_NE(refused.indexOf(QStringLiteral("add views with the board there")), -1);
    EXPECT_LT(wizard.rectificationPage()->diagnostics()->barValue(1), 50);  // Y: the middle only

    // The board moved over the whole image.
    d.views.clear();
    for (int j = 0; j < 3; ++j) {
        for (int i = 0; i < 3; ++i) {
            d.views.push_back(film(d.board.spec, {5.0 + 95.0 * i, 8.0 + 45.0 * j}, rng));
        }
    }
    d.board.origin_mm = {5.0, 8.0};
    wizard.rectificationPage()->initializePage();
    ASSERT_TRUE(wizard.rectificationPage()->isComplete())
        << wizard.rectificationPage()->resultText().toStdString();
    EXPECT_EQ(d.fit.lens, vision::LensModel::FlatViews);
    EXPECT_NEAR(d.fit.camera.k1, -0.30 * (1408.0 / 1403.0) * (1408.0 / 1403.0), 0.02);
    const QString accepted = wizard.rectificationPage()->resultText();
    EXPECT_NE(accepted.indexOf(QStringLiteral("Lens: k1 -0.3")), -1) << accepted.toStdString();
    EXPECT_GT(wizard.rectificationPage()->diagnostics()->barValue(0), 85);
    EXPECT_GT(wizard.rectificationPage()->diagnostics()->barValue(1), 85);
}

}  // namespace
}  // namespace needlesteer::widgets
