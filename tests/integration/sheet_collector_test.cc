#include "app/sheet_collector.h"

#include <doctest/doctest.h>

#include "common/error.h"

namespace sb::app {
namespace {

// A 40 x 30 frame whose grey level encodes i.
render::Image Frame(int i) {
  const auto v = static_cast<uint8_t>(i % 200);
  return render::Image(40, 30, {v, v, v});
}

TEST_CASE("marked frames always reach the sheet, framed in the mark colour") {
  SheetCollectorOptions o;
  o.slots = 4;
  o.columns = 4;
  o.thumb_width = 20;
  o.mark_px = 2;
  SheetCollector sheet(o);
  for (int i = 0; i < 1000; ++i) sheet.Add(Frame(i), "f" + std::to_string(i), i == 777);
  CHECK(sheet.offered() == 1000);
  CHECK(sheet.marked() == 1);
  const render::Image image = sheet.Build();
  // 4 thumbnails of 20 x 15 in one row: one of them has the mark colour at its corner
  int marked_corners = 0;
  const int gap = render::ContactSheetOptions{}.gap;
  for (int k = 0; k < 4; ++k) marked_corners += image.At(gap + k * (20 + gap), gap) == o.mark_color;
  CHECK(marked_corners == 1);
  CHECK(image.width == 4 * 20 + 5 * gap);
}

TEST_CASE("without marks the sheet spreads over the whole run, first frame included") {
  SheetCollectorOptions o;
  o.slots = 3;
  o.thumb_width = 40;
  SheetCollector sheet(o);
  for (int i = 0; i < 100; ++i) sheet.Add(Frame(i), "f", false);
  const render::Image image = sheet.Build();
  const int gap = render::ContactSheetOptions{}.gap;
  // first thumbnail is frame 0 (grey 0)
  CHECK(image.At(gap + 5, gap + 5) == render::Rgb8{0, 0, 0});
  // the last one is the last frame offered (grey 99)
  CHECK(image.At(gap + 2 * (40 + gap) + 5, gap + 5) == render::Rgb8{99, 99, 99});
}

TEST_CASE("an empty sheet and bad options are input errors") {
  CHECK_THROWS_AS(SheetCollector({.slots = 0}), InputError);
  SheetCollector sheet;
  CHECK_THROWS_WITH_AS(sheet.Build(), doctest::Contains("no frames"), InputError);
}

}  // namespace
}  // namespace sb::app
