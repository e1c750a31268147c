#include "app/cli/result_plot.h"

#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <memory>
#include <variant>

namespace needlesteer::sim {

namespace {

constexpr int kWidth = 1200;
constexpr int kHeight = 640;
constexpr int kMargin = 40;

// Plane millimetres to pixels of the left panel, y down as in the camera image.
struct PlaneMap {
    double scale = 1.0;
    QPointF origin;
    Eigen::Vector2d lo{0.0, 0.0};
    QPointF operator()(const Eigen::Vector2d& p) const {
        return origin + QPointF((p.x() - lo.x()) * scale, (p.y() - lo.y()) * scale);
    }
};

void drawObstacle(QPainter& painter, const PlaneMap& map, const Obstacle& o) {
    if (const auto* c = std::get_if<Circle>(&o.shape)) {
        const double r = c->radius * map.scale;
        painter.drawEllipse(map(c->center), r, r);
    } else if (const auto* poly = std::get_if<Polygon>(&o.shape)) {
        QPolygonF shape;
        for (const auto& v : poly->vertices) {
            shape << map(v);
        }
        painter.drawPolygon(shape);
    }
}

QColor modeColor(FeedbackMode mode) {
    switch (mode) {
        case FeedbackMode::None:
            return QColor(200, 60, 50);
        case FeedbackMode::Operator:
            return QColor(220, 140, 20);
        case FeedbackMode::Tracking:
            return QColor(30, 120, 200);
    }
    return Qt::black;
}

void drawPlane(QPainter& painter, const QRectF& area, const Scenario& scenario, FeedbackMode mode,
               const std::vector<SimulationResult>& runs) {
    Eigen::Vector2d lo = scenario.workspace.polygon.vertices.front();
    Eigen::Vector2d hi = lo;
    for (const auto& v : scenario.workspace.polygon.vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    PlaneMap map;
    map.lo = lo;
    map.scale = std::min(area.width() / (hi.x() - lo.x()), area.height() / (hi.y() - lo.y()));
    map.origin = area.topLeft();

    QPolygonF workspace;
    for (const auto& v : scenario.workspace.polygon.vertices) {
        workspace << map(v);
    }
    painter.setPen(QPen(QColor(90, 90, 90), 1.5));
    painter.setBrush(QColor(250, 246, 238));
    painter.drawPolygon(workspace);

    painter.setPen(QPen(QColor(110, 110, 110), 1.0));
    painter.setBrush(QColor(170, 170, 170));
    for (const Obstacle& o : scenario.obstacles) {
        drawObstacle(painter, map, o);
    }
    Eigen::Vector2d target = scenario.target.position;
    if (scenario.simulation) {
        for (const ScenarioEvent& e : scenario.simulation->events) {
            if (const auto* added = std::get_if<Obstacle>(&e.action)) {
                painter.setPen(QPen(QColor(200, 110, 30), 1.0, Qt::DashLine));
                painter.setBrush(QColor(240, 190, 130, 160));
                drawObstacle(painter, map, *added);
            } else if (const auto* moved = std::get_if<Eigen::Vector2d>(&e.action)) {
                painter.setPen(QPen(QColor(200, 40, 40), 1.0, Qt::DotLine));
                painter.setBrush(Qt::NoBrush);
                painter.drawLine(map(target), map(*moved));
                painter.drawEllipse(map(target), 4.0, 4.0);
                target = *moved;
            }
        }
    }
    // The first run's plans, earlier ones fainter; then every run's true path.
    if (!runs.empty()) {
        const auto& plans = runs.front().plans;
        for (std::size_t i = 0; i < plans.size(); ++i) {
            const int alpha = static_cast<int>(40 + 160 * (i + 1) / plans.size());
            painter.setPen(QPen(QColor(60, 160, 90, alpha), 1.2, Qt::DashLine));
            QPainterPath path;
            for (std::size_t k = 0; k < plans[i].size(); ++k) {
                k == 0 ? path.moveTo(map(plans[i][k])) : path.lineTo(map(plans[i][k]));
            }
            painter.setBrush(Qt::NoBrush);
            painter.drawPath(path);
        }
    }
    QColor color = modeColor(mode);
    color.setAlpha(runs.size() > 1 ? 110 : 255);
    painter.setPen(QPen(color, 1.3));
    painter.setBrush(Qt::NoBrush);
    for (const SimulationResult& r : runs) {
        QPainterPath path;
        for (std::size_t k = 0; k < r.trace.size(); ++k) {
            const QPointF p = map(r.trace[k].true_tip);
            k == 0 ? path.moveTo(p) : path.lineTo(p);
        }
        painter.drawPath(path);
    }
    painter.setPen(QPen(QColor(200, 40, 40), 1.5));
    const double r = std::max(3.0, scenario.target.radius_mm * map.scale);
    painter.drawEllipse(map(target), r, r);
    painter.drawLine(map(target) + QPointF(-r - 4, 0), map(target) + QPointF(r + 4, 0));
    painter.drawLine(map(target) + QPointF(0, -r - 4), map(target) + QPointF(0, r + 4));
    painter.setPen(QPen(QColor(40, 40, 40), 1.0));
    painter.drawText(area.bottomLeft() + QPointF(0, 22),
                     QString("plane, %1 x %2 mm: true tip paths (%3 runs), first run's plans "
                             "dashed green")
                         .arg(hi.x() - lo.x())
                         .arg(hi.y() - lo.y())
                         .arg(runs.size()));
}

void drawErrorPlot(QPainter& painter, const QRectF& area, FeedbackMode mode,
                   const std::vector<SimulationResult>& runs) {
    double max_depth = 1.0;
    for (const SimulationResult& r : runs) {
        if (!r.trace.empty()) {
            max_depth = std::max(max_depth, r.trace.back().depth_mm);
        }
    }
    // Log scale of the error: from 0.1 mm to the largest, as the end matters most.
    double max_error = 1.0;
    for (const SimulationResult& r : runs) {
        for (const auto& p : r.trace) {
            max_error = std::max(max_error, p.error_to_target_mm);
        }
    }
    const double lo = std::log10(0.1);
    const double hi = std::log10(max_error * 1.2);
    const auto x = [&](double d) { return area.left() + area.width() * d / max_depth; };
    const auto y = [&](double e) {
        const double v = std::log10(std::max(0.1, e));
        return area.bottom() - area.height() * (v - lo) / (hi - lo);
    };
    painter.setPen(QPen(QColor(120, 120, 120), 1.0));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(area);
    for (double e : {0.1, 0.5, 1.0, 5.0, 10.0, 50.0, 100.0}) {
        if (e > max_error * 1.2) {
            break;
        }
        painter.setPen(QPen(QColor(220, 220, 220), 1.0));
        painter.drawLine(QPointF(area.left(), y(e)), QPointF(area.right(), y(e)));
        painter.setPen(QPen(QColor(80, 80, 80), 1.0));
        painter.drawText(QPointF(area.left() - 34, y(e) + 4), QString::number(e));
    }
    for (int d = 0; d <= static_cast<int>(max_depth); d += 20) {
        painter.drawText(QPointF(x(d) - 8, area.bottom() + 16), QString::number(d));
    }
    QColor color = modeColor(mode);
    color.setAlpha(runs.size() > 1 ? 110 : 255);
    painter.setPen(QPen(color, 1.2));
    for (const SimulationResult& r : runs) {
        QPainterPath path;
        for (std::size_t k = 0; k < r.trace.size(); ++k) {
            const QPointF p(x(r.trace[k].depth_mm), y(r.trace[k].error_to_target_mm));
            k == 0 ? path.moveTo(p) : path.lineTo(p);
        }
        painter.drawPath(path);
    }
    painter.setPen(QPen(QColor(40, 40, 40), 1.0));
    painter.drawText(area.bottomLeft() + QPointF(0, 34),
                     "true tip to target (mm, log scale) against insertion depth (mm)");
}

}  // namespace

bool plotRuns(const Scenario& scenario, FeedbackMode mode,
              const std::vector<SimulationResult>& runs, const std::string& png_path,
              std::string* error) {
    // Text needs a QGuiApplication; the commands run without a display, so offscreen.
    std::unique_ptr<QGuiApplication> app;
    if (QGuiApplication::instance() == nullptr) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        static int argc = 1;
        static char name[] = "needlesteer";
        static char* argv[] = {name, nullptr};
        app = std::make_unique<QGuiApplication>(argc, argv);
    }
    QImage image(kWidth, kHeight, QImage::Format_RGB32);
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        QFont font = painter.font();
        font.setPixelSize(13);
        painter.setFont(font);
        painter.setPen(QColor(20, 20, 20));
        painter.drawText(QPointF(kMargin, 24), QString("%1 -- feedback: %2 (simulation)")
                                                   .arg(QString::fromStdString(scenario.name))
                                                   .arg(toString(mode)));
        const QRectF plane(kMargin, 40, 520, kHeight - 100);
        drawPlane(painter, plane, scenario, mode, runs);
        const QRectF plot(kWidth / 2.0 + 60, 40, kWidth / 2.0 - 60 - kMargin, kHeight - 110);
        drawErrorPlot(painter, plot, mode, runs);
    }
    if (!image.save(QString::fromStdString(png_path), "PNG")) {
        *error = "cannot write the plot " + png_path + " (expected a writable .png path)";
        return false;
    }
    return true;
}

}  // namespace needlesteer::sim
