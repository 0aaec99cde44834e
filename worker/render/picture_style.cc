#include "render/picture_style.h"

namespace cgnp {

void SetColor(cairo_t* cr, const Rgb& color, double alpha) {
  cairo_set_source_rgba(cr, color.r, color.g, color.b, alpha);
}

void SetFont(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, kTypeface, CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

}  // namespace cgnp
