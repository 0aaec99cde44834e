#include "report/fitness_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <cairo.h>

#include "render/cairo_canvas.h"
#include "render/picture_style.h"
#include "util/input_error.h"
#include "util/text_file.h"

namespace cgnp::report {
namespace {

// --- Drawing ----------------------------------------------------------------------------

constexpr Rgb kAxis{0.35, 0.35, 0.35};
constexpr Rgb kGrid{0.88, 0.88, 0.88};
constexpr Rgb kHillClimbingShade{0.96, 0.94, 0.86};
constexpr Rgb kBoundary{0.45, 0.3, 0.05};
constexpr Rgb kMax{0.12, 0.31, 0.85};
constexpr Rgb kMean{0.9, 0.45, 0.0};
constexpr Rgb kSeedMax{0.62, 0.7, 0.92};

struct Point {
  double x, y;
};

enum class Anchor { kStart, kMiddle, kEnd };

// What the plot is drawn with: the same calls make the PNG (cairo) and the SVG (text).
class Painter {
 public:
  virtual ~Painter() = default;
  virtual void Rect(double x, double y, double w, double h, const Rgb& fill) = 0;
  virtual void Line(Point a, Point b, const Rgb& color, double width, bool dashed) = 0;
  virtual void Polyline(const std::vector<Point>& points, const Rgb& color, double width, const std::string& name) = 0;
  virtual void Dots(const std::vector<Point>& points, const Rgb& color, double radius, const std::string& name) = 0;
  // Text on its baseline at (x, y), anchored there; `rotate_deg` turns it about that point
  // (-90: reading upwards).
  virtual void Text(double x, double y, const std::string& text, double size, Anchor anchor, bool bold,
                    const Rgb& color, double rotate_deg = 0) = 0;
  virtual double TextWidth(const std::string& text, double size) = 0;
};


class CairoPainter : public Painter {
 public:
  explicit CairoPainter(cairo_t* cr) : cr_(cr) {}

  void Rect(double x, double y, double w, double h, const Rgb& fill) override {
    SetColor(cr_, fill);
    cairo_rectangle(cr_, x, y, w, h);
    cairo_fill(cr_);
  }
  void Line(Point a, Point b, const Rgb& color, double width, bool dashed) override {
    SetColor(cr_, color);
    cairo_set_line_width(cr_, width);
    if (dashed) {
      const double dash[] = {6, 4};
      cairo_set_dash(cr_, dash, 2, 0);
    }
    cairo_move_to(cr_, a.x, a.y);
    cairo_line_to(cr_, b.x, b.y);
    cairo_stroke(cr_);
    cairo_set_dash(cr_, nullptr, 0, 0);
  }
  void Polyline(const std::vector<Point>& points, const Rgb& color, double width, const std::string&) override {
    if (points.empty()) return;
    SetColor(cr_, color);
    cairo_set_line_width(cr_, width);
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
    cairo_move_to(cr_, points[0].x, points[0].y);
    for (size_t i = 1; i < points.size(); ++i) cairo_line_to(cr_, points[i].x, points[i].y);
    cairo_stroke(cr_);
  }
  void Dots(const std::vector<Point>& points, const Rgb& color, double radius, const std::string&) override {
    SetColor(cr_, color);
    for (const Point& p : points) {
      cairo_new_sub_path(cr_);
      cairo_arc(cr_, p.x, p.y, radius, 0, 2 * M_PI);
    }
    cairo_fill(cr_);
  }
  void Text(double x, double y, const std::string& text, double size, Anchor anchor, bool bold, const Rgb& color,
            double rotate_deg) override {
    SetFont(cr_, size, bold);
    cairo_text_extents_t extents;
    cairo_text_extents(cr_, text.c_str(), &extents);
    const double shift = anchor == Anchor::kStart ? 0 : anchor == Anchor::kMiddle ? extents.x_advance / 2
                                                                                   : extents.x_advance;
    cairo_save(cr_);
    cairo_translate(cr_, x, y);
    cairo_rotate(cr_, rotate_deg * M_PI / 180);
    SetColor(cr_, color);
    cairo_move_to(cr_, -shift, 0);
    cairo_show_text(cr_, text.c_str());
    cairo_restore(cr_);
  }

