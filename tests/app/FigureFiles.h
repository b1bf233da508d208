// Checks of figure files shared by the figure, compare and report tests: a PNG's signature and
// size (its IHDR chunk), and an SVG read by a real XML parser (GLib's GMarkup, which refuses
// anything not well-formed) with its elements counted by name.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include <glib.h>

#include "TestCliSupport.h"

namespace lpctl_test {

struct PngSize {
  bool valid = false;  // the 8-byte PNG signature and an IHDR chunk first
  std::uint32_t width = 0, height = 0;
};

inline PngSize pngSize(const std::filesystem::path& p) {
  const std::string b = readFile(p);
  PngSize s;
  static const char kSignature[] = "\x89PNG\r\n\x1a\n";
  if (b.size() < 33 || b.compare(0, 8, kSignature, 8) != 0 || b.compare(12, 4, "IHDR") != 0) return s;
  const auto be32 = [&](std::size_t at) {
    return (std::uint32_t(std::uint8_t(b[at])) << 24) | (std::uint32_t(std::uint8_t(b[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(b[at + 2])) << 8) | std::uint32_t(std::uint8_t(b[at + 3]));
  };
  s.valid = true;
  s.width = be32(16);
  s.height = be32(20);
  return s;
}

// Element name -> count; "error" -> 1 with the parser's message in `error` when not well-formed.
struct XmlCount {
  std::map<std::string, int> elements;
  std::string error;
  std::map<std::string, std::string> svgAttributes;  // of the root element
};

inline XmlCount countXmlElements(const std::string& text) {
  XmlCount c;
  GMarkupParser parser{};
  parser.start_element = [](GMarkupParseContext*, const gchar* name, const gchar** names, const gchar** values,
                            gpointer data, GError**) {
    auto* count = static_cast<XmlCount*>(data);
    if (count->elements.empty())
      for (int i = 0; names[i] != nullptr; ++i) count->svgAttributes[names[i]] = values[i];
    ++count->elements[name];
  };
  GMarkupParseContext* ctx = g_markup_parse_context_new(&parser, GMarkupParseFlags(0), &c, nullptr);
  GError* error = nullptr;
  if (!g_markup_parse_context_parse(ctx, text.data(), static_cast<gssize>(text.size()), &error) ||
      !g_markup_parse_context_end_parse(ctx, &error)) {
    c.error = error != nullptr ? error->message : "parse failed";
    if (error != nullptr) g_error_free(error);
  }
  g_markup_parse_context_free(ctx);
  return c;
}

}  // namespace lpctl_test
