#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>
#include <QAbstractButton>
#include <QApplication>
#include <QImage>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTest>

#include "app/console/main_window.h"
#include "core/scenario/session_mounting.h"
#include "core/vision/calibration_file.h"
#include "widgets/calibration/bevel_page.h"
#include "widgets/calibration/board_page.h"
#include "widgets/calibration/calibration_diagnostics.h"
#include "widgets/calibration/curvature_page.h"
#include "widgets/calibration/rectification_page.h"
#include "widgets/calibration/save_page.h"
#include "widgets/common/console_style.h"

// The calibration wizard walked end to end on the simulated rig, as an operator would: show
// the chessboard, capture a view, check the rectification, run five pure insertions for the
// natural curvature, save. The result is a valid calibration file, put in force at once.
// The paper's example tissue curves with kappa = 0.0035 1/mm (the scenario says 0.004:
// identified before, and 12% off).
namespace needlesteer::console {
namespace {

class CalibrationWizardTest : public ::testing::Test {
  protected:
    void SetUp() override {
        QStandardPaths::setTestModeEnabled(true);
        // The console's look, as app/main.cpp sets it: the wizard is judged as the operator
        // sees it.
        widgets::applyConsoleStyle(*qApp);
        window = std::make_unique<MainWindow>(composeConsole(RigConfig{}, QString()));
        window->resize(1400, 900);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        QTRY_VERIFY_WITH_TIMEOUT(window->camera()->isOpen(), 20000);
        file = std::filesystem::temp_directory_path() /
               ("needlesteer-calibration-" + std::to_string(QCoreApplication::applicationPid()) +
                ".json");
        std::filesystem::remove(file);
    }
    void TearDown() override {
        window->document()->markSaved(QString());
        window.reset();
        std::filesystem::remove(file);
    }
    QAbstractButton* next(widgets::CalibrationWizard* w) const {
        return w->button(QWizard::NextButton);
    }
    // Captures until a view is taken (the board shows from the next frames on).
    static bool captureUntilFound(widgets::BoardPage* board) {
        for (int attempt = 0; attempt < 20; ++attempt) {
            if (capture(board)) {
                return true;
            }
            QTest::qWait(100);
        }
        return false;
    }
    // With NEEDLESTEER_SCREENSHOT_DIR set, the wizard's pages are saved there as pictures.
    static void picture(QWidget* w, const char* name) {
        if (const char* dir = std::getenv("NEEDLESTEER_SCREENSHOT_DIR")) {
            w->grab().save(QString::fromLocal8Bit(dir) + QLatin1Char('/') + QLatin1String(name));
        }
    }
    // Ticks "Show the chessboard" as the operator does.
    static void showBoard(widgets::CalibrationWizard* wizard) {
        auto* box =
            wizard->boardPage()->findChild<QAbstractButton*>(QStringLiteral("showChessboard"));
        ASSERT_TRUE(box->isVisible());
        // On the indicator: a check box only takes clicks on its box and label.
        QTest::mouseClick(box, Qt::LeftButton, Qt::NoModifier, QPoint(8, box->height() / 2));
        ASSERT_TRUE(box->isChecked());
    }
    // Presses Capture and waits for the search's answer.
    static bool capture(widgets::BoardPage* board) {
        QSignalSpy finished(board, &widgets::BoardPage::captureFinished);
        if (!board->captureView()) {
            return false;
        }
        if (!finished.wait(20000)) {
            return false;
        }
        return finished.at(0).at(0).toBool();
    }

