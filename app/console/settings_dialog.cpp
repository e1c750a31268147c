#include "app/console/settings_dialog.h"

#include <string>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSaveFile>
#include <QSpinBox>
#include <QTabWidget>
#include <QVBoxLayout>

#include "core/arm/shipped_arms.h"

namespace needlesteer::console {

namespace {

QDoubleSpinBox* spin(QWidget* parent, double lo, double hi, int decimals, const QString& suffix) {
    auto* s = new QDoubleSpinBox(parent);
    s->setRange(lo, hi);
    s->setDecimals(decimals);
    s->setSuffix(suffix);
    s->setKeyboardTracking(false);
    return s;
}

QWidget* row(QWidget* parent, const std::initializer_list<QWidget*>& widgets) {
    auto* w = new QWidget(parent);
    auto* l = new QHBoxLayout(w);
    l->setContentsMargins(0, 0, 0, 0);
    for (QWidget* x : widgets) {
        l->addWidget(x);
    }
    return w;
}

}  // namespace

SettingsDialog::SettingsDialog(const RigConfig& config, const QString& config_path, QWidget* parent)
    : QDialog(parent), config_path_(config_path) {
    setObjectName(QStringLiteral("settingsDialog"));
    setWindowTitle(tr("Rig configuration"));
    auto* tabs = new QTabWidget(this);

    auto* camera = new QWidget(tabs);
    auto* cf = new QFormLayout(camera);
    camera_source_ = new QComboBox(camera);
    camera_source_->addItems({tr("Simulated camera"), tr("Camera device"), tr("Video file")});
    camera_device_ = new QLineEdit(camera);
    camera_video_ = new QLineEdit(camera);
    camera_width_ = new QSpinBox(camera);
    camera_width_->setRange(160, 7680);
    camera_height_ = new QSpinBox(camera);
    camera_height_->setRange(120, 4320);
    camera_fps_ = spin(camera, 1, 240, 1, tr(" fps"));
    camera_latency_ = spin(camera, 0, 2000, 0, tr(" ms"));
    camera_latency_->setObjectName(QStringLiteral("cameraLatency"));
    camera_latency_->setToolTip(
        tr("A camera device's exposure-to-delivery delay: the tracker takes the robot's depth "
           "at the exposure. 0: not compensated. Measure it by filming a millisecond clock "
           "on the screen."));
    camera_calibration_ = new QLineEdit(camera);
    camera_calibration_->setPlaceholderText(tr("none (simulated camera: exact)"));
    tracking_ = new QComboBox(camera);
    tracking_->addItems({tr("Manual (operator clicks)"), tr("Automatic tip tracking")});
    stall_policy_ = new QComboBox(camera);
    stall_policy_->addItems({tr("Pause the insertion"), tr("Continue on the model")});
    stall_policy_->setToolTip(
        tr("What happens when the camera sends no frame for 1 s during an "
           "insertion"));
    cf->addRow(tr("Source"), camera_source_);
    cf->addRow(tr("Device"), camera_device_);
    cf->addRow(tr("Video file"), camera_video_);
    cf->addRow(tr("Resolution"),
               row(camera, {camera_width_, new QLabel(QStringLiteral("×")), camera_height_}));
    cf->addRow(tr("Frame rate"), camera_fps_);
    cf->addRow(tr("Latency"), camera_latency_);
    cf->addRow(tr("Calibration file"), camera_calibration_);
    cf->addRow(tr("Tip feedback"), tracking_);
    cf->addRow(tr("When frames stop"), stall_policy_);
    tabs->addTab(camera, tr("Camera"));

    auto* robot = new QWidget(tabs);
    auto* rf = new QFormLayout(robot);
    backend_ = new QComboBox(robot);
    backend_->addItems({tr("Simulated rig (in this process)"),
                        tr("Remote controller (needlesteer-controller)"),
                        tr("Robot driver plugin (robot.plugin, in this process)")});
    address_ = new QLineEdit(robot);
    address_->setPlaceholderText(QStringLiteral("host:port"));
    rf->addRow(tr("Backend"), backend_);
    plugin_ = new QLineEdit(robot);
    plugin_->setObjectName(QStringLiteral("plugin"));
    plugin_->setPlaceholderText(tr("the driver's shared library (backend \"plugin\")"));
    plugin_->setToolTip(
        tr("A robot driver built against hw/robot/robot_plugin.h "
           "(docs/robots.md); loaded at each Start"));
    rf->addRow(tr("Robot plugin"), plugin_);
    plugin_options_ = new QLineEdit(robot);
    plugin_options_->setObjectName(QStringLiteral("pluginOptions"));
    plugin_options_->setPlaceholderText(tr("none"));
    plugin_options_->setToolTip(tr("Handed to the plugin as it is created (an address, a port)"));
    rf->addRow(tr("Plugin options"), plugin_options_);
    arm_ = new QComboBox(robot);
    arm_->setObjectName(QStringLiteral("arm"));
    for (const std::string& name : armChoiceNames()) {
        arm_->addItem(QString::fromStdString(name));
    }
    arm_->setToolTip(
        tr("The arm's kinematics: the built-in Viper s650, a shipped URDF, or "
           "\"urdf\" with the file below (docs/robots.md)"));
    rf->addRow(tr("Arm"), arm_);
    urdf_ = new QLineEdit(robot);
    urdf_->setObjectName(QStringLiteral("urdf"));
    urdf_->setPlaceholderText(tr("for arm \"urdf\""));
    rf->addRow(tr("URDF file"), urdf_);
    rf->addRow(tr("Controller address"), address_);
    token_file_ = new QLineEdit(robot);
    token_file_->setPlaceholderText(tr("none (a controller on this computer)"));
    token_file_->setToolTip(
        tr("The link's shared secret (owner-only file, 16 characters or more): "
           "needed when the controller listens on the network"));
    rf->addRow(tr("Controller token file"), token_file_);
    slicer_listen_ = new QLineEdit(robot);
    slicer_listen_->setPlaceholderText(tr("off (e.g. 127.0.0.1:18945)"));
    slicer_listen_->setToolTip(
        tr("Serve the tip, target and camera frame to 3D Slicer's "
           "OpenIGTLinkIF here (docs/slicer.md)"));
    rf->addRow(tr("3D Slicer server"), slicer_listen_);
    sim_speed_ = spin(robot, 1, 100, 1, tr(" × real time"));
    sim_speed_->setToolTip(
        tr("The simulated rig and the simulated arm's plugin only: 1 is real time on the "
           "real-time loop; a real arm's plugin runs at 1"));
    rf->addRow(tr("Simulation speed"), sim_speed_);
    auto* tool_grid = new QGridLayout();
    const char* axes[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
        tool_translation_[static_cast<std::size_t>(i)] = spin(robot, -500, 500, 2, tr(" mm"));
        tool_rotation_[static_cast<std::size_t>(i)] = spin(robot, -180, 180, 2, tr("°"));
        tool_grid->addWidget(new QLabel(QString::fromLatin1(axes[i])), 0, i + 1);
        tool_grid->addWidget(tool_translation_[static_cast<std::size_t>(i)], 1, i + 1);
        tool_grid->addWidget(tool_rotation_[static_cast<std::size_t>(i)], 2, i + 1);
    }
    tool_grid->addWidget(new QLabel(tr("translation")), 1, 0);
    tool_grid->addWidget(new QLabel(tr("rotation")), 2, 0);
    rf->addRow(tr("Needle holder (in the flange frame)"), new QWidget(robot));
    rf->addRow(tool_grid);
    bevel_roll_ = spin(robot, -45, 45, 2, tr("°"));
    bevel_roll_->setObjectName(QStringLiteral("bevelRoll"));
    bevel_roll_->setToolTip(
        tr("needle.bevel_roll_deg: the bevel's roll in the holder that the duty cycling turns "
           "out, as the calibration wizard's Bevel alignment found it"));
    rf->addRow(tr("Bevel roll correction"), bevel_roll_);
    tabs->addTab(robot, tr("Robot"));

    auto* control = new QWidget(tabs);
    auto* ctl = new QVBoxLayout(control);
    auto* pid = new QGridLayout();
    pid->addWidget(new QLabel(tr("Insertion PID over x = [β, x, y, ν] (section V-B)")), 0, 0, 1, 4);
    const char* gains[3] = {"Kp (1/s)", "Ki (1/s²)", "Kd"};
    const QString rows[3] = {tr("tilt β"), tr("lateral x, y"), tr("depth ν")};
    for (int g = 0; g < 3; ++g) {
        pid->addWidget(new QLabel(QString::fromUtf8(gains[g])), 1, g + 1, Qt::AlignCenter);
    }
    for (int r = 0; r < 3; ++r) {
        pid->addWidget(new QLabel(rows[r]), r + 2, 0);
        for (int g = 0; g < 3; ++g) {
            auto*& box = pid_[static_cast<std::size_t>(r)][static_cast<std::size_t>(g)];
            box = spin(control, 0, g == 1 ? 1e6 : 1e4, 3, QString());
            pid->addWidget(box, r + 2, g + 1);
        }
    }
    ctl->addLayout(pid);
    auto* df = new QFormLayout();
    omega_ref_ = spin(control, 1, 3600, 1, tr(" deg/s"));
    delta_s_ = spin(control, 0.01, 20, 2, tr(" mm"));
    rate_ = spin(control, 50, 10000, 0, tr(" Hz"));
    wake_limit_ = spin(control, 0.1, 1000, 1, tr(" ms"));
    df->addRow(tr("Spin speed ω_ref"), omega_ref_);
    df->addRow(tr("Insertion per cycle Δs"), delta_s_);
    df->addRow(tr("Control loop rate"), rate_);
    df->addRow(tr("Late wake-up limit (fault)"), wake_limit_);
    ctl->addLayout(df);
    tabs->addTab(control, tr("Control"));

    auto* limits = new QWidget(tabs);
    auto* lf = new QFormLayout(limits);
    max_speed_ = spin(limits, 0.01, 100, 2, tr(" mm/s"));
    max_spin_ = spin(limits, 1, 3600, 0, tr(" deg/s"));
    max_depth_ = spin(limits, 1, 1000, 0, tr(" mm"));
    following_ = spin(limits, 0.01, 90, 2, tr("°"));
    lf->addRow(tr("Insertion speed"), max_speed_);
    lf->addRow(tr("Spin speed (joint 6)"), max_spin_);
    lf->addRow(tr("Insertion depth"), max_depth_);
    lf->addRow(tr("Joint following error"), following_);
    tabs->addTab(limits, tr("Limits"));

    error_ = new QLabel(this);
    error_->setObjectName(QStringLiteral("settingsError"));
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("color:#ff6e6e;"));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    QPushButton* save =
        buttons->addButton(tr("Apply and save to file…"), QDialogButtonBox::ActionRole);
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        if (applyTo(QString())) {
            accept();
        }
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(save, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Save rig configuration"),
            config_path_.isEmpty() ? QStringLiteral("rig.json") : config_path_,
            tr("Rig configuration (*.json)"));
        if (!path.isEmpty() && applyTo(path)) {
            accept();
        }
    });

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(tabs);
    layout->addWidget(error_);
    layout->addWidget(buttons);
    load(config);
}

