#include "render/field_picture.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <tuple>
#include <stdexcept>
#include <utility>

#include <cairo.h>

#include "render/cairo_canvas.h"
#include "render/picture_style.h"
#include "sim/field.h"
#include "sim/geometry.h"
#include "sim/robot.h"
#include "util/input_error.h"
#include "util/text_file.h"

namespace cgnp {
namespace {

// The colours (the tests look for the trail colours in the SVG).
constexpr Rgb kGrass{0.25, 0.6, 0.3};
constexpr Rgb kGoalFloor{0.35, 0.7, 0.4};
constexpr Rgb kWall{0.3, 0.3, 0.3};
constexpr Rgb kWallEdge{0.15, 0.15, 0.15};
constexpr Rgb kMarking{1, 1, 1};
constexpr Rgb kKeeperLine{1, 0.9, 0.2};
constexpr Rgb kRobotTrail{0.1, 0.2, 0.9};
constexpr Rgb kRobotBody{0.1, 0.2, 0.9};
constexpr Rgb kRobotEdge{0, 0, 0.25};
constexpr Rgb kBallTrail{1, 0.5, 0};
constexpr Rgb kBallEdge{0.45, 0.2, 0};

// Layout, in pixels: the caption band on top, the field (with walls) centred below it.
constexpr double kBand = 64;
constexpr double kMargin = 20;
constexpr double kOuterHalfLength = sim::field::kHalfLength + sim::field::kGoalDepth + sim::field::kWallThickness;
constexpr double kOuterHalfWidth = sim::field::kHalfWidth + sim::field::kWallThickness;
constexpr double kScale = (kPictureWidth - 2 * kMargin) / (2 * kOuterHalfLength);   // px per mm
static_assert(2 * kOuterHalfWidth * kScale + 2 * kMargin <= kPictureHeight - kBand);

// Points closer than this to the last one drawn are left out of a trail.
constexpr double kMinSegmentMm = 1.0;

// Line widths are given in pixels; the field is drawn in millimetres.
void SetLineWidthPx(cairo_t* cr, double px) { cairo_set_line_width(cr, px / kScale); }

void Polygon(cairo_t* cr, const std::vector<b2Vec2>& points) {
  for (size_t i = 0; i < points.size(); ++i) {
    if (i == 0) cairo_move_to(cr, points[i].x, points[i].y);
    else cairo_line_to(cr, points[i].x, points[i].y);
  }
  cairo_close_path(cr);
}

void RectOutline(cairo_t* cr, double x0, double y0, double x1, double y1) {
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  cairo_stroke(cr);
}

// The floor, the markings and the walls; the context is in field millimetres.
void DrawField(cairo_t* cr, double keeper_line_x) {
  using namespace sim::field;
  const double goal_back = kHalfLength + kGoalDepth;

  SetColor(cr, kGrass);
  cairo_rectangle(cr, -kOuterHalfLength, -kOuterHalfWidth, 2 * kOuterHalfLength, 2 * kOuterHalfWidth);
  cairo_fill(cr);
  SetColor(cr, kGoalFloor);
  for (double side : {-1.0, 1.0}) {
    cairo_rectangle(cr, std::min(side * kHalfLength, side * goal_back), -kGoalHalfMouth, kGoalDepth,
                    2 * kGoalHalfMouth);
    cairo_fill(cr);
  }

  // White markings: the playing area's edge (the goal lines across the mouths are what
  // the walls leave of it), the goals, goal areas and penalty areas, the centre line and
  // circle.
  SetColor(cr, kMarking);
  SetLineWidthPx(cr, 2);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  RectOutline(cr, -kHalfLength, -kHalfWidth, kHalfLength, kHalfWidth);
  for (double side : {-1.0, 1.0}) {
    const double line = side * kHalfLength;
    RectOutline(cr, std::min(line, side * goal_back), -kGoalHalfMouth, std::max(line, side * goal_back),
                kGoalHalfMouth);
    const double area = line - side * kGoalAreaDepth;
    RectOutline(cr, std::min(line, area), -kGoalAreaHalfWidth, std::max(line, area), kGoalAreaHalfWidth);
    const double penalty = line - side * kPenaltyAreaDepth;
    RectOutline(cr, std::min(line, penalty), -kPenaltyAreaHalfWidth, std::max(line, penalty),
                kPenaltyAreaHalfWidth);
  }
  cairo_move_to(cr, 0, -kHalfWidth);
  cairo_line_to(cr, 0, kHalfWidth);
  cairo_stroke(cr);
  cairo_new_sub_path(cr);
  cairo_arc(cr, 0, 0, 250, 0, 2 * M_PI);
  cairo_stroke(cr);
  cairo_new_sub_path(cr);
  cairo_arc(cr, 0, 0, 3 / kScale, 0, 2 * M_PI);
  cairo_fill(cr);

  // The keeper line, dashed: where a keeper should stand.
  SetColor(cr, kKeeperLine);
  SetLineWidthPx(cr, 2);
  const double dash = 6 / kScale;
  cairo_set_dash(cr, &dash, 1, 0);
  cairo_move_to(cr, keeper_line_x, -kKeeperLineHalfLength);
  cairo_line_to(cr, keeper_line_x, kKeeperLineHalfLength);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);

