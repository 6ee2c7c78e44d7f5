#pragma once
// 2-D overlays drawn into a finished frame on the CPU: status text (stb_easy_font, Debian
// libstb-dev), a proximity bar, and a coloured border marking transition segments. The caller
// fills an OverlayState per frame; Renderer::Render also reads it to tint robot shapes.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "render/image.h"

namespace sb::render {

// A horizontal bar showing value in [0, 1] (clamped; NaN shows as empty), with a label.
struct ProximityBar {
  std::string label = "proximity";
  double value = 0.0;  // [0, 1]
};

struct OverlayState {
  std::vector<std::string> lines;         // top-left, one per line; non-printable chars become '?'
  std::optional<ProximityBar> proximity;  // bottom-left bar, if set
  bool transition = false;                // this frame belongs to a transition segment
  bool transition_border = true;          // in transition: draw a coloured frame border
  bool transition_tint_robot = true;      // in transition: tint is_robot shapes (3-D pass)
  Rgb8 transition_color{255, 140, 0};     // border and tint colour
  int border_px = 0;                      // border width (px); 0: auto, height / 80 (>= 2)
  int text_scale = 0;                     // pixels per font unit; 0: auto, height / 240 (>= 1)
};

// "jaco-hit", or "transition -> jaco-hit" while a transition policy is acting towards it.
std::string ControllerCaption(std::string_view controller, bool in_transition);

// The usual status overlay: controller caption, step and success count as three lines, with
// transition set as given.
OverlayState MakeStatusOverlay(std::string_view controller, bool in_transition, int step,
                               int successes);

// Text in stb_easy_font's 6x12-unit cells, scale pixels per unit, with (x, y) the top-left of the
// first line; '\n' starts a new line.
void DrawText(Image* image, int x, int y, std::string_view text, int scale, Rgb8 color);
int TextWidth(std::string_view text, int scale);   // pixels
int TextHeight(std::string_view text, int scale);  // pixels, 12 units per line

// Draws every element of the overlay into image.
void DrawOverlay(const OverlayState& overlay, Image* image);

}  // namespace sb::render