void SettingsDialog::load(const RigConfig& c) {
    loaded_ = c;
    camera_source_->setCurrentIndex(static_cast<int>(c.camera.source));
    camera_device_->setText(QString::fromStdString(c.camera.device));
    camera_video_->setText(QString::fromStdString(c.camera.video_file));
    camera_width_->setValue(c.camera.width);
    camera_height_->setValue(c.camera.height);
    camera_fps_->setValue(c.camera.fps);
    camera_latency_->setValue(c.camera.latency_ms);
    camera_calibration_->setText(QString::fromStdString(c.camera.calibration_file));
    tracking_->setCurrentIndex(static_cast<int>(c.camera.tip_tracking));
    stall_policy_->setCurrentIndex(static_cast<int>(c.camera.stall_policy));
    backend_->setCurrentIndex(static_cast<int>(c.robot.backend));
    address_->setText(QString::fromStdString(c.robot.controller_address));
    token_file_->setText(QString::fromStdString(c.robot.controller_token_file));
    slicer_listen_->setText(QString::fromStdString(c.slicer.listen));
    sim_speed_->setValue(c.robot.simulation_speed);
    plugin_->setText(QString::fromStdString(c.robot.plugin));
    plugin_options_->setText(QString::fromStdString(c.robot.plugin_options));
    const int arm = arm_->findText(QString::fromStdString(c.robot.arm.arm));
    arm_->setCurrentIndex(arm >= 0 ? arm : 0);
    urdf_->setText(QString::fromStdString(c.robot.arm.urdf_path));
    bevel_roll_->setValue(c.needle.bevel_roll_deg);
    for (std::size_t i = 0; i < 3; ++i) {
        tool_translation_[i]->setValue(c.needle_holder.translation_mm[i]);
        tool_rotation_[i]->setValue(c.needle_holder.rotation_deg[i]);
    }
    const PidTriple* sets[3] = {&c.insertion_pid.tilt, &c.insertion_pid.lateral,
                                &c.insertion_pid.depth};
    for (std::size_t r = 0; r < 3; ++r) {
        pid_[r][0]->setValue(sets[r]->kp);
        pid_[r][1]->setValue(sets[r]->ki);
        pid_[r][2]->setValue(sets[r]->kd);
    }
    omega_ref_->setValue(c.duty_cycle.omega_ref_deg_s);
    delta_s_->setValue(c.duty_cycle.delta_s_mm);
    rate_->setValue(c.control_loop.rate_hz);
    wake_limit_->setValue(c.control_loop.max_wake_latency_ms);
    max_speed_->setValue(c.limits.max_insertion_speed_mm_s);
    max_spin_->setValue(c.limits.max_spin_deg_s);
    max_depth_->setValue(c.limits.max_depth_mm);
    following_->setValue(c.limits.following_error_deg);
}

