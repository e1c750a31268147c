#pragma once

#include <QWizardPage>

class QLabel;
class QLineEdit;

namespace needlesteer::widgets {

class CalibrationWizard;

// Step 4: the calibration file. Shows what will be saved and where; Finish writes it
// (`needlesteer.calibration/1`) and puts it in force. A file that cannot be written keeps
// the wizard open with the reason.
class SavePage : public QWizardPage {
    Q_OBJECT

  public:
    SavePage(CalibrationWizard& wizard, const QString& default_file);

    void initializePage() override;
    bool validatePage() override;

    void setFile(const QString& file);
    QString file() const;
    QString errorText() const;

  private:
    CalibrationWizard& wizard_;
    QLineEdit* file_ = nullptr;
    QLabel* summary_ = nullptr;
    QLabel* error_ = nullptr;
};

}  // namespace needlesteer::widgets