  double TextWidth(const std::string& text, double size) override {
    SetFont(cr_, size);
    cairo_text_extents_t extents;
    cairo_text_extents(cr_, text.c_str(), &extents);
    return extents.x_advance;
  }

 private:
  cairo_t* cr_;
};

std::string Num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  return text;
}

std::string Color(const Rgb& c) {
  char text[16];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", static_cast<int>(std::lround(c.r * 255)),
                static_cast<int>(std::lround(c.g * 255)), static_cast<int>(std::lround(c.b * 255)));
  return text;
}

class SvgPainter : public Painter {
 public:
  explicit SvgPainter(std::string& out) : out_(out) {}

  void Rect(double x, double y, double w, double h, const Rgb& fill) override {
    out_ += "<rect x=\"" + Num(x) + "\" y=\"" + Num(y) + "\" width=\"" + Num(w) + "\" height=\"" + Num(h) +
            "\" fill=\"" + Color(fill) + "\"/>\n";
  }
  void Line(Point a, Point b, const Rgb& color, double width, bool dashed) override {
    out_ += "<line x1=\"" + Num(a.x) + "\" y1=\"" + Num(a.y) + "\" x2=\"" + Num(b.x) + "\" y2=\"" + Num(b.y) +
            "\" stroke=\"" + Color(color) + "\" stroke-width=\"" + Num(width) + "\"" +
            (dashed ? " stroke-dasharray=\"6 4\"" : "") + "/>\n";
  }
  void Polyline(const std::vector<Point>& points, const Rgb& color, double width, const std::string& name) override {
    out_ += "<polyline class=\"" + name + "\" fill=\"none\" stroke=\"" + Color(color) + "\" stroke-width=\"" +
            Num(width) + "\" stroke-linejoin=\"round\" stroke-linecap=\"round\" points=\"";
    for (size_t i = 0; i < points.size(); ++i) out_ += (i ? " " : "") + Num(points[i].x) + "," + Num(points[i].y);
    out_ += "\"/>\n";
  }
  void Dots(const std::vector<Point>& points, const Rgb& color, double radius, const std::string& name) override {
    out_ += "<g class=\"" + name + "-points\" fill=\"" + Color(color) + "\">\n";
    for (const Point& p : points)
      out_ += "<circle cx=\"" + Num(p.x) + "\" cy=\"" + Num(p.y) + "\" r=\"" + Num(radius) + "\"/>\n";
    out_ += "</g>\n";
  }
  void Text(double x, double y, const std::string& text, double size, Anchor anchor, bool bold, const Rgb& color,
            double rotate_deg) override {
    const char* anchors[] = {"start", "middle", "end"};
    out_ += "<text x=\"" + Num(x) + "\" y=\"" + Num(y) + "\" font-size=\"" + Num(size) + "\" text-anchor=\"" +
            anchors[static_cast<int>(anchor)] + "\" fill=\"" + Color(color) + "\"" +
            (bold ? " font-weight=\"bold\"" : "") +
            (rotate_deg != 0 ? " transform=\"rotate(" + Num(rotate_deg) + " " + Num(x) + " " + Num(y) + ")\"" : "") +
            ">" + XmlEscaped(text) + "</text>\n";
  }

  // The typeface (DejaVu Sans) averages about 0.6 em per character.
  double TextWidth(const std::string& text, double size) override { return 0.6 * size * text.size(); }

 private:
  std::string& out_;
};

// --- The plot ---------------------------------------------------------------------------

// Ticks at "nice" steps (1, 2, 5 x 10^k) covering [lo, hi], about `wanted` of them.
struct Ticks {
  double step;
  std::vector<double> values;
  int decimals;
};

