#include "render/contact_sheet.h"

#include <algorithm>

#include "common/error.h"
#include "render/overlay.h"

namespace sb::render {

Image MakeContactSheet(const std::vector<Image>& frames, const std::vector<std::string>& labels,
                       const ContactSheetOptions& options) {
  if (frames.empty()) throw InputError("contact sheet: no frames");
  if (!labels.empty() && labels.size() != frames.size()) {
    throw InputError("contact sheet: " + std::to_string(labels.size()) + " labels for " +
                     std::to_string(frames.size()) + " frames");
  }
  if (options.columns < 1) throw InputError("contact sheet field 'columns': must be >= 1");
  if (options.gap < 0) throw InputError("contact sheet field 'gap': must be >= 0");
  if (options.label_scale < 1) throw InputError("contact sheet field 'label_scale': must be >= 1");
  const int fw = frames[0].width, fh = frames[0].height;
  if (fw == 0 || fh == 0) throw InputError("contact sheet: frame 0 is empty");
  for (size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].width != fw || frames[i].height != fh) {
      throw InputError("contact sheet: frame " + std::to_string(i) + " is " +
                       std::to_string(frames[i].width) + "x" + std::to_string(frames[i].height) +
                       ", frame 0 is " + std::to_string(fw) + "x" + std::to_string(fh));
    }
  }
  const int tw = options.thumb_width > 0 ? options.thumb_width : std::max(1, fw / 2);
  const int th = std::max(1, static_cast<int>(static_cast<long>(fh) * tw / fw));
  const int label_h = labels.empty() ? 0 : 12 * options.label_scale + options.gap / 2;
  const int n = static_cast<int>(frames.size());
  const int columns = std::min(options.columns, n);
  const int rows = (n + columns - 1) / columns;
  const int gap = options.gap;
  Image sheet(gap + columns * (tw + gap), gap + rows * (th + label_h + gap), options.background);
  for (int i = 0; i < n; ++i) {
    const int x = gap + (i % columns) * (tw + gap);
    const int y = gap + (i / columns) * (th + label_h + gap);
    Blit(tw == fw && th == fh ? frames[i] : Resize(frames[i], tw, th), x, y, &sheet);
    if (!labels.empty()) {
      DrawText(&sheet, x, y + th + gap / 2 + options.label_scale, labels[i], options.label_scale,
               options.label_color);
    }
  }
  return sheet;
}

}  // namespace sb::render
