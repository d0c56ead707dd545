#include "studies/report_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"
#include "lib/core/units.hpp"
#include "studies/html_report.hpp"

namespace caliber {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string tick_text(double v, double step) {
  if (std::abs(v) < 1e-9 * step) v = 0.0;  // no "-0" or 1e-13 at the origin
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

struct Range {
  double lo = INFINITY, hi = -INFINITY;
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  double span() const { return hi - lo; }
  // 5 % room each side; an empty or zero range becomes +-1 about its value.
  void pad() {
    if (!(lo <= hi)) lo = hi = 0.0;
    if (span() <= 0.0) {
      const double d = std::max(1.0, std::abs(lo) * 0.1);
      lo -= d;
      hi += d;
      return;
    }
    const double d = 0.05 * span();
    lo -= d;
    hi += d;
  }
  void widen_to(double span_wanted) {
    const double extra = 0.5 * (span_wanted - span());
    if (extra > 0) {
      lo -= extra;
      hi += extra;
    }
  }
};

void draw_mark(std::ostringstream& s, const SvgPanel::Mark& m, double cx, double cy) {
  if (m.shape == "triangle") {
    s << "<polygon fill=\"" << m.colour << "\" points=\"" << num(cx) << "," << num(cy - 7) << " "
      << num(cx - 6) << "," << num(cy + 5) << " " << num(cx + 6) << "," << num(cy + 5) << "\"/>\n";
  } else if (m.shape == "cross") {
    s << "<path stroke=\"" << m.colour << "\" stroke-width=\"2.5\" d=\"M" << num(cx - 6) << ","
      << num(cy - 6) << " L" << num(cx + 6) << "," << num(cy + 6) << " M" << num(cx - 6) << ","
      << num(cy + 6) << " L" << num(cx + 6) << "," << num(cy - 6) << "\"/>\n";
  } else {
    s << "<circle cx=\"" << num(cx) << "\" cy=\"" << num(cy) << "\" r=\"5\" fill=\"" << m.colour
      << "\"/>\n";
  }
}

void draw_panel(std::ostringstream& s, const SvgPanel& p, int id, double x0, double width,
                double height) {
  // Plot area inside the panel: room for tick labels left and below, the title above.
  const double left = x0 + 64, right = x0 + width - 16, top = 34, bottom = height - 46;
  const double pw = right - left, ph = bottom - top;
  Range xr, yr;
  for (const SvgPanel::Line& l : p.lines) {
    for (const Eigen::Vector2d& q : l.points) {
      if (!q.allFinite()) continue;
      xr.add(q.x());
      yr.add(q.y());
    }
  }
  for (const Eigen::Vector2d& q : p.dots) {
    if (!q.allFinite()) continue;
    xr.add(q.x());
    yr.add(q.y());
  }
  for (const SvgPanel::Mark& m : p.marks) {
    xr.add(m.at.x());
    yr.add(m.at.y());
  }
  xr.pad();
  yr.pad();
  if (p.equal_aspect) {
    // The same metres per pixel on both axes: the narrower range grows about its middle.
    const double scale = std::max(xr.span() / pw, yr.span() / ph);
    xr.widen_to(scale * pw);
    yr.widen_to(scale * ph);
  }
  auto X = [&](double x) { return left + (x - xr.lo) / xr.span() * pw; };
  auto Y = [&](double y) {
    const double f = (y - yr.lo) / yr.span();
    return p.y_down ? top + f * ph : bottom - f * ph;
  };
  s << "<g>\n<rect x=\"" << num(left) << "\" y=\"" << num(top) << "\" width=\"" << num(pw)
    << "\" height=\"" << num(ph) << "\" fill=\"#fff\" stroke=\"#444\"/>\n";
  // Ticks and grid.
  const double xs = nice_tick_step(xr.span()), ys = nice_tick_step(yr.span());
  for (double v = std::ceil(xr.lo / xs) * xs; v <= xr.hi; v += xs) {
    s << "<line x1=\"" << num(X(v)) << "\" y1=\"" << num(top) << "\" x2=\"" << num(X(v))
      << "\" y2=\"" << num(bottom) << "\" stroke=\"#ddd\"/>\n<text x=\"" << num(X(v)) << "\" y=\""
      << num(bottom + 16) << "\" text-anchor=\"middle\">" << tick_text(v, xs) << "</text>\n";
  }
  for (double v = std::ceil(yr.lo / ys) * ys; v <= yr.hi; v += ys) {
    s << "<line x1=\"" << num(left) << "\" y1=\"" << num(Y(v)) << "\" x2=\"" << num(right)
      << "\" y2=\"" << num(Y(v)) << "\" stroke=\"#ddd\"/>\n<text x=\"" << num(left - 5) << "\" y=\""
      << num(Y(v) + 4) << "\" text-anchor=\"end\">" << tick_text(v, ys) << "</text>\n";
  }
  s << "<text x=\"" << num(left + pw / 2) << "\" y=\"" << num(height - 10)
    << "\" text-anchor=\"middle\">" << html_escape(p.x_label) << "</text>\n<text x=\""
    << num(x0 + 14) << "\" y=\"" << num(top + ph / 2)
    << "\" text-anchor=\"middle\" transform=\"rotate(-90 " << num(x0 + 14) << " "
    << num(top + ph / 2) << ")\">" << html_escape(p.y_label) << "</text>\n<text x=\""
    << num(left + pw / 2) << "\" y=\"20\" text-anchor=\"middle\" "
    << "font-weight=\"bold\">" << html_escape(p.title) << "</text>\n";
  // The data, clipped to the plot area.
  s << "<clipPath id=\"c" << id << "\"><rect x=\"" << num(left) << "\" y=\"" << num(top)
    << "\" width=\"" << num(pw) << "\" height=\"" << num(ph)
    << "\"/></clipPath>\n<g clip-path=\"url(#c" << id << ")\">\n";
  for (const Eigen::Vector2d& q : p.dots) {
    if (!q.allFinite()) continue;
    s << "<circle cx=\"" << num(X(q.x())) << "\" cy=\"" << num(Y(q.y())) << "\" r=\"1.5\" fill=\""
      << p.dot_colour << "\" fill-opacity=\"0.5\"/>\n";
  }
  for (const SvgPanel::Line& l : p.lines) {
    s << "<" << (l.closed ? "polygon" : "polyline") << " fill=\"none\" stroke=\"" << l.colour
      << "\" stroke-width=\"" << num(l.width) << "\""
      << (l.dashed ? " stroke-dasharray=\"6 4\"" : "") << " points=\"";
    for (const Eigen::Vector2d& q : l.points) {
      if (q.allFinite()) s << num(X(q.x())) << "," << num(Y(q.y())) << " ";
    }
    s << "\"/>\n";
  }
  for (const SvgPanel::Mark& m : p.marks) draw_mark(s, m, X(m.at.x()), Y(m.at.y()));
  s << "</g>\n";
  // The legend, in the corner of the plot area where it hides the fewest points, on a white
  // ground.
  std::size_t entries = 0, longest = 0;
  for (const SvgPanel::Line& l : p.lines) {
    entries += !l.label.empty();
    longest = std::max(longest, l.label.size());
  }
  for (const SvgPanel::Mark& m : p.marks) {
    entries += !m.label.empty();
    longest = std::max(longest, m.label.size());
  }
  if (entries == 0) {
    s << "</g>\n";
    return;
  }
  const double bw = 44 + 6.6 * static_cast<double>(longest),
               bh = 8 + 16.0 * static_cast<double>(entries);
  double bx = left + 6, by = top + 6;
  long fewest = -1;
  for (const auto& [cx, cy] :
       {std::pair{left + 6, top + 6}, std::pair{right - 6 - bw, top + 6},
        std::pair{left + 6, bottom - 6 - bh}, std::pair{right - 6 - bw, bottom - 6 - bh}}) {
    long hidden = 0;
    auto in = [&](const Eigen::Vector2d& q) {
      const double x = X(q.x()), y = Y(q.y());
      hidden += x >= cx && x <= cx + bw && y >= cy && y <= cy + bh;
    };
    for (const SvgPanel::Line& l : p.lines) std::for_each(l.points.begin(), l.points.end(), in);
    std::for_each(p.dots.begin(), p.dots.end(), in);
    for (const SvgPanel::Mark& m : p.marks) {  // a mark hidden counts as many points
      const long before = hidden;
      in(m.at);
      hidden += 50 * (hidden - before);
    }
    if (fewest < 0 || hidden < fewest) {
      fewest = hidden;
      bx = cx;
      by = cy;
    }
  }
  s << "<rect x=\"" << num(bx) << "\" y=\"" << num(by) << "\" width=\"" << num(bw) << "\" height=\""
    << num(bh) << "\" fill=\"#fff\" fill-opacity=\"0.85\" stroke=\"#bbb\"/>\n";
  double ly = by + 18;
  for (const SvgPanel::Line& l : p.lines) {
    if (l.label.empty()) continue;
    s << "<line x1=\"" << num(bx + 8) << "\" y1=\"" << num(ly - 4) << "\" x2=\"" << num(bx + 32)
      << "\" y2=\"" << num(ly - 4) << "\" stroke=\"" << l.colour << "\" stroke-width=\"3\""
      << (l.dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>\n";
    s << "<text x=\"" << num(bx + 38) << "\" y=\"" << num(ly) << "\">" << html_escape(l.label)
      << "</text>\n";
    ly += 16;
  }
  for (const SvgPanel::Mark& m : p.marks) {
    if (m.label.empty()) continue;
    draw_mark(s, m, bx + 20, ly - 4);
    s << "<text x=\"" << num(bx + 38) << "\" y=\"" << num(ly) << "\">" << html_escape(m.label)
      << "</text>\n";
    ly += 16;
  }
  s << "</g>\n";
}

// The maps' vertical axis: y to the right of the rail direction, drawn downward (seen from above).
const char* const kCrossRange = "right of the rail direction [m], seen from above";

}  // namespace

double nice_tick_step(double span, int ticks) {
  if (!(span > 0.0) || !std::isfinite(span)) return 1.0;
  const double raw = span / std::max(ticks, 1);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / p;
  return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * p;
}

std::string svg_figure(const std::vector<SvgPanel>& panels, int width, int height) {
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" viewBox=\"0 0 " << width << " " << height
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  const double w = static_cast<double>(width) / std::max<std::size_t>(panels.size(), 1);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    draw_panel(s, panels[i], static_cast<int>(i), w * static_cast<double>(i), w, height);
  }
  s << "</svg>\n";
  return s.str();
}

double sigma_ellipse_probability(double k) { return 1.0 - std::exp(-0.5 * k * k); }

std::string trajectory_svg(const std::vector<Trajectory6DSample>& trajectory) {
  if (trajectory.empty()) return "";
  SvgPanel side, ground;
  side.title = "altitude over downrange";
  side.x_label = "downrange [m]";
  side.y_label = "altitude above the site [m]";
  ground.title = "ground track of the ascent";
  ground.x_label = "downrange [m]";
  ground.y_label = kCrossRange;
  ground.equal_aspect = ground.y_down = true;
  SvgPanel::Line a, g;
  a.label = "6DOF";
  g.label = "6DOF";
  std::size_t top = 0;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const Eigen::Vector3d& r = trajectory[i].position;  // launch frame, Z down
    a.points.emplace_back(r.x(), -r.z());
    g.points.emplace_back(r.x(), r.y());
    if (-r.z() > -trajectory[top].position.z()) top = i;
  }
  const Eigen::Vector3d& ap = trajectory[top].position;
  const std::string apogee = "apogee " + std::to_string(std::lround(-ap.z())) + " m at " +
                             std::to_string(std::lround(std::hypot(ap.x(), ap.y()))) +
                             " m from the site";
  side.lines.push_back(std::move(a));
  ground.lines.push_back(std::move(g));
  for (SvgPanel* p : {&side, &ground}) {
    p->marks.push_back({Eigen::Vector2d(0.0, 0.0), "#2a9d2a", "launch point", "triangle"});
  }
  side.marks.push_back({Eigen::Vector2d(ap.x(), -ap.z()), "#d62728", apogee, "circle"});
  ground.marks.push_back({Eigen::Vector2d(ap.x(), ap.y()), "#d62728", "apogee", "circle"});
  return svg_figure({side, ground}, 1000, 440);
}