Ticks NiceTicks(double lo, double hi, int wanted, bool integers) {
  const double raw = (hi - lo) / std::max(1, wanted);
  const double magnitude = std::pow(10, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  if (integers) step = std::max(1.0, std::round(step));
  Ticks ticks;
  ticks.step = step;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
    ticks.values.push_back(std::fabs(v) < step * 1e-9 ? 0 : v);
  ticks.decimals = 0;
  for (double s = step; ticks.decimals < 8 && std::fabs(s - std::round(s)) > 1e-9 * std::max(1.0, s);
       s *= 10)
    ++ticks.decimals;
  return ticks;
}

std::string TickLabel(double v, int decimals) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

constexpr double kLeft = 92, kRight = 28, kTop = 92, kBottom = 66;

void DrawPlot(Painter& p, const std::vector<GenerationRow>& rows, const FitnessPlot& plot) {
  const double W = kFitnessPlotWidth, H = kFitnessPlotHeight;
  const double x0 = kLeft, x1 = W - kRight, y0 = kTop, y1 = H - kBottom;   // the plot area
  p.Rect(0, 0, W, H, kPaper);
  p.Text(kLeft, 30, plot.title, 18, Anchor::kStart, true, kInk);

  // Domains.
  double g_first = rows.front().generation, g_last = rows.back().generation;
  double lo = rows.front().max, hi = rows.front().max;
  for (const GenerationRow& r : rows) {
    lo = std::min({lo, r.max, r.mean});
    hi = std::max({hi, r.max, r.mean});
  }
  for (const std::vector<GenerationRow>& seed : plot.seed_rows)
    for (const GenerationRow& r : seed) {
      lo = std::min(lo, r.max);
      hi = std::max(hi, r.max);
      g_first = std::min<double>(g_first, r.generation);
      g_last = std::max<double>(g_last, r.generation);
    }
  const double gx_lo = g_first, gx_hi = std::max(g_last, g_first + 1);
  if (hi - lo < 1e-12 * std::max(1.0, std::fabs(hi))) {
    const double pad = std::fabs(hi) > 0 ? std::fabs(hi) * 0.05 : 1;
    lo -= pad;
    hi += pad;
  }
  const Ticks yt = NiceTicks(lo, hi, 6, false);
  const double pad = (hi - lo) * 0.04;
  const double fy_lo = std::min(lo - pad, yt.values.empty() ? lo : yt.values.front());
  const double fy_hi = std::max(hi + pad, yt.values.empty() ? hi : yt.values.back());
  auto X = [&](double g) { return x0 + (g - gx_lo) / (gx_hi - gx_lo) * (x1 - x0); };
  auto Y = [&](double f) { return y1 - (f - fy_lo) / (fy_hi - fy_lo) * (y1 - y0); };

  // The hill-climbing part, shaded, and the boundary.
  const bool has_hc = plot.ga_generations >= 0 && g_last > plot.ga_generations;
  const double boundary = plot.ga_generations + 0.5;
  if (has_hc) {
    const double bx = std::clamp(X(boundary), x0, x1);
    p.Rect(bx, y0, x1 - bx, y1 - y0, kHillClimbingShade);
  }

  // Grid and ticks.
  for (double v : yt.values) {
    const double y = Y(v);
    if (y < y0 - 0.5 || y > y1 + 0.5) continue;
    p.Line({x0, y}, {x1, y}, kGrid, 1, false);
    p.Line({x0 - 5, y}, {x0, y}, kAxis, 1, false);
    p.Text(x0 - 8, y + 4, TickLabel(v, yt.decimals), 12, Anchor::kEnd, false, kInk);
  }
  const Ticks xt = NiceTicks(gx_lo, gx_hi, 12, true);
  for (double v : xt.values) {
    const double x = X(v);
    if (x < x0 - 0.5 || x > x1 + 0.5) continue;
    p.Line({x, y1}, {x, y1 + 5}, kAxis, 1, false);
    p.Text(x, y1 + 20, TickLabel(v, 0), 12, Anchor::kMiddle, false, kInk);
  }
  if (has_hc) {
    const double bx = X(boundary);
    p.Line({bx, y0}, {bx, y1}, kBoundary, 1.5, true);
    p.Text(bx - 6, y0 - 7, "genetic algorithm", 12, Anchor::kEnd, false, kBoundary);
    p.Text(bx + 6, y0 - 7, "hill climbing", 12, Anchor::kStart, false, kBoundary);
  }
  // Axes.
  p.Line({x0, y1}, {x1, y1}, kAxis, 1.2, false);
  p.Line({x0, y0}, {x0, y1}, kAxis, 1.2, false);
  p.Text((x0 + x1) / 2, H - 18,
         has_hc ? "generation (GA 0\u2013" + std::to_string(plot.ga_generations) + ", then hill-climbing rounds)"
                : "generation",
         13, Anchor::kMiddle, false, kInk);
  p.Text(24, (y0 + y1) / 2, "fitness", 13, Anchor::kMiddle, false, kInk, -90);

  // The series.
  std::vector<Point> max_points, mean_points;
  for (const GenerationRow& r : rows) {
    max_points.push_back({X(r.generation), Y(r.max)});
    mean_points.push_back({X(r.generation), Y(r.mean)});
  }
  for (const std::vector<GenerationRow>& seed : plot.seed_rows) {
    std::vector<Point> seed_points;
    for (const GenerationRow& r : seed) seed_points.push_back({X(r.generation), Y(r.max)});
    p.Polyline(seed_points, kSeedMax, 1, "seed-max");
  }
  const double dot = rows.size() <= 40 ? 3 : rows.size() <= 120 ? 2 : 0;
  p.Polyline(mean_points, kMean, 2, "mean");
  if (dot > 0) p.Dots(mean_points, kMean, dot, "mean");
  p.Polyline(max_points, kMax, 2.5, "max");
  if (dot > 0) p.Dots(max_points, kMax, dot + 0.5, "max");

  // Legend, above the plot on the right.
  double lx = x1;
  auto entry = [&](const std::string& label, const Rgb& color, bool dashed) {
    p.Text(lx, 56, label, 13, Anchor::kEnd, false, kInk);
    const double w = p.TextWidth(label, 13);
    const double right = lx - w - 8, left = right - 28;
    p.Line({left, 51.5}, {right, 51.5}, color, dashed ? 1.5 : 3, dashed);
    lx = left - 18;
  };
  if (has_hc) entry("GA | hill climbing", kBoundary, true);
  if (!plot.seed_rows.empty()) entry("maximum per seed", kSeedMax, false);
  entry("mean", kMean, false);
  entry("maximum", kMax, false);
}

void RequireRows(const std::vector<GenerationRow>& rows) {
  if (rows.empty()) throw std::invalid_argument("fitness plot: no rows");
}

}  // namespace

