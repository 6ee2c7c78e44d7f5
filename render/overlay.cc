#include "render/overlay.h"

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sb::render {

namespace {

constexpr int kLineUnits = 12;  // stb_easy_font's line advance (font units)
constexpr Rgb8 kTextColor{255, 255, 255};
constexpr Rgb8 kPanelColor{0, 0, 0};
constexpr double kPanelAlpha = 0.45;

// stb_easy_font indexes its tables by (c - 32): only printable ASCII is valid.
std::string Printable(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c != '\n' && (c < 32 || c > 126)) c = '?';
  }
  return out;
}

int AutoScale(const OverlayState& overlay, const Image& image) {
  return overlay.text_scale > 0 ? overlay.text_scale : std::max(1, image.height / 240);
}

}  // namespace

std::string ControllerCaption(std::string_view controller, bool in_transition) {
  return in_transition ? "transition -> " + std::string(controller) : std::string(controller);
}

OverlayState MakeStatusOverlay(std::string_view controller, bool in_transition, int step,
                               int successes) {
  OverlayState overlay;
  overlay.lines = {ControllerCaption(controller, in_transition), "step " + std::to_string(step),
                   "successes " + std::to_string(successes)};
  overlay.transition = in_transition;
  return overlay;
}

int TextWidth(std::string_view text, int scale) {
  std::string s = Printable(text);
  return stb_easy_font_width(s.data()) * scale;
}

int TextHeight(std::string_view text, int scale) {
  const int lines = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  return lines * kLineUnits * scale;
}

void DrawText(Image* image, int x, int y, std::string_view text, int scale, Rgb8 color) {
  std::string s = Printable(text);
  // about 270 bytes per character, per stb_easy_font's documentation; 64 bytes per quad
  std::vector<char> buffer(s.size() * 400 + 64);
  const int quads =
      stb_easy_font_print(0, 0, s.data(), nullptr, buffer.data(), static_cast<int>(buffer.size()));
  for (int q = 0; q < quads; ++q) {
    // each quad is an axis-aligned rectangle: vertex 0 is its top-left, vertex 2 its bottom-right
    const float* v0 = reinterpret_cast<const float*>(buffer.data() + q * 64);
    const float* v2 = reinterpret_cast<const float*>(buffer.data() + q * 64 + 32);
    FillRect(image, x + static_cast<int>(std::lround(v0[0] * scale)),
             y + static_cast<int>(std::lround(v0[1] * scale)),
             x + static_cast<int>(std::lround(v2[0] * scale)),
             y + static_cast<int>(std::lround(v2[1] * scale)), color);
  }
}

void DrawOverlay(const OverlayState& overlay, Image* image) {
  const int scale = AutoScale(overlay, *image);
  const int pad = 3 * scale;

  // transition border first, so text panels sit on top of it
  if (overlay.transition && overlay.transition_border) {
    const int b = overlay.border_px > 0 ? overlay.border_px : std::max(2, image->height / 80);
    const Rgb8 c = overlay.transition_color;
    FillRect(image, 0, 0, image->width, b, c);
    FillRect(image, 0, image->height - b, image->width, image->height, c);
    FillRect(image, 0, 0, b, image->height, c);
    FillRect(image, image->width - b, 0, image->width, image->height, c);
  }

  // status lines on a translucent panel, top-left
  if (!overlay.lines.empty()) {
    int width = 0;
    for (const auto& line : overlay.lines) width = std::max(width, TextWidth(line, scale));
    const int line_px = kLineUnits * scale;
    const int x = 2 * pad, y = 2 * pad;
    BlendRect(image, x - pad, y - pad, x + width + pad,
              y + static_cast<int>(overlay.lines.size()) * line_px, kPanelColor, kPanelAlpha);
    for (size_t i = 0; i < overlay.lines.size(); ++i) {
      const Rgb8 c = (i == 0 && overlay.transition) ? overlay.transition_color : kTextColor;
      DrawText(image, x, y + static_cast<int>(i) * line_px, overlay.lines[i], scale, c);
    }
  }

  // proximity bar, bottom-left: "label 0.42" above a framed bar
  if (overlay.proximity) {
    const double raw = overlay.proximity->value;
    const double value = std::isnan(raw) ? 0.0 : std::clamp(raw, 0.0, 1.0);
    std::ostringstream caption;
    caption.precision(2);
    caption << std::fixed << overlay.proximity->label << " ";
    if (std::isnan(raw)) {
      caption << "nan";
    } else {
      caption << value;
    }
    const int bar_w = std::max(40, image->width / 4);
    const int bar_h = std::max(6, 5 * scale);
    const int x = 2 * pad;
    const int y_bar = image->height - 2 * pad - bar_h;
    const int y_text = y_bar - pad - 8 * scale;
    const int text_w = TextWidth(caption.str(), scale);
    BlendRect(image, x - pad, y_text - pad, x + std::max(bar_w, text_w) + pad, y_bar + bar_h + pad,
              kPanelColor, kPanelAlpha);
    DrawText(image, x, y_text, caption.str(), scale, kTextColor);
    // fill colour goes from red (0) through yellow to green (1)
    const Rgb8 fill{static_cast<uint8_t>(std::lround(255 * std::min(1.0, 2.0 * (1.0 - value)))),
                    static_cast<uint8_t>(std::lround(255 * std::min(1.0, 2.0 * value))), 40};
    FillRect(image, x, y_bar, x + bar_w, y_bar + bar_h, {60, 60, 60});
    FillRect(image, x, y_bar, x + static_cast<int>(std::lround(value * bar_w)), y_bar + bar_h,
             fill);
    // 1-px frame
    const Rgb8 frame{230, 230, 230};
    FillRect(image, x - 1, y_bar - 1, x + bar_w + 1, y_bar, frame);
    FillRect(image, x - 1, y_bar + bar_h, x + bar_w + 1, y_bar + bar_h + 1, frame);
    FillRect(image, x - 1, y_bar, x, y_bar + bar_h, frame);
    FillRect(image, x + bar_w, y_bar, x + bar_w + 1, y_bar + bar_h, frame);
  }
}

}  // namespace sb::render
