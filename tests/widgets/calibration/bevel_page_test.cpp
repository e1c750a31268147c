#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <QTimer>

#include "widgets/calibration/bevel_page.h"
#include "widgets/calibration/bevel_plot.h"
#include "widgets/calibration/calibration_rig.h"
#include "widgets/calibration/calibration_wizard.h"
#include "widgets/common/console_style.h"

// The wizard's bevel alignment page over a rig whose needle sits 4 deg off in the holder: the
// rolled pure insertions come back (later, as from the rig's thread) as the in-plane
// projections of the tilted arcs with 0.02 mm of tracking noise; the page fits the cosine,
// shows phi and the correction, and the wizard hands the correction on when it is saved.
namespace needlesteer::widgets {
namespace {

constexpr double kKappa = 0.0035;

class RolledRig : public CalibrationRig {
  public:
    double misalignment_deg = 4.0;
    double outlier = 1.0;  // the last insertion's curvature times this
    std::vector<double> offsets_asked;

    QString cameraId() const override { return QStringLiteral("test"); }
    BoardSetup suggestedBoard() const override { return {}; }
    Eigen::Vector2d rectifiedAreaMm() const override { return {0.0, 0.0}; }
    void setLiveFramesWanted(bool) override {}
    bool canShowChessboard() const override { return false; }
    void showChessboard(bool) override {}
    QString unavailable;  // a real rig's reason
    QString pureInsertionsUnavailable() const override { return unavailable; }
    void runPureInsertions(int, double, const vision::CameraCalibration&,
                           TrajectoriesDone done) override {
        done({}, QStringLiteral("not in this test"));
    }
    void runRolledPureInsertions(const std::vector<double>& offsets, double depth_mm,
                                 const vision::CameraCalibration&, TrajectoriesDone done) override {
        offsets_asked = offsets;
        std::vector<std::vector<Eigen::Vector2d>> out;
        std::mt19937 rng(7);
        std::normal_distribution<double> noise(0.0, 0.02);
        for (std::size_t i = 0; i < offsets.size(); ++i) {
            const double m = (offsets[i] + misalignment_deg) * 3.14159265358979323846 / 180.0;
            const double k = kKappa * (i + 1 == offsets.size() ? outlier : 1.0);
            std::vector<Eigen::Vector2d> tips;
            for (double s = 0.0; s <= depth_mm; s += 1.0) {
                tips.emplace_back(60.0 - (1.0 - std::cos(k * s)) / k * std::cos(m) + noise(rng),
                                  5.0 + std::sin(k * s) / k + noise(rng));
            }
            out.push_back(std::move(tips));
        }
        QTimer::singleShot(10, [done, out] { done(out, QString()); });
    }
};

struct Fixture {
    RolledRig rig;
    CalibrationWizard wizard{rig, QStringLiteral("/tmp/unused-calibration.json")};
    BevelPage* page = wizard.bevelPage();

