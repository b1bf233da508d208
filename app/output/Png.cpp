#include "app/output/Png.h"

#include <cmath>
#include <memory>
#include <ostream>
#include <stdexcept>

#include <cairo.h>
#include <librsvg/rsvg.h>

#include "app/output/OutputFiles.h"

namespace app {

namespace {

struct GObjectUnref {
  void operator()(RsvgHandle* h) const { g_object_unref(h); }
};
struct SurfaceDestroy {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDestroy {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

cairo_status_t appendPng(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

std::string renderSvgToPng(const std::string& svg, double scale) {
  GError* error = nullptr;
  std::unique_ptr<RsvgHandle, GObjectUnref> handle(rsvg_handle_new_from_data(
      reinterpret_cast<const guint8*>(svg.data()), static_cast<gsize>(svg.size()), &error));
  if (!handle) {
    const std::string reason = error != nullptr ? error->message : "unknown error";
    if (error != nullptr) g_error_free(error);
    throw std::runtime_error("librsvg cannot read the SVG: " + reason);
  }
  gdouble width = 0.0, height = 0.0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle.get(), &width, &height) || !(width > 0.0) ||
      !(height > 0.0))
    throw std::runtime_error("librsvg: the SVG has no width and height in pixels");
  const int w = static_cast<int>(std::ceil(width * scale)), h = static_cast<int>(std::ceil(height * scale));
  std::unique_ptr<cairo_surface_t, SurfaceDestroy> surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cairo cannot make a " + std::to_string(w) + " x " + std::to_string(h) + " px image");
  {
    std::unique_ptr<cairo_t, ContextDestroy> cr(cairo_create(surface.get()));
    cairo_set_source_rgb(cr.get(), 1.0, 1.0, 1.0);
    cairo_paint(cr.get());
    const RsvgRectangle viewport{0.0, 0.0, width * scale, height * scale};
    if (!rsvg_handle_render_document(handle.get(), cr.get(), &viewport, &error)) {
      const std::string reason = error != nullptr ? error->message : "unknown error";
      if (error != nullptr) g_error_free(error);
      throw std::runtime_error("librsvg cannot render the SVG: " + reason);
    }
  }
  cairo_surface_flush(surface.get());
  std::string png;
  if (cairo_surface_write_to_png_stream(surface.get(), appendPng, &png) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cairo cannot encode the PNG");
  return png;
}

void writeSvgAndPng(const std::string& svg, const std::string& svgPath, const std::string& pngPath) {
  const std::string png = renderSvgToPng(svg);
  writeFileAtomically(svgPath, [&](std::ostream& o) { o << svg; });
  writeFileAtomically(pngPath, [&](std::ostream& o) { o.write(png.data(), static_cast<std::streamsize>(png.size())); });
}

}  // namespace app
