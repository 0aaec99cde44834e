#ifndef CGNP_RENDER_PICTURE_STYLE_H_
#define CGNP_RENDER_PICTURE_STYLE_H_

// The look every picture of the project shares (field and episode pictures here, the
// fitness plots of coordinator/report): colours, the paper and the ink, and one typeface,
// set on a cairo context the same way everywhere.
#include <cairo.h>

namespace cgnp {

struct Rgb {
  double r, g, b;
};

constexpr Rgb kPaper{1, 1, 1};
constexpr Rgb kInk{0.1, 0.1, 0.1};

// Every text is set in it (an SVG written as text names it first among its fonts).
constexpr char kTypeface[] = "DejaVu Sans";

// What `cr` draws next is in `color`, with opacity `alpha`.
void SetColor(cairo_t* cr, const Rgb& color, double alpha = 1);

// What `cr` writes next is in the typeface at `size`, bold or regular.
void SetFont(cairo_t* cr, double size, bool bold = false);

}  // namespace cgnp

#endif  // CGNP_RENDER_PICTURE_STYLE_H_
