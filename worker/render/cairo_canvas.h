#ifndef CGNP_RENDER_CAIRO_CANVAS_H_
#define CGNP_RENDER_CAIRO_CANVAS_H_

// How every picture of the project is made (field and episode pictures here, the fitness
// plots of coordinator/report): cairo's objects owned, its errors as exceptions, and
// drawing into PNG or SVG bytes in memory (files are written apart, atomically). Their
// look is in picture_style.h.
#include <functional>
#include <string>

#include <cairo.h>

namespace cgnp {

// Throws std::runtime_error "cairo: WHAT: reason" unless `status` is success.
void CheckCairo(cairo_status_t status, const char* what);

// Draws with `draw` on an opaque (RGB24) width x height image and returns it as PNG bytes.
std::string RenderPng(int width, int height, const std::function<void(cairo_t*)>& draw);

// Draws with `draw` on a width x height SVG surface (pixel units) and returns the document.
std::string RenderSvg(int width, int height, const std::function<void(cairo_t*)>& draw);

// `text` with &, <, > and " escaped, for SVG text and attributes.
std::string XmlEscaped(const std::string& text);

}  // namespace cgnp

#endif  // CGNP_RENDER_CAIRO_CANVAS_H_
