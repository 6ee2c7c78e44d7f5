#pragma once
// Picks the frames of a contact sheet while an episode renders, without holding the whole video:
// every "marked" frame (a controller switch) is kept, plus ordinary frames sampled with a stride
// that doubles whenever the buffer fills (so at most 2 x slots are held, evenly spread over
// whatever length the episodes turn out to have); the latest ordinary frame is kept too, so the
// sheet ends on the final state. Frames are stored as thumbnails.
#include <string>
#include <vector>

#include "render/contact_sheet.h"
#include "render/image.h"

namespace sb::app {

struct SheetCollectorOptions {
  int slots = 12;                        // thumbnails on the sheet, >= 1
  int thumb_width = 0;                   // px; 0: half the frame width
  int columns = 4;                       // thumbnails per row
  render::Rgb8 mark_color{0, 170, 255};  // border drawn around marked thumbnails
  int mark_px = 4;                       // width of that border (px)
};

class SheetCollector {
 public:
  explicit SheetCollector(const SheetCollectorOptions& options = {});

  // Offers one frame in display order. marked frames are always kept (if there are more of them
  // than slots, an even selection of them is shown).
  void Add(const render::Image& frame, std::string label, bool marked);

  // The sheet: the chosen thumbnails in display order, labelled, marked ones framed in
  // mark_color. Throws InputError if no frame was added.
  render::Image Build() const;

  int offered() const { return offered_; }
  int marked() const { return static_cast<int>(marked_.size()); }

 private:
  struct Entry {
    int order = 0;  // position among all offered frames
    render::Image thumb;
    std::string label;
    bool marked = false;
  };
  render::Image Thumb(const render::Image& frame) const;

  SheetCollectorOptions options_;
  std::vector<Entry> marked_;
  std::vector<Entry> sampled_;  // ordinary frames whose order is a multiple of stride_
  Entry last_;                  // the latest ordinary frame, so the sheet can end on it
  int stride_ = 1;
  int offered_ = 0;
};

}  // namespace sb::app