std::string landing_svg(const std::vector<Eigen::Vector2d>& points,
                        const LandingDispersion& dispersion, std::optional<double> landing_radius,
                        std::size_t max_dots) {
  SvgPanel p;
  p.title = "landing points of the Monte Carlo (" + std::to_string(dispersion.count) + " landed)";
  p.x_label = "downrange [m]";
  p.y_label = kCrossRange;
  p.equal_aspect = p.y_down = true;
  p.dots.assign(points.begin(),
                points.begin() + static_cast<std::ptrdiff_t>(std::min(points.size(), max_dots)));
  static const char* colours[] = {"#d62728", "#ff7f0e", "#9467bd"};
  for (int k = 1; k <= 3; ++k) {
    const double probability = sigma_ellipse_probability(k);
    try {
      const DispersionEllipse e =
          dispersion_ellipse(dispersion.mean, dispersion.covariance, probability);
      SvgPanel::Line l;
      l.points = e.outline(90);
      l.closed = true;
      l.colour = colours[k - 1];
      l.label = std::to_string(k) + " sigma (" + format_fixed("%.1f", 100 * probability) + " %)";
      p.lines.push_back(std::move(l));
    } catch (const InputError&) {
      // A degenerate covariance (e.g. every sample landed on one point): no ellipse to draw.
    }
  }
  if (landing_radius) {
    SvgPanel::Line c;
    for (int i = 0; i < 120; ++i) {
      const double t = 2.0 * kPi * i / 120;
      c.points.emplace_back(*landing_radius * std::cos(t), *landing_radius * std::sin(t));
    }
    c.closed = true;
    c.dashed = true;
    c.colour = "#2a9d2a";
    c.label = "required landing radius " + std::to_string(std::lround(*landing_radius)) + " m";
    p.lines.push_back(std::move(c));
  }
  p.marks.push_back({Eigen::Vector2d(0.0, 0.0), "#2a9d2a", "launch site", "triangle"});
  p.marks.push_back({dispersion.mean, "#000", "mean landing point", "cross"});
  return svg_figure({p}, 760, 600);
}

}  // namespace caliber
