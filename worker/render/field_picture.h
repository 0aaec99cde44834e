#ifndef CGNP_WORKER_RENDER_FIELD_PICTURE_H_
#define CGNP_WORKER_RENDER_FIELD_PICTURE_H_

#include <optional>
#include <string>
#include <vector>

#include "render/episode_recorder.h"
#include "sim/geometry.h"

namespace cgnp {

enum class PictureFormat { kSvg, kPng };

// The format a picture file's name asks for (".svg" or ".png", in any case); none for
// another name.
std::optional<PictureFormat> PictureFormatOf(const std::string& path);

// The picture's size: the PNG's pixels, the SVG's px. The whole field with its walls
// (2600 x 1900 mm) fits in it below a band for the caption.
inline constexpr int kPictureWidth = 1100;
inline constexpr int kPictureHeight = 880;

// The text in the picture's top band: a title and a few lines under it.
struct PictureCaption {
  std::string title;
  std::vector<std::string> lines;
};

// The field (green playing area, the walls, the white markings, the keeper line) with
// `trails` on it, in the style of the thesis's Figures 7.6, 7.11 and 7.20: every robot's
// path as a blue line, its outline at the end and faintly at the start; every ball's
// path in orange, the ball at the end of each piece. The keeper line is drawn at x =
// `keeper_line_x` (sim::sensing::KeeperLineX of the scenario's platform). Returns the
// file's bytes.
std::string DrawFieldPicture(PictureFormat format, const TrailRecorder& trails, const PictureCaption& caption,
                             double keeper_line_x = sim::field::kKeeperLineX);

// Draws the picture in the format of `path`'s name and writes it there whole or not at
// all (through a temporary file and a rename). Throws InputError naming `path` for a name
// that is neither .svg nor .png, or when it cannot be written.
void WriteFieldPicture(const std::string& path, const TrailRecorder& trails, const PictureCaption& caption,
                       double keeper_line_x = sim::field::kKeeperLineX);

}  // namespace cgnp

#endif  // CGNP_WORKER_RENDER_FIELD_PICTURE_H_
