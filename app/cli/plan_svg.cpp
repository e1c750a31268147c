#include "app/cli/plan_svg.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/geometry/polygon.h"

namespace needlesteer::cli {
namespace {

std::string num(double v) {
    std::ostringstream s;
    s.precision(6);
    s << (std::abs(v) < 1e-9 ? 0.0 : v);
    return s.str();
}

std::string point(const Eigen::Vector2d& p) {
    return num(p.x()) + " " + num(p.y());
}

// SVG path data of an arc as a polyline through points every `step_mm` (exact poses from
// Arc::pointAt): every SVG renderer draws that alike, which is not true of elliptical arcs.
std::string arcPath(const Arc& arc, double step_mm) {
    std::string d = "M " + point(arc.start.position);
    const int pieces = std::max(1, static_cast<int>(std::ceil(arc.length / step_mm)));
    const bool straight = std::abs(arc.sweep()) < 1e-6;
    for (int i = straight ? pieces : 1; i <= pieces; ++i) {
        d += " L " + point(arc.pointAt(arc.length * i / pieces).position);
    }
    return d;
}

std::string polygonPoints(const Polygon& polygon) {
    std::string out;
    for (const auto& v : polygon.vertices) {
        out += (out.empty() ? "" : " ") + num(v.x()) + "," + num(v.y());
    }
    return out;
}

std::string escape(const std::string& text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '&':
                out += "&amp;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

}  // namespace

std::string renderPlanSvg(const PlanningProblem& problem, const std::vector<Arc>& path,
                          const std::vector<Arc>& tree, const std::string& caption) {
    const BoundingBox box = boundingBox(problem.workspace.polygon).inflated(6.0);
    const Eigen::Vector2d size = box.max - box.min;
    const double margin = problem.safety_margin_mm;
    std::ostringstream s;
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(4 * size.x()) << "\" height=\""
      << num(4 * size.y() + 40) << "\" viewBox=\"" << num(box.min.x()) << " "
      << num(box.min.y() - 10) << " " << num(size.x()) << " " << num(size.y() + 10) << "\">\n";
    s << "<rect x=\"" << num(box.min.x()) << "\" y=\"" << num(box.min.y() - 10) << "\" width=\""
      << num(size.x()) << "\" height=\"" << num(size.y() + 10)
      << "\" fill=\"white\" stroke=\"none\"/>\n";
    s << "<text x=\"" << num(box.min.x() + 2) << "\" y=\"" << num(box.min.y() - 3)
      << "\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"4\">" << escape(caption)
      << "</text>\n";
    s << "<polygon points=\"" << polygonPoints(problem.workspace.polygon)
      << "\" fill=\"#f4f1ea\" stroke=\"#555\" stroke-width=\"0.4\"/>\n";
    for (const Obstacle& o : problem.obstacles) {
        // The margin as a translucent band around the obstacle, then the obstacle itself.
        if (const auto* c = std::get_if<Circle>(&o.shape)) {
            if (margin > 0.0) {
                s << "<circle cx=\"" << num(c->center.x()) << "\" cy=\"" << num(c->center.y())
                  << "\" r=\"" << num(c->radius + margin)
                  << "\" fill=\"#d9534f\" fill-opacity=\"0.15\" stroke=\"none\"/>\n";
            }
            s << "<circle cx=\"" << num(c->center.x()) << "\" cy=\"" << num(c->center.y())
              << "\" r=\"" << num(c->radius)
              << "\" fill=\"#d9534f\" fill-opacity=\"0.7\" stroke=\"none\"/>\n";
        } else {
            const std::string pts = polygonPoints(std::get<Polygon>(o.shape));
            if (margin > 0.0) {
                s << "<polygon points=\"" << pts
                  << "\" fill=\"none\" stroke=\"#d9534f\" stroke-opacity=\"0.15\" "
                     "stroke-linejoin=\"round\" stroke-width=\""
                  << num(2 * margin) << "\"/>\n";
            }
            s << "<polygon points=\"" << pts
              << "\" fill=\"#d9534f\" fill-opacity=\"0.7\" stroke=\"none\"/>\n";
        }
    }
    for (const Arc& edge : tree) {
        s << "<path d=\"" << arcPath(edge, 2.0)
          << "\" fill=\"none\" stroke=\"#999\" stroke-width=\"0.15\"/>\n";
    }
    for (const Arc& a : path) {
        s << "<path d=\"" << arcPath(a, 0.5)
          << "\" fill=\"none\" stroke=\"#1f5fbf\" stroke-width=\"0.8\" "
             "stroke-linecap=\"round\"/>\n";
    }
    for (std::size_t i = 1; i < path.size(); ++i) {  // duty-cycle changes
        s << "<circle cx=\"" << num(path[i].start.position.x()) << "\" cy=\""
          << num(path[i].start.position.y()) << "\" r=\"0.9\" fill=\"#1f5fbf\" stroke=\"none\"/>\n";
    }
    const Target& t = problem.target;
    s << "<circle cx=\"" << num(t.position.x()) << "\" cy=\"" << num(t.position.y()) << "\" r=\""
      << num(t.radius_mm) << "\" fill=\"#2e9e4f\" fill-opacity=\"0.3\" stroke=\"#2e9e4f\" "
      << "stroke-width=\"0.3\"/>\n";
    const Eigen::Vector2d p0 = problem.start.position;
    const Eigen::Vector2d tip = p0 + 8.0 * problem.start.heading();
    s << "<line x1=\"" << num(p0.x()) << "\" y1=\"" << num(p0.y()) << "\" x2=\"" << num(tip.x())
      << "\" y2=\"" << num(tip.y()) << "\" stroke=\"#222\" stroke-width=\"0.6\"/>\n";
    s << "<circle cx=\"" << num(p0.x()) << "\" cy=\"" << num(p0.y())
      << "\" r=\"1.2\" fill=\"#222\" stroke=\"none\"/>\n";
    s << "</svg>\n";
    return s.str();
}

}  // namespace needlesteer::cli