RigConfig SettingsDialog::edited() const {
    RigConfig c = loaded_;
    c.camera.source = static_cast<CameraSource>(camera_source_->currentIndex());
    c.camera.device = camera_device_->text().trimmed().toStdString();
    c.camera.video_file = camera_video_->text().trimmed().toStdString();
    c.camera.width = camera_width_->value();
    c.camera.height = camera_height_->value();
    c.camera.fps = camera_fps_->value();
    c.camera.latency_ms = camera_latency_->value();
    c.camera.calibration_file = camera_calibration_->text().trimmed().toStdString();
    c.camera.tip_tracking = static_cast<TipTracking>(tracking_->currentIndex());
    c.camera.stall_policy = static_cast<CameraStallPolicy>(stall_policy_->currentIndex());
    c.robot.backend = static_cast<RobotBackend>(backend_->currentIndex());
    c.robot.controller_address = address_->text().trimmed().toStdString();
    c.robot.controller_token_file = token_file_->text().trimmed().toStdString();
    c.slicer.listen = slicer_listen_->text().trimmed().toStdString();
    c.robot.simulation_speed = sim_speed_->value();
    c.robot.plugin = plugin_->text().trimmed().toStdString();
    c.robot.plugin_options = plugin_options_->text().toStdString();
    c.robot.arm.arm = arm_->currentText().toStdString();
    c.robot.arm.urdf_path = urdf_->text().trimmed().toStdString();
    c.needle.bevel_roll_deg = bevel_roll_->value();
    for (std::size_t i = 0; i < 3; ++i) {
        c.needle_holder.translation_mm[i] = tool_translation_[i]->value();
        c.needle_holder.rotation_deg[i] = tool_rotation_[i]->value();
    }
    PidTriple* sets[3] = {&c.insertion_pid.tilt, &c.insertion_pid.lateral, &c.insertion_pid.depth};
    for (std::size_t r = 0; r < 3; ++r) {
        sets[r]->kp = pid_[r][0]->value();
        sets[r]->ki = pid_[r][1]->value();
        sets[r]->kd = pid_[r][2]->value();
    }
    c.duty_cycle.omega_ref_deg_s = omega_ref_->value();
    c.duty_cycle.delta_s_mm = delta_s_->value();
    c.control_loop.rate_hz = rate_->value();
    c.control_loop.max_wake_latency_ms = wake_limit_->value();
    c.limits.max_insertion_speed_mm_s = max_speed_->value();
    c.limits.max_spin_deg_s = max_spin_->value();
    c.limits.max_depth_mm = max_depth_->value();
    c.limits.following_error_deg = following_->value();
    return c;
}

bool SettingsDialog::validate(RigConfig& out, QString& error) const {
    try {
        out = parseRigConfig(writeRigConfig(edited()), "settings");
        error.clear();
        return true;
    } catch (const RigConfigError& e) {
        error = QString::fromStdString(e.what());
        return false;
    }
}

QString SettingsDialog::errorText() const {
    return error_->text();
}

bool SettingsDialog::applyTo(const QString& path) {
    RigConfig config;
    QString error;
    if (!validate(config, error)) {
        error_->setText(error);
        return false;
    }
    if (!path.isEmpty()) {
        QSaveFile file(path);
        const std::string text = writeRigConfig(config);
        if (!file.open(QIODevice::WriteOnly) ||
            file.write(text.data(), static_cast<qint64>(text.size())) < 0 || !file.commit()) {
            error_->setText(tr("%1: cannot be written (%2)").arg(path, file.errorString()));
            return false;
        }
    }
    error_->clear();
    emit applied(config, path);
    return true;
}

}  // namespace needlesteer::console
