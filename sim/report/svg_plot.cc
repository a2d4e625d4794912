#include "sim/report/svg_plot.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace uavsim::sim {
namespace {

constexpr double kLeft_px = 66, kRight_px = 18, kBottom_px = 44, kTitle_px = 22, kLegendRow_px = 17,
                 kCharWidth_px = 6.6;

// Pixel coordinates to 0.1 px: finer than a screen shows, and short.
std::string px(double v) {
  char b[32];
  // printf's %.1f (to_chars' definition), at a fraction of its cost: a report draws ~10^5 points.
  const std::string s(b, std::to_chars(b, b + sizeof b, v, std::chars_format::fixed, 1).ptr);
  return s == "-0.0" ? "0.0" : s;
}

double legendEntryWidth(const std::string& name) { return 30 + kCharWidth_px * name.size() + 16; }

struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
};

// The automatic domain: the data's extent widened to whole tick steps.
std::pair<double, double> autoDomain(Extent e, int ticks) {
  if (e.empty()) return {0.0, 1.0};
  if (e.hi - e.lo <= 1e-12 * std::max(1.0, std::fabs(e.lo))) {
    // Constant data: widen around them, but not below zero when they are not (a speed).
    const double half = std::max(0.5, 0.1 * std::fabs(e.lo));
    e.lo = e.lo >= 0 ? std::max(0.0, e.lo - half) : e.lo - half;
    e.hi += half;
  }
  const double step = niceStep(e.lo, e.hi, ticks);
  return {std::floor(e.lo / step + 1e-9) * step, std::ceil(e.hi / step - 1e-9) * step};
}

std::string styleAttributes(const SeriesStyle& s) {
  std::string a = " stroke='" + escapeXml(s.stroke) + "' stroke-width='" +
                  formatNumber(s.width_px) + "' fill='" + escapeXml(s.fill) + "'";
  if (!s.dash.empty()) a += " stroke-dasharray='" + escapeXml(s.dash) + "'";
  if (s.opacity < 1.0) a += " fill-opacity='" + formatNumber(s.opacity, 3) + "'";
  return a;
}

std::string markerSvg(MarkerShape shape, double x, double y, double size, const SeriesStyle& s,
                      const std::string& title) {
  const std::string inner = title.empty() ? "" : "<title>" + escapeXml(title) + "</title>";
  const double h = size / 2;
  switch (shape) {
    case MarkerShape::kCircle:
      return "<circle cx='" + px(x) + "' cy='" + px(y) + "' r='" + px(h) + "'" +
             styleAttributes(s) + ">" + inner + "</circle>";
    case MarkerShape::kCross:
      return "<path d='M" + px(x - h) + " " + px(y - h) + "L" + px(x + h) + " " + px(y + h) + "M" +
             px(x - h) + " " + px(y + h) + "L" + px(x + h) + " " + px(y - h) + "'" +
             styleAttributes(s) + ">" + inner + "</path>";
    case MarkerShape::kDiamond:
      return "<path d='M" + px(x) + " " + px(y - h) + "L" + px(x + h) + " " + px(y) + "L" + px(x) +
             " " + px(y + h) + "L" + px(x - h) + " " + px(y) + "Z'" + styleAttributes(s) + ">" +
             inner + "</path>";
  }
  return "";
}

bool validId(const std::string& id) {
  if (id.empty()) return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
           c == '_';
  });
}

}  // namespace

SvgPlot::SvgPlot(std::string id, std::string title, std::string x_label, std::string y_label,
                 double width_px, double height_px)
    : id_(std::move(id)),
      title_(std::move(title)),
      x_label_(std::move(x_label)),
      y_label_(std::move(y_label)),
      width_px_(width_px),
      height_px_(height_px) {
  if (!validId(id_)) {
    throw std::invalid_argument("SvgPlot: id '" + id_ +
                                "' must be non-empty letters, digits, '-' or '_'");
  }
  if (!(width_px >= 200) || !(height_px >= 120)) {
    throw std::invalid_argument("SvgPlot: a plot needs at least 200 x 120 px, got " +
                                formatNumber(width_px) + " x " + formatNumber(height_px));
  }
}

