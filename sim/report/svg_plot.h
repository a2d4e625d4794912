#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sim/report/svg_scale.h"

namespace uavsim::sim {

// How a series is drawn. Colours and dash patterns are SVG attribute values chosen by
// the code, never by a scenario.
struct SeriesStyle {
  std::string stroke = "#1f77b4";
  double width_px = 1.5;
  std::string dash;  // stroke-dasharray; empty for a solid line
  std::string fill = "none";
  double opacity = 1.0;  // of the fill
};

enum class MarkerShape { kCircle, kCross, kDiamond };

// One chart as inline SVG: a plot area with a frame, grid, ticks and tick labels on
// both axes, axis labels (which carry the units), a title and a legend above the plot
// area. Data are given in data units; the domains are the data's extent, widened to
// whole tick steps, unless set. Every text (title, labels, legend, annotations) is
// escaped, so names from a scenario or a world are safe to pass. Non-finite data are
// left out: a line gets a gap, a polygon, line or text with such a coordinate is skipped.
class SvgPlot {
 public:
  // `id` must be unique in the page and made of letters, digits, '-' and '_' (it names
  // the clip path). Throws std::invalid_argument otherwise or for a size under 200 x 120.
  SvgPlot(std::string id, std::string title, std::string x_label, std::string y_label,
          double width_px = 1200, double height_px = 320);

  void setXDomain(double lo, double hi);
  void setYDomain(double lo, double hi);
  // Widens the automatic y domain so that it contains `y` (e.g. 0, or a threshold).
  void includeY(double y);
  // The same metres per pixel on both axes (a map); the shorter domain is widened.
  void setEqualAspect(bool equal) { equal_aspect_ = equal; }

  // Legend entries are listed once per distinct name, in the order first added; an
  // empty name adds nothing to the legend.
  void addLine(const std::string& legend, const std::vector<double>& x,
               const std::vector<double>& y, const SeriesStyle& style);
  void addPolygon(const std::string& legend, const std::vector<Eigen::Vector2d>& points,
                  const SeriesStyle& style);
  // Axis-aligned rectangles (x0, y0, x1, y1) drawn as one path.
  void addRects(const std::string& legend, const std::vector<Eigen::Vector4d>& rects,
                const SeriesStyle& style);
  // `titles`, when given (one per point), become tooltips.
  void addMarkers(const std::string& legend, const std::vector<double>& x,
                  const std::vector<double>& y, MarkerShape shape, double size_px,
                  const SeriesStyle& style, const std::vector<std::string>& titles = {});
  // A horizontal line across the plot area, labelled at its right end.
  void addHLine(double y, const std::string& label, const SeriesStyle& style);
  // A text placed at a data point, offset by (dx, dy) pixels.
  void addText(double x, double y, const std::string& text, const std::string& colour,
               double dx_px = 6, double dy_px = -6);
  // A histogram: counts[i] between edges[i] and edges[i + 1]. Throws unless
  // edges.size() == counts.size() + 1.
  void addBars(const std::string& legend, const std::vector<double>& edges,
               const std::vector<double>& counts, const SeriesStyle& style);

  // The scales render() draws with.
  LinearScale xScale() const { return layout().x; }
  LinearScale yScale() const { return layout().y; }

  std::string render() const;

 private:
  struct Line {
    std::vector<double> x, y;
  };
  struct Polygon {
    std::vector<Eigen::Vector2d> points;
  };
  struct Rects {
    std::vector<Eigen::Vector4d> rects;
  };
  struct Markers {
    std::vector<double> x, y;
    MarkerShape shape;
    double size_px;
    std::vector<std::string> titles;
  };
  struct HLine {
    double y;
    std::string label;
  };
  struct Text {
    double x, y;
    std::string text;
    double dx_px, dy_px;
  };
  struct Bars {
    std::vector<double> edges, counts;
  };
  using Shape = std::variant<Line, Polygon, Rects, Markers, HLine, Text, Bars>;
  struct Element {
    Shape shape;
    SeriesStyle style;
  };
  enum class Swatch { kLine, kArea, kMarker };
  struct LegendEntry {
    std::string name;
    SeriesStyle style;
    Swatch swatch;
    MarkerShape marker = MarkerShape::kCircle;
  };
  struct Layout {
    double left, right, top, bottom;  // plot area, pixels
    LinearScale x, y;
    std::vector<std::pair<double, double>> legend_xy;  // per legend entry
  };

  void addLegend(const std::string& name, const SeriesStyle& style, Swatch swatch,
                 MarkerShape marker = MarkerShape::kCircle);
  Layout layout() const;

  std::string id_, title_, x_label_, y_label_;
  double width_px_, height_px_;
  std::optional<std::pair<double, double>> x_domain_, y_domain_;
  std::vector<double> include_y_;
  bool equal_aspect_ = false;
  std::vector<Element> elements_;
  std::vector<LegendEntry> legend_;
};

}  // namespace uavsim::sim
