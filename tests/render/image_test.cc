#include "render/image.h"

#include <doctest/doctest.h>

#include <filesystem>

#include "common/atomic_file.h"
#include "common/error.h"
#include "render/contact_sheet.h"
#include "scene_fixtures.h"

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

namespace sb::render {
namespace {

using namespace testing;

Image Gradient(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      image.Set(
          x, y,
          {static_cast<uint8_t>(x * 255 / (w - 1)), static_cast<uint8_t>(y * 255 / (h - 1)), 77});
    }
  }
  return image;
}

TEST_CASE("PNG stills round-trip exactly, top row first") {
  const TestDir test_dir("png");
  const std::string& dir = test_dir.path;
  const Image image = Gradient(37, 21);
  const std::string path = dir + "/g.png";
  WritePng(path, image);
  const std::string bytes = ReadFile(path);
  int w = 0, h = 0, n = 0;
  uint8_t* data = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                                        static_cast<int>(bytes.size()), &w, &h, &n, 3);
  REQUIRE(data != nullptr);
  CHECK(w == 37);
  CHECK(h == 21);
  CHECK(std::equal(image.rgb.begin(), image.rgb.end(), data));
  stbi_image_free(data);
}

TEST_CASE("PNG to an unwritable place is an input error naming the path") {
  const TestDir test_dir("png_bad");
  const std::string& dir = test_dir.path;
  CHECK_THROWS_WITH_AS(WritePng(dir + "/missing_dir/x.png", Gradient(4, 4)),
                       doctest::Contains("missing_dir"), InputError);
  CHECK_THROWS_AS(WritePng(dir, Gradient(4, 4)), InputError);  // a directory
}

TEST_CASE("downsample and resize average") {
  Image image(4, 2, {0, 0, 0});
  image.Set(0, 0, {255, 255, 255});
  image.Set(1, 1, {255, 255, 255});
  const Image half = Downsample(image, 2);
  CHECK(half.width == 2);
  CHECK(half.At(0, 0) == Rgb8{128, 128, 128});
  CHECK(half.At(1, 0) == Rgb8{0, 0, 0});
  CHECK(Resize(image, 2, 1) == half);
  Image flat(10, 10, {9, 8, 7});
  CHECK(Resize(flat, 3, 7).At(2, 6) == Rgb8{9, 8, 7});
}

TEST_CASE("contact sheet lays frames out in a labelled grid") {
  std::vector<Image> frames;
  std::vector<std::string> labels;
  for (int i = 0; i < 5; ++i) {
    frames.emplace_back(80, 60, Rgb8{static_cast<uint8_t>(40 * i), 200, 10});
    labels.push_back("t=" + std::to_string(i));
  }
  ContactSheetOptions options;
  options.columns = 3;
  options.thumb_width = 40;
  options.gap = 4;
  const Image sheet = MakeContactSheet(frames, labels, options);
  const int label_h = 12 + 2;
  CHECK(sheet.width == 4 + 3 * (40 + 4));
  CHECK(sheet.height == 4 + 2 * (30 + label_h + 4));
  // frame i's thumbnail centre has its colour; row 2, column 2 is empty
  for (int i = 0; i < 5; ++i) {
    const int x = 4 + (i % 3) * 44 + 20, y = 4 + (i / 3) * (30 + label_h + 4) + 15;
    CHECK(sheet.At(x, y) == frames[i].At(0, 0));
  }
  CHECK(sheet.At(4 + 2 * 44 + 20, 4 + 48 + 15) == options.background);
  // labels under each thumbnail
  int label_pixels = 0;
  for (int y = 34; y < 34 + label_h; ++y) {
    for (int x = 4; x < 44; ++x) label_pixels += sheet.At(x, y) == options.label_color;
  }
  CHECK(label_pixels > 10);
  const TestDir contact_dir("contact");
  WritePng(contact_dir.path + "/sheet.png", sheet);

  CHECK_THROWS_AS(MakeContactSheet({}, {}), InputError);
  CHECK_THROWS_WITH_AS(MakeContactSheet(frames, {"a"}), doctest::Contains("1 labels for 5"),
                       InputError);
  frames.emplace_back(10, 10);
  CHECK_THROWS_WITH_AS(MakeContactSheet(frames, {}), doctest::Contains("frame 5 is 10x10"),
                       InputError);
}

}  // namespace
}  // namespace sb::render