  // The wall's twelve shapes, each on its own.
  SetLineWidthPx(cr, 1);
  for (const sim::Outline& shape : sim::WallShapes()) {
    Polygon(cr, shape.points_mm);
    SetColor(cr, kWall);
    cairo_fill_preserve(cr);
    SetColor(cr, kWallEdge);
    cairo_stroke(cr);
  }
}

// One piece of a trail as a polyline; a piece that never moved is a dot (round caps).
void TrailPiece(cairo_t* cr, const std::vector<TrailPoint>& piece) {
  cairo_move_to(cr, piece.front().x_mm, piece.front().y_mm);
  double x = piece.front().x_mm, y = piece.front().y_mm;
  bool moved = false;
  for (size_t i = 1; i < piece.size(); ++i) {
    const TrailPoint& p = piece[i];
    if (i + 1 < piece.size() && std::hypot(p.x_mm - x, p.y_mm - y) < kMinSegmentMm) continue;
    cairo_line_to(cr, p.x_mm, p.y_mm);
    x = p.x_mm;
    y = p.y_mm;
    moved = true;
  }
  if (!moved) cairo_close_path(cr);
  cairo_stroke(cr);
}

void DrawTrails(cairo_t* cr, const std::vector<Trail>& trails, const Rgb& color, double alpha, double width_px) {
  SetColor(cr, color, alpha);
  SetLineWidthPx(cr, width_px);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const Trail& trail : trails)
    for (const auto& piece : trail.pieces) TrailPiece(cr, piece);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
}

// The robot's outline (sim::RobotOutline) at `pose`; `strength` 1 for the final pose, less
// for a faint one.
void DrawRobot(cairo_t* cr, const TrailPoint& pose, double strength) {
  cairo_save(cr);
  cairo_translate(cr, pose.x_mm, pose.y_mm);
  cairo_rotate(cr, pose.heading_deg * M_PI / 180);
  Polygon(cr, sim::RobotOutline());
  SetColor(cr, kRobotBody, 0.55 * strength);
  cairo_fill_preserve(cr);
  SetColor(cr, kRobotEdge, strength);
  SetLineWidthPx(cr, 1);
  cairo_stroke(cr);
  // A light stripe across the front, so that the heading can be read.
  SetColor(cr, kPaper, 0.9 * strength);
  SetLineWidthPx(cr, 1.5);
  cairo_move_to(cr, sim::robot::kBodyHalfLength - 4, -sim::robot::kHalfSize + 8);
  cairo_line_to(cr, sim::robot::kBodyHalfLength - 4, sim::robot::kHalfSize - 8);
  cairo_stroke(cr);
  cairo_restore(cr);
}

// The ball at `at`: solid where a piece of its trail ends, a faint disc in an orange ring
// where one starts.
void DrawBall(cairo_t* cr, const TrailPoint& at, bool faint) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, at.x_mm, at.y_mm, sim::ball::kRadius, 0, 2 * M_PI);
  SetColor(cr, kBallTrail, faint ? 0.3 : 1);
  cairo_fill_preserve(cr);
  SetColor(cr, faint ? kBallTrail : kBallEdge);
  SetLineWidthPx(cr, faint ? 1.5 : 1);
  cairo_stroke(cr);
}

// Draws each point once: many lanes put their balls and robots in the same places.
class Once {
 public:
  bool First(const TrailPoint& p) {
    return seen_.insert({std::lround(p.x_mm), std::lround(p.y_mm), std::lround(p.heading_deg)}).second;
  }

 private:
  std::set<std::tuple<long, long, long>> seen_;
};

void DrawBodies(cairo_t* cr, const TrailRecorder& trails) {
  Once robot_starts, robot_ends, ball_starts, ball_ends;
  for (const Trail& trail : trails.robots())
    if (!trail.empty() && robot_starts.First(trail.first())) DrawRobot(cr, trail.first(), 0.35);
  for (const Trail& trail : trails.balls())
    for (const auto& piece : trail.pieces)
      if (piece.size() > 1 && ball_starts.First(piece.front())) DrawBall(cr, piece.front(), true);
  for (const Trail& trail : trails.robots())
    if (!trail.empty() && robot_ends.First(trail.last())) DrawRobot(cr, trail.last(), 1);
  for (const Trail& trail : trails.balls())
    for (const auto& piece : trail.pieces)
      if (ball_ends.First(piece.back())) DrawBall(cr, piece.back(), false);
}