std::string DrawFitnessPng(const std::vector<GenerationRow>& rows, const FitnessPlot& plot) {
  RequireRows(rows);
  return RenderPng(kFitnessPlotWidth, kFitnessPlotHeight, [&](cairo_t* cr) {
    CairoPainter painter(cr);
    DrawPlot(painter, rows, plot);
  });
}

std::string DrawFitnessSvg(const std::vector<GenerationRow>& rows, const FitnessPlot& plot) {
  RequireRows(rows);
  const std::string w = std::to_string(kFitnessPlotWidth), h = std::to_string(kFitnessPlotHeight);
  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                    w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h +
                    "\" font-family=\"" + kTypeface + ", Verdana, sans-serif\">\n<title>" + XmlEscaped(plot.title) +
                    "</title>\n";
  SvgPainter painter(svg);
  DrawPlot(painter, rows, plot);
  svg += "</svg>\n";
  return svg;
}

void WriteFitnessPlots(const std::string& png_path, const std::string& svg_path,
                       const std::vector<GenerationRow>& rows, const FitnessPlot& plot) {
  WriteFileAtomically(png_path, DrawFitnessPng(rows, plot));
  WriteFileAtomically(svg_path, DrawFitnessSvg(rows, plot));
}

}  // namespace cgnp::report