    std::unique_ptr<MainWindow> window;
    std::filesystem::path file;
};

TEST_F(CalibrationWizardTest, WalksFromTheChessboardToASavedCalibrationInForce) {
    window->action("calibrate")->trigger();
    widgets::CalibrationWizard* wizard = window->showCalibrationWizard();  // the one open
    ASSERT_NE(wizard, nullptr);
    ASSERT_TRUE(QTest::qWaitForWindowExposed(wizard));
    widgets::BoardPage* board = wizard->boardPage();
    EXPECT_FALSE(next(wizard)->isEnabled());  // no view yet

    // Without the board in view a capture is refused, with the detector's reason.
    QTRY_VERIFY_WITH_TIMEOUT(!wizard->latestFrame().empty(), 5000);
    EXPECT_FALSE(capture(board));
    EXPECT_NE(board->lastMessage().indexOf(QStringLiteral("not captured")), -1)
        << board->lastMessage().toStdString();
    EXPECT_FALSE(next(wizard)->isEnabled());

    showBoard(wizard);
    // The next frames show it; capture as soon as one does.
    ASSERT_TRUE(captureUntilFound(board)) << board->lastMessage().toStdString();
    EXPECT_EQ(board->viewCount(), 1);
    picture(wizard, "calibration-wizard-board.png");
    ASSERT_TRUE(next(wizard)->isEnabled());
    QTest::mouseClick(next(wizard), Qt::LeftButton);

    ASSERT_EQ(wizard->currentId(), widgets::CalibrationWizard::kRectificationPage);
    ASSERT_TRUE(wizard->draft().calibration.has_value())
        << wizard->rectificationPage()->resultText().toStdString();
    const double rms = wizard->draft().fit.rms_error_mm;
    std::printf("rectification RMS %.3f mm, resolution %.4f mm/px\n", rms,
                wizard->draft().fit.resolution_mm_per_px);
    EXPECT_GT(rms, 0.0);
    EXPECT_LT(rms, 0.2);  // under 0.2 mm
    // The simulated webcam's barrel lens is fitted from the one flat view, and the page
    // shows the coverage it rests on.
    EXPECT_EQ(wizard->draft().fit.lens, vision::LensModel::FlatViews);
    EXPECT_LT(wizard->draft().fit.camera.k1, -0.1);
    EXPECT_GT(wizard->rectificationPage()->diagnostics()->barValue(1), 0);
    EXPECT_NE(wizard->rectificationPage()->resultText().indexOf(QStringLiteral("Lens: k1")), -1);
    picture(wizard, "calibration-wizard-rectification.png");
    QTest::mouseClick(next(wizard), Qt::LeftButton);

    ASSERT_EQ(wizard->currentId(), widgets::CalibrationWizard::kCurvaturePage);
    widgets::CurvaturePage* curvature = wizard->curvaturePage();
    QTest::mouseClick(curvature->findChild<QAbstractButton*>(QStringLiteral("runInsertions")),
                      Qt::LeftButton);
    EXPECT_TRUE(curvature->running());
    EXPECT_FALSE(next(wizard)->isEnabled());  // not while the insertions run
    QTRY_VERIFY_WITH_TIMEOUT(!curvature->running(), 120000);
    ASSERT_TRUE(wizard->draft().curvature.has_value()) << curvature->resultText().toStdString();
    const double kappa = wizard->draft().curvature->kappa_max_per_mm;
    std::printf("identified kappa_max %.5f 1/mm (truth 0.0035): %s\n", kappa,
                curvature->resultText().toUtf8().constData());
    EXPECT_NEAR(kappa, 0.0035, 0.03 * 0.0035);  // within 3%
    EXPECT_EQ(wizard->draft().curvature->used, 5);
    picture(wizard, "calibration-wizard-curvature.png");
    // The dark theme holds in the wizard: the results table is drawn dark with light text
    // (a white table on the dark console blinds in a dimmed lab).
    {
        auto* table = curvature->findChild<QTableWidget*>();
        ASSERT_NE(table, nullptr);
        const QImage shot = wizard->grab().toImage();
        const QPoint inside = table->viewport()->mapTo(
            wizard, QPoint(table->viewport()->width() - 8, table->viewport()->height() - 8));
        EXPECT_LT(QColor(shot.pixel(inside)).lightness(), 80);
        EXPECT_GT(table->palette().color(QPalette::Text).lightness(), 180);
    }
    QTest::mouseClick(next(wizard), Qt::LeftButton);

    // The bevel alignment on the simulated rig's camera: three rolled insertions.
    ASSERT_EQ(wizard->currentId(), widgets::CalibrationWizard::kBevelPage);
    widgets::BevelPage* bevel = wizard->bevelPage();
    bevel->setOffsets(QStringLiteral("-20, 0, 20"));
    QTest::mouseClick(bevel->findChild<QAbstractButton*>(QStringLiteral("runBevelInsertions")),
                      Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!bevel->running(), 120000);
    ASSERT_TRUE(wizard->draft().bevel.has_value()) << bevel->resultText().toStdString();
    const double correction = wizard->draft().bevel->correction_deg;
    std::printf("bevel alignment: %s\n", bevel->resultText().toUtf8().constData());
    // The session's needle: the misalignment every insertion of this session meets
    // (core/scenario/session_mounting.h), found to within a degree and corrected.
    const double mounted_deg =
        sessionMounting(window->document()->scenario()).simulation->tissue.misalignment.bevel_deg;
    std::printf("session's bevel misalignment %.2f deg, correction %.2f deg\n", mounted_deg,
                correction);
    EXPECT_GT(std::abs(mounted_deg), 0.5);  // drawn, not the law's centre (0)
    EXPECT_NEAR(correction, -mounted_deg, 1.0);
    picture(wizard, "calibration-wizard-bevel-sim.png");
    QTest::mouseClick(next(wizard), Qt::LeftButton);

    ASSERT_EQ(wizard->currentId(), widgets::CalibrationWizard::kSavePage);
    wizard->savePage()->setFile(QString::fromStdString(file.string()));
    QTest::mouseClick(wizard->button(QWizard::FinishButton), Qt::LeftButton);
    ASSERT_TRUE(std::filesystem::exists(file)) << wizard->savePage()->errorText().toStdString();

    // A valid file: it loads, with the views' numbers and the identified curvature.
    const vision::CameraCalibration saved = vision::loadCalibration(file.string());
    EXPECT_EQ(saved.camera_id, "sim");
    EXPECT_EQ(saved.image_size.width, 1280);
    EXPECT_EQ(saved.image_size.height, 720);
    EXPECT_DOUBLE_EQ(saved.rms_error_mm, rms);
    ASSERT_TRUE(saved.curvature.has_value());
    EXPECT_DOUBLE_EQ(saved.curvature->kappa_max_per_mm, kappa);
    EXPECT_EQ(saved.curvature->insertions, 5);
    // In force: the camera rectifies with it, the scenario plans with the identified kappa.
    QTRY_VERIFY_WITH_TIMEOUT(
        window->camera()->calibration() && window->camera()->calibration()->rms_error_mm == rms,
        5000);
    EXPECT_DOUBLE_EQ(window->document()->scenario().needle.kappa_max_per_mm, kappa);
    // The roll correction is in the rig configuration the next Start uses.
    EXPECT_DOUBLE_EQ(window->rigConfig().needle.bevel_roll_deg, correction);
    window->document()->undoStack()->undo();  // and the operator can take it back
    EXPECT_DOUBLE_EQ(window->document()->scenario().needle.kappa_max_per_mm, 0.004);
}

TEST_F(CalibrationWizardTest, AnUnwritableFileKeepsTheWizardOpenWithTheReason) {
    widgets::CalibrationWizard* wizard = window->showCalibrationWizard();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(wizard));
    showBoard(wizard);
    ASSERT_TRUE(captureUntilFound(wizard->boardPage()));
    QTest::mouseClick(next(wizard), Qt::LeftButton);
    QTest::mouseClick(next(wizard), Qt::LeftButton);  // rectification accepted
    QTest::mouseClick(next(wizard), Qt::LeftButton);  // curvature skipped
    QTest::mouseClick(next(wizard), Qt::LeftButton);  // bevel alignment skipped
    ASSERT_EQ(wizard->currentId(), widgets::CalibrationWizard::kSavePage);
    wizard->savePage()->setFile(QStringLiteral("/proc/needlesteer/calibration.json"));
    QTest::mouseClick(wizard->button(QWizard::FinishButton), Qt::LeftButton);
    EXPECT_TRUE(wizard->isVisible());
    EXPECT_NE(wizard->savePage()->errorText().indexOf(QStringLiteral("Not saved")), -1)
        << wizard->savePage()->errorText().toStdString();
    EXPECT_DOUBLE_EQ(window->document()->scenario().needle.kappa_max_per_mm, 0.004);  // unchanged
    wizard->reject();
}

}  // namespace
}  // namespace needlesteer::console
