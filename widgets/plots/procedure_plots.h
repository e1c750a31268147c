#pragma once

#include <array>

#include <QWidget>

#include "core/control/telemetry.h"
#include "widgets/plots/strip_chart.h"

namespace needlesteer::widgets {

// Fig. 9 live: the desired duty-cycle reference and the spin omega commanded by the
// duty-cycle control, with a marker at every operator tip correction.
class DutyCyclePlot : public StripChart {
    Q_OBJECT

  public:
    explicit DutyCyclePlot(QWidget* parent = nullptr);

    void setOmegaRef(double omega_ref_deg_s);  // scales the omega axis
    void addTelemetry(const TelemetrySample& sample);
    void addCorrection(double t_s);

    static constexpr int kDutyCycle = 0;
    static constexpr int kOmega = 1;
};

// Fig. 10 live: the insertion control errors e = x_des - x of beta, x, y and nu, each on
// its own strip so that their different units stay readable.
class InsertionErrorPlots : public QWidget {
    Q_OBJECT

  public:
    explicit InsertionErrorPlots(QWidget* parent = nullptr);

    void addTelemetry(const TelemetrySample& sample);
    void refresh();
    void clear();
    const StripChart* strip(int i) const { return strips_[static_cast<std::size_t>(i)]; }

  private:
    std::array<StripChart*, 4> strips_{};
};

}  // namespace needlesteer::widgets
