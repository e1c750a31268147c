#pragma once

#include <array>

#include <QDialog>

#include "hw/config/rig_config.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace needlesteer::console {

// Edits the rig configuration. Apply validates with the same strict reader as the file
// (writeRigConfig then parseRigConfig), so the dialog can never accept what a file could not
// hold; the error names the key path.
class SettingsDialog : public QDialog {
    Q_OBJECT

  public:
    SettingsDialog(const RigConfig& config, const QString& config_path, QWidget* parent = nullptr);

    // The edited configuration, validated; nullopt (and the error shown) when invalid.
    bool validate(RigConfig& out, QString& error) const;
    QString errorText() const;
    // Applies and, when `path` is not empty, saves to it. False when invalid.
    bool applyTo(const QString& path);

  signals:
    void applied(const needlesteer::RigConfig& config, const QString& saved_path);

  private:
    RigConfig edited() const;
    void load(const RigConfig& config);
    RigConfig loaded_;  // the keys the dialog does not show (robot.base_link, camera.simulated...)

    QString config_path_;
    QComboBox* camera_source_ = nullptr;
    QLineEdit* camera_device_ = nullptr;
    QLineEdit* camera_video_ = nullptr;
    QSpinBox* camera_width_ = nullptr;
    QSpinBox* camera_height_ = nullptr;
    QDoubleSpinBox* camera_fps_ = nullptr;
    QDoubleSpinBox* camera_latency_ = nullptr;
    QLineEdit* camera_calibration_ = nullptr;
    QComboBox* tracking_ = nullptr;
    QComboBox* backend_ = nullptr;
    QComboBox* stall_policy_ = nullptr;
    QLineEdit* token_file_ = nullptr;
    QLineEdit* slicer_listen_ = nullptr;
    QLineEdit* address_ = nullptr;
    QDoubleSpinBox* sim_speed_ = nullptr;
    QLineEdit* plugin_ = nullptr;
    QLineEdit* plugin_options_ = nullptr;
    QComboBox* arm_ = nullptr;
    QLineEdit* urdf_ = nullptr;
    QDoubleSpinBox* bevel_roll_ = nullptr;
    std::array<QDoubleSpinBox*, 3> tool_translation_{};
    std::array<QDoubleSpinBox*, 3> tool_rotation_{};
    // Rows tilt (beta), lateral (x, y), depth (nu); columns Kp, Ki, Kd.
    std::array<std::array<QDoubleSpinBox*, 3>, 3> pid_{};
    QDoubleSpinBox* omega_ref_ = nullptr;
    QDoubleSpinBox* delta_s_ = nullptr;
    QDoubleSpinBox* rate_ = nullptr;
    QDoubleSpinBox* wake_limit_ = nullptr;
    QDoubleSpinBox* max_speed_ = nullptr;
    QDoubleSpinBox* max_spin_ = nullptr;
    QDoubleSpinBox* max_depth_ = nullptr;
    QDoubleSpinBox* following_ = nullptr;
    QLabel* error_ = nullptr;
};

}  // namespace needlesteer::console