void SvgPlot::setXDomain(double lo, double hi) {
  LinearScale(lo, hi, 0, 1);  // validates
  x_domain_ = {lo, hi};
}

void SvgPlot::setYDomain(double lo, double hi) {
  LinearScale(lo, hi, 0, 1);
  y_domain_ = {lo, hi};
}

void SvgPlot::includeY(double y) { include_y_.push_back(y); }

void SvgPlot::addLegend(const std::string& name, const SeriesStyle& style, Swatch swatch,
                        MarkerShape marker) {
  if (name.empty()) return;
  for (const LegendEntry& e : legend_) {
    if (e.name == name) return;
  }
  legend_.push_back({name, style, swatch, marker});
}

void SvgPlot::addLine(const std::string& legend, const std::vector<double>& x,
                      const std::vector<double>& y, const SeriesStyle& style) {
  if (x.size() != y.size()) {
    throw std::invalid_argument("SvgPlot::addLine: " + std::to_string(x.size()) + " x values and " +
                                std::to_string(y.size()) + " y values; give one y per x");
  }
  elements_.push_back({Line{x, y}, style});
  addLegend(legend, style, Swatch::kLine);
}

void SvgPlot::addPolygon(const std::string& legend, const std::vector<Eigen::Vector2d>& points,
                         const SeriesStyle& style) {
  // Non-finite data (a diverged flight) are left out, never written as "nan".
  for (const Eigen::Vector2d& p : points) {
    if (!p.allFinite()) return;
  }
  elements_.push_back({Polygon{points}, style});
  addLegend(legend, style, Swatch::kArea);
}

void SvgPlot::addRects(const std::string& legend, const std::vector<Eigen::Vector4d>& rects,
                       const SeriesStyle& style) {
  std::vector<Eigen::Vector4d> finite;
  for (const Eigen::Vector4d& r : rects) {
    if (r.allFinite()) finite.push_back(r);
  }
  elements_.push_back({Rects{finite}, style});
  addLegend(legend, style, Swatch::kArea);
}

void SvgPlot::addMarkers(const std::string& legend, const std::vector<double>& x,
                         const std::vector<double>& y, MarkerShape shape, double size_px,
                         const SeriesStyle& style, const std::vector<std::string>& titles) {
  if (x.size() != y.size() || (!titles.empty() && titles.size() != x.size())) {
    throw std::invalid_argument("SvgPlot::addMarkers: give one y (and one title, if any) per x");
  }
  elements_.push_back({Markers{x, y, shape, size_px, titles}, style});
  addLegend(legend, style, Swatch::kMarker, shape);
}

void SvgPlot::addHLine(double y, const std::string& label, const SeriesStyle& style) {
  if (!std::isfinite(y)) return;
  elements_.push_back({HLine{y, label}, style});
}

void SvgPlot::addText(double x, double y, const std::string& text, const std::string& colour,
                      double dx_px, double dy_px) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  SeriesStyle style;
  style.fill = colour;
  elements_.push_back({Text{x, y, text, dx_px, dy_px}, style});
}

void SvgPlot::addBars(const std::string& legend, const std::vector<double>& edges,
                      const std::vector<double>& counts, const SeriesStyle& style) {
  if (edges.size() != counts.size() + 1) {
    throw std::invalid_argument("SvgPlot::addBars: need one more edge than counts, got " +
                                std::to_string(edges.size()) + " edges and " +
                                std::to_string(counts.size()) + " counts");
  }
  elements_.push_back({Bars{edges, counts}, style});
  addLegend(legend, style, Swatch::kArea);
}

