#pragma once

#include <vector>

#include <Eigen/Core>
#include <QWizardPage>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace needlesteer::widgets {

class BevelPlot;
class CalibrationWizard;

// Step 4 (optional): the bevel alignment of section VI. Pure insertions with the needle holder
// turned by a few roll offsets; the camera sees the in-plane curvature kappa cos(theta + phi)
// of each (core/vision/bevel_alignment.h), the fit gives the bevel's roll phi in the holder, and
// -phi is stored as the rig's needle.bevel_roll_deg when the calibration is saved.
class BevelPage : public QWizardPage {
    Q_OBJECT

  public:
    explicit BevelPage(CalibrationWizard& wizard);

    void initializePage() override;
    bool isComplete() const override;
    bool validatePage() override;

    void runInsertions();
    bool running() const { return running_; }
    QString resultText() const;
    void setOffsets(const QString& text);  // "-20, -10, 0, 10, 20"
    BevelPlot* plot() const { return plot_; }

  private:
    void showResult(const std::vector<double>& offsets,
                    const std::vector<std::vector<Eigen::Vector2d>>& trajectories,
                    const QString& error);

    CalibrationWizard& wizard_;
    QLineEdit* offsets_ = nullptr;
    QDoubleSpinBox* depth_ = nullptr;
    QPushButton* run_ = nullptr;
    QLabel* status_ = nullptr;
    BevelPlot* plot_ = nullptr;
    QTableWidget* table_ = nullptr;
    QCheckBox* apply_ = nullptr;
    bool running_ = false;
};

}  // namespace needlesteer::widgets
