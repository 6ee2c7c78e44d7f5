#pragma once
// A contact sheet: N frames as thumbnails in a grid, each with a label under it, on one image.
#include <string>
#include <vector>

#include "render/image.h"

namespace sb::render {

struct ContactSheetOptions {
  int columns = 4;      // thumbnails per row, >= 1
  int thumb_width = 0;  // thumbnail width (px); 0: half the frame width
  int gap = 6;          // space around and between cells (px), >= 0
  int label_scale = 1;  // stb_easy_font pixels per unit, >= 1
  Rgb8 background{32, 32, 36};
  Rgb8 label_color{235, 235, 235};
};

// Lays out frames row by row. Thumbnails keep the first frame's aspect ratio; every frame must be
// that size. labels is empty or one per frame. Throws InputError for no frames, frames of
// different sizes, a label count that does not match, or bad options.
Image MakeContactSheet(const std::vector<Image>& frames, const std::vector<std::string>& labels,
                       const ContactSheetOptions& options = {});

}  // namespace sb::render