// A short line of `color` and `label` ending at x = `right`; returns where it starts. The
// line is filled, not stroked, so that every stroke of a trail colour is a trail.
double LegendEntry(cairo_t* cr, double right, double y, const Rgb& color, bool dashed, const std::string& label) {
  cairo_text_extents_t extents;
  cairo_text_extents(cr, label.c_str(), &extents);
  const double text_x = right - extents.x_advance;
  SetColor(cr, kInk);
  cairo_move_to(cr, text_x, y);
  cairo_show_text(cr, label.c_str());
  const double line_right = text_x - 6, line_left = line_right - 28;
  SetColor(cr, color);
  if (dashed) {
    for (double x = line_left; x + 6 <= line_right; x += 11) cairo_rectangle(cr, x, y - 5.5, 6, 3);
  } else {
    cairo_rectangle(cr, line_left, y - 5.5, line_right - line_left, 3);
  }
  cairo_fill(cr);
  return line_left - 18;
}

void DrawCaption(cairo_t* cr, const PictureCaption& caption) {
  SetFont(cr, 17, /*bold=*/true);
  SetColor(cr, kInk);
  cairo_move_to(cr, kMargin, 24);
  cairo_show_text(cr, caption.title.c_str());
  SetFont(cr, 13);
  double y = 44;
  for (const std::string& line : caption.lines) {
    cairo_move_to(cr, kMargin, y);
    cairo_show_text(cr, line.c_str());
    y += 16;
  }
  double right = kPictureWidth - kMargin;
  right = LegendEntry(cr, right, 24, kKeeperLine, true, "keeper line");
  right = LegendEntry(cr, right, 24, kBallTrail, false, "ball");
  LegendEntry(cr, right, 24, kRobotTrail, false, "robot");
}

void DrawPicture(cairo_t* cr, const TrailRecorder& trails, const PictureCaption& caption, double keeper_line_x) {
  SetColor(cr, kPaper);
  cairo_paint(cr);
  DrawCaption(cr, caption);

  cairo_save(cr);
  const double centre_y = kBand + (kPictureHeight - kBand) / 2;
  cairo_translate(cr, kPictureWidth / 2.0, centre_y);
  cairo_scale(cr, kScale, -kScale);   // millimetres, y north
  DrawField(cr, keeper_line_x);
  DrawTrails(cr, trails.robots(), kRobotTrail, 0.85, 2);
  DrawTrails(cr, trails.balls(), kBallTrail, 1, 2);
  DrawBodies(cr, trails);
  cairo_restore(cr);
}

// Cairo draws text as glyph outlines; a <title> keeps the caption readable as text.
void AddSvgTitle(std::string& svg, const PictureCaption& caption) {
  const auto open = svg.find("<svg");
  const auto end = open == std::string::npos ? open : svg.find('>', open);
  if (end == std::string::npos) return;
  std::string title = caption.title;
  for (const std::string& line : caption.lines) title += "; " + line;
  svg.insert(end + 1, "\n<title>" + XmlEscaped(title) + "</title>");
}

}  // namespace

std::optional<PictureFormat> PictureFormatOf(const std::string& path) {
  const auto dot = path.find_last_of("./");
  if (dot == std::string::npos || path[dot] != '.') return std::nullopt;
  std::string extension = path.substr(dot + 1);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == "svg") return PictureFormat::kSvg;
  if (extension == "png") return PictureFormat::kPng;
  return std::nullopt;
}

std::string DrawFieldPicture(PictureFormat format, const TrailRecorder& trails, const PictureCaption& caption,
                             double keeper_line_x) {
  auto draw = [&](cairo_t* cr) { DrawPicture(cr, trails, caption, keeper_line_x); };
  if (format == PictureFormat::kPng) return RenderPng(kPictureWidth, kPictureHeight, draw);
  std::string svg = RenderSvg(kPictureWidth, kPictureHeight, draw);
  AddSvgTitle(svg, caption);
  return svg;
}

void WriteFieldPicture(const std::string& path, const TrailRecorder& trails, const PictureCaption& caption,
                       double keeper_line_x) {
  const std::optional<PictureFormat> format = PictureFormatOf(path);
  if (!format) throw InputError(path + ": a picture must be an .svg or .png file");
  const std::string bytes = DrawFieldPicture(*format, trails, caption, keeper_line_x);
  try {
    WriteFileAtomically(path, bytes);
  } catch (const std::runtime_error& e) {
    // "PATH.tmp.PID: cannot create: reason" -> "PATH: cannot create: reason".
    const std::string message = e.what();
    const auto colon = message.rfind(path, 0) == 0 ? message.find(": ", path.size()) : std::string::npos;
    throw InputError(path + (colon == std::string::npos ? ": " + message : message.substr(colon)));
  }
}

}  // namespace cgnp
