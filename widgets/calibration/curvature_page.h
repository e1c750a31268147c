#pragma once

#include <vector>

#include <Eigen/Core>
#include <QWizardPage>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace needlesteer::widgets {

class CalibrationWizard;

// Step 3 (optional): the natural curvature kappa_max by a series of pure insertions
// (section VI-A): each insertion's tracked tip trajectory gets a circle fit by
// Levenberg-Marquardt, kappa_max is the mean of the good fits with its standard deviation,
// and poor fits are flagged with the reason. The operator may skip it and keep the
// scenario's kappa_max.
class CurvaturePage : public QWizardPage {
    Q_OBJECT

  public:
    explicit CurvaturePage(CalibrationWizard& wizard);

    void initializePage() override;
    bool isComplete() const override;
    bool validatePage() override;

    void runInsertions();
    bool running() const { return running_; }
    QString resultText() const;

  private:
    void showResult(const std::vector<std::vector<Eigen::Vector2d>>& trajectories,
                    const QString& error);

    CalibrationWizard& wizard_;
    QSpinBox* count_ = nullptr;
    QDoubleSpinBox* depth_ = nullptr;
    QPushButton* run_ = nullptr;
    QLabel* status_ = nullptr;
    QTableWidget* table_ = nullptr;
    QCheckBox* apply_ = nullptr;
    bool running_ = false;
};

}  // namespace needlesteer::widgets