SvgPlot::Layout SvgPlot::layout() const {
  // Legend rows above the plot area, wrapped at its width.
  std::vector<std::pair<double, double>> legend_xy;
  const double legend_right = width_px_ - kRight_px;
  double lx = kLeft_px, ly = kTitle_px + 10;
  for (const LegendEntry& e : legend_) {
    const double w = legendEntryWidth(e.name);
    if (lx > kLeft_px && lx + w > legend_right) lx = kLeft_px, ly += kLegendRow_px;
    legend_xy.push_back({lx, ly});
    lx += w;
  }
  const double top = legend_.empty() ? kTitle_px + 8 : ly + 10;
  const double left = kLeft_px, right = width_px_ - kRight_px, bottom = height_px_ - kBottom_px;
  const int x_ticks = std::max(2, static_cast<int>((right - left) / 110));
  const int y_ticks = std::max(2, static_cast<int>((bottom - top) / 45));

  Extent ex, ey;
  for (const Element& element : elements_) {
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, Line> || std::is_same_v<T, Markers>) {
            for (double v : s.x) ex.add(v);
            for (double v : s.y) ey.add(v);
          } else if constexpr (std::is_same_v<T, Polygon>) {
            for (const Eigen::Vector2d& p : s.points) ex.add(p.x()), ey.add(p.y());
          } else if constexpr (std::is_same_v<T, Rects>) {
            for (const Eigen::Vector4d& r : s.rects) {
              ex.add(r[0]), ex.add(r[2]), ey.add(r[1]), ey.add(r[3]);
            }
          } else if constexpr (std::is_same_v<T, HLine>) {
            ey.add(s.y);
          } else if constexpr (std::is_same_v<T, Text>) {
            ex.add(s.x), ey.add(s.y);
          } else if constexpr (std::is_same_v<T, Bars>) {
            for (double v : s.edges) ex.add(v);
            for (double v : s.counts) ey.add(v);
            ey.add(0.0);
          }
        },
        element.shape);
  }
  for (double v : include_y_) ey.add(v);
  auto [x_lo, x_hi] = x_domain_ ? *x_domain_ : autoDomain(ex, x_ticks);
  auto [y_lo, y_hi] = y_domain_ ? *y_domain_ : autoDomain(ey, y_ticks);
  if (equal_aspect_) {
    const double per_px = std::max((x_hi - x_lo) / (right - left), (y_hi - y_lo) / (bottom - top));
    const double xc = 0.5 * (x_lo + x_hi), yc = 0.5 * (y_lo + y_hi);
    x_lo = xc - 0.5 * per_px * (right - left), x_hi = xc + 0.5 * per_px * (right - left);
    y_lo = yc - 0.5 * per_px * (bottom - top), y_hi = yc + 0.5 * per_px * (bottom - top);
  }
  return {left,
          right,
          top,
          bottom,
          LinearScale(x_lo, x_hi, left, right),
          LinearScale(y_lo, y_hi, bottom, top),
          legend_xy};
}