    Fixture() {
        wizard.draft().calibration = vision::CameraCalibration{};
        wizard.resize(900, 760);
    }
    void run() {
        page->initializePage();
        page->runInsertions();
        EXPECT_TRUE(page->running());
        EXPECT_FALSE(page->isComplete());
        QTRY_VERIFY_WITH_TIMEOUT(!page->running(), 5000);
    }
};

TEST(BevelPage, FindsTheRollAndShowsTheFittedCosine) {
    Fixture f;
    f.run();
    EXPECT_EQ(f.rig.offsets_asked, (std::vector<double>{-30.0, -15.0, 0.0, 15.0, 30.0}));
    ASSERT_TRUE(f.wizard.draft().bevel.has_value()) << f.page->resultText().toStdString();
    const vision::BevelAlignment& b = *f.wizard.draft().bevel;
    std::printf("%s\n", f.page->resultText().toUtf8().constData());
    EXPECT_NEAR(b.misalignment_deg, 4.0, 0.3);
    EXPECT_NEAR(b.correction_deg, -4.0, 0.3);
    EXPECT_NEAR(b.kappa_per_mm, kKappa, 0.02 * kKappa);
    EXPECT_NE(f.page->resultText().indexOf(QStringLiteral("the correction −φ = ")), -1);
    EXPECT_TRUE(f.page->isComplete());
    // The table: offset, seen, in plane, fitted, the arc fit.
    const auto* table = f.page->findChild<QTableWidget*>();
    ASSERT_NE(table, nullptr);
    ASSERT_EQ(table->rowCount(), 5);
    EXPECT_EQ(table->item(4, 0)->text(), QStringLiteral("30.0"));
    EXPECT_NEAR(table->item(4, 3)->text().toDouble(), b.seenKappaAt(30.0), 1e-6);
    EXPECT_TRUE(table->item(4, 4)->text().startsWith(QStringLiteral("rms ")));
    // The page with its plot, for the docs and for a look (NEEDLESTEER_SCREENSHOT_DIR), in the
    // console's style as the operator sees it.
    applyConsoleStyle(*qApp);
    f.wizard.setStartId(CalibrationWizard::kBevelPage);
    f.wizard.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&f.wizard));
    f.wizard.restart();
    f.run();
    if (const char* dir = std::getenv("NEEDLESTEER_SCREENSHOT_DIR")) {
        f.wizard.grab().save(QDir(QString::fromLocal8Bit(dir))
                                 .filePath(QStringLiteral("calibration-wizard-bevel.png")));
    }

    // Saved with the box ticked: the wizard hands the correction on.
    QSignalSpy corrected(&f.wizard, &CalibrationWizard::bevelRollCorrected);
    ASSERT_TRUE(f.page->validatePage());
    f.wizard.accept();
    ASSERT_EQ(corrected.count(), 1);
    EXPECT_DOUBLE_EQ(corrected.at(0).at(0).toDouble(), f.wizard.draft().bevel->correction_deg);
}

TEST(BevelPage, AnInsertionOffTheCosineIsRefusedAndNothingIsStored) {
    Fixture f;
    f.rig.outlier = 1.3;  // 30 % more curvature at +20 deg: not a misalignment
    f.run();
    EXPECT_FALSE(f.wizard.draft().bevel.has_value());
    EXPECT_NE(f.page->resultText().indexOf(QStringLiteral("Refused: the curvatures do not follow")),
              -1)
        << f.page->resultText().toStdString();
    QSignalSpy corrected(&f.wizard, &CalibrationWizard::bevelRollCorrected);
    ASSERT_TRUE(f.page->validatePage());
    f.wizard.accept();
    EXPECT_EQ(corrected.count(), 0);
}

TEST(BevelPage, TooFewOrUnreadableOffsetsAreRefusedWithTheReason) {
    Fixture f;
    f.page->setOffsets(QStringLiteral("-10, ten, 10"));
    f.page->runInsertions();
    EXPECT_FALSE(f.page->running());
    EXPECT_NE(f.page->resultText().indexOf(QStringLiteral("not a list of numbers")), -1);
    f.page->setOffsets(QStringLiteral("-10 10"));
    f.run();
    EXPECT_NE(f.page->resultText().indexOf(QStringLiteral("expected at least 3")), -1)
        << f.page->resultText().toStdString();
    EXPECT_FALSE(f.wizard.draft().bevel.has_value());
}

TEST(BevelPage, ARigThatCannotInsertSaysHowToAlignFromTheCommandLine) {
    Fixture f;
    f.rig.unavailable = QStringLiteral(
        "Pure insertions are driven from the wizard on the "
        "simulated rig only.");
    f.page->initializePage();
    EXPECT_FALSE(
        f.page->findChild<QAbstractButton*>(QStringLiteral("runBevelInsertions"))->isEnabled());
    EXPECT_NE(f.page->resultText().indexOf(QStringLiteral("simulated rig only. For the bevel "
                                                          "alignment: record one pure insertion")),
              -1)
        << f.page->resultText().toStdString();
    EXPECT_NE(f.page->resultText().indexOf(QStringLiteral("needlesteer align-bevel --run")), -1);
}

}  // namespace
}  // namespace needlesteer::widgets
