// app::renderSvgToPng — the PNG of an SVG document, rendered in-process by librsvg (Debian
// librsvg2-dev: rsvg_handle + a cairo image surface), so that every PNG lpctl writes is a
// picture of the very SVG beside it (there is no second plotting code). The PNG has the SVG's
// intrinsic size in pixels times `scale` (white background where the SVG draws nothing).
#pragma once

#include <string>

namespace app {

// The PNG file's bytes. Throws std::runtime_error when librsvg cannot parse the SVG (the message
// carries librsvg's reason) or cairo cannot render or encode it.
std::string renderSvgToPng(const std::string& svg, double scale = 1.0);

// Renders `svg`, then writes it to svgPath and its PNG to pngPath, each through
// writeFileAtomically (app/output/OutputFiles.h). A render failure writes neither file.
void writeSvgAndPng(const std::string& svg, const std::string& svgPath, const std::string& pngPath);

}  // namespace app