std::string SvgPlot::render() const {
  const Layout L = layout();
  const LinearScale& X = L.x;
  const LinearScale& Y = L.y;
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << px(width_px_) << "' height='"
    << px(height_px_) << "' viewBox='0 0 " << px(width_px_) << " " << px(height_px_)
    << "' font-family='sans-serif' font-size='12' role='img' class='plot' id='" << id_
    << "'><title>" << escapeXml(title_) << "</title><defs><clipPath id='" << id_
    << "-clip'><rect x='" << px(L.left) << "' y='" << px(L.top) << "' width='"
    << px(L.right - L.left) << "' height='" << px(L.bottom - L.top)
    << "'/></clipPath></defs><rect x='" << px(L.left) << "' y='" << px(L.top) << "' width='"
    << px(L.right - L.left) << "' height='" << px(L.bottom - L.top) << "' fill='#ffffff'/>";

  // Grid and ticks.
  const int x_ticks = std::max(2, static_cast<int>((L.right - L.left) / 110));
  const int y_ticks = std::max(2, static_cast<int>((L.bottom - L.top) / 45));
  const double x_step = niceStep(X.domainLo(), X.domainHi(), x_ticks);
  const double y_step = niceStep(Y.domainLo(), Y.domainHi(), y_ticks);
  s << "<g class='grid' stroke='#e3e3e3' stroke-width='1'>";
  for (double t : niceTicks(X.domainLo(), X.domainHi(), x_ticks)) {
    s << "<line x1='" << px(X(t)) << "' y1='" << px(L.top) << "' x2='" << px(X(t)) << "' y2='"
      << px(L.bottom) << "'/>";
  }
  for (double t : niceTicks(Y.domainLo(), Y.domainHi(), y_ticks)) {
    s << "<line x1='" << px(L.left) << "' y1='" << px(Y(t)) << "' x2='" << px(L.right) << "' y2='"
      << px(Y(t)) << "'/>";
  }
  s << "</g><g class='x-ticks' text-anchor='middle' fill='#333'>";
  for (double t : niceTicks(X.domainLo(), X.domainHi(), x_ticks)) {
    s << "<text x='" << px(X(t)) << "' y='" << px(L.bottom + 16) << "'>" << formatTick(t, x_step)
      << "</text>";
  }
  s << "</g><g class='y-ticks' text-anchor='end' fill='#333'>";
  for (double t : niceTicks(Y.domainLo(), Y.domainHi(), y_ticks)) {
    s << "<text x='" << px(L.left - 6) << "' y='" << px(Y(t) + 4) << "'>" << formatTick(t, y_step)
      << "</text>";
  }
  s << "</g>";

  // Data, clipped to the plot area.
  s << "<g clip-path='url(#" << id_ << "-clip)'>";
  std::ostringstream overlay;  // labels drawn over the frame, unclipped
  for (const Element& element : elements_) {
    const SeriesStyle& st = element.style;
    std::visit(
        [&](const auto& e) {
          using T = std::decay_t<decltype(e)>;
          if constexpr (std::is_same_v<T, Line>) {
            // A non-finite value lifts the pen: a gap, not a line to nowhere.
            std::string d;
            int in_subpath = 0;
            for (std::size_t i = 0; i < e.x.size(); ++i) {
              if (!std::isfinite(e.x[i]) || !std::isfinite(e.y[i])) {
                in_subpath = 0;
                continue;
              }
              d += in_subpath == 0 ? 'M' : in_subpath == 1 ? 'L' : ' ';
              d += px(X(e.x[i]));
              d += ' ';
              d += px(Y(e.y[i]));
              ++in_subpath;
            }
            if (!d.empty()) {
              s << "<path d='" << d << "'" << styleAttributes(st) << " stroke-linejoin='round'/>";
            }
          } else if constexpr (std::is_same_v<T, Polygon>) {
            if (e.points.empty()) return;
            s << "<polygon points='";
            for (const Eigen::Vector2d& p : e.points)
              s << px(X(p.x())) << "," << px(Y(p.y())) << " ";
            s << "'" << styleAttributes(st) << "/>";
          } else if constexpr (std::is_same_v<T, Rects>) {
            if (e.rects.empty()) return;
            s << "<path d='";
            for (const Eigen::Vector4d& r : e.rects) {
              s << "M" << px(X(r[0])) << " " << px(Y(r[1])) << "H" << px(X(r[2])) << "V"
                << px(Y(r[3])) << "H" << px(X(r[0])) << "Z";
            }
            s << "'" << styleAttributes(st) << "/>";
          } else if constexpr (std::is_same_v<T, Markers>) {
            for (std::size_t i = 0; i < e.x.size(); ++i) {
              if (!std::isfinite(e.x[i]) || !std::isfinite(e.y[i])) continue;
              s << markerSvg(e.shape, X(e.x[i]), Y(e.y[i]), e.size_px, st,
                             e.titles.empty() ? "" : e.titles[i]);
            }
          } else if constexpr (std::is_same_v<T, HLine>) {
            s << "<line x1='" << px(L.left) << "' y1='" << px(Y(e.y)) << "' x2='" << px(L.right)
              << "' y2='" << px(Y(e.y)) << "'" << styleAttributes(st) << "/>";
            if (!e.label.empty()) {
              overlay << "<text x='" << px(L.right - 4) << "' y='" << px(Y(e.y) - 4)
                      << "' text-anchor='end' fill='" << escapeXml(st.stroke) << "'>"
                      << escapeXml(e.label) << "</text>";
            }
          } else if constexpr (std::is_same_v<T, Text>) {
            const double x = X(e.x) + e.dx_px;
            const double y = std::clamp(Y(e.y) + e.dy_px, L.top + 12, L.bottom - 4);
            const bool right_half = x > 0.5 * (L.left + L.right);
            overlay << "<text x='" << px(right_half ? X(e.x) - e.dx_px : x) << "' y='" << px(y)
                    << "' text-anchor='" << (right_half ? "end" : "start") << "' fill='"
                    << escapeXml(st.fill) << "'>" << escapeXml(e.text) << "</text>";
          } else if constexpr (std::is_same_v<T, Bars>) {
            s << "<path d='";
            for (std::size_t i = 0; i < e.counts.size(); ++i) {
              if (!(e.counts[i] > 0)) continue;
              s << "M" << px(X(e.edges[i])) << " " << px(Y(0)) << "V" << px(Y(e.counts[i])) << "H"
                << px(X(e.edges[i + 1])) << "V" << px(Y(0)) << "Z";
            }
            s << "'" << styleAttributes(st) << "/>";
          }
        },
        element.shape);
  }
  s << "</g>" << overlay.str();

  // Frame, axis labels, title, legend.
  s << "<rect x='" << px(L.left) << "' y='" << px(L.top) << "' width='" << px(L.right - L.left)
    << "' height='" << px(L.bottom - L.top) << "' fill='none' stroke='#555'/>"
    << "<text class='x-label' x='" << px(0.5 * (L.left + L.right)) << "' y='" << px(height_px_ - 8)
    << "' text-anchor='middle'>" << escapeXml(x_label_) << "</text>"
    << "<text class='y-label' x='0' y='0' transform='translate(16 " << px(0.5 * (L.top + L.bottom))
    << ") rotate(-90)' text-anchor='middle'>" << escapeXml(y_label_)
    << "</text><text class='title' x='" << px(L.left)
    << "' y='16' font-size='14' font-weight='bold'>" << escapeXml(title_) << "</text>";
  s << "<g class='legend'>";
  for (std::size_t i = 0; i < legend_.size(); ++i) {
    const LegendEntry& e = legend_[i];
    const auto [lx, ly] = L.legend_xy[i];
    switch (e.swatch) {
      case Swatch::kLine: {
        SeriesStyle st = e.style;
        st.fill = "none";
        s << "<line x1='" << px(lx) << "' y1='" << px(ly - 4) << "' x2='" << px(lx + 24) << "' y2='"
          << px(ly - 4) << "'" << styleAttributes(st) << "/>";
        break;
      }
      case Swatch::kArea:
        s << "<rect x='" << px(lx + 4) << "' y='" << px(ly - 10) << "' width='16' height='11'"
          << styleAttributes(e.style) << "/>";
        break;
      case Swatch::kMarker:
        s << markerSvg(e.marker, lx + 12, ly - 4, 9, e.style, "");
        break;
    }
    s << "<text x='" << px(lx + 30) << "' y='" << px(ly) << "'>" << escapeXml(e.name) << "</text>";
  }
  s << "</g></svg>";
  return s.str();
}

}  // namespace uavsim::sim
