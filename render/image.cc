#include "render/image.h"

#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>

#include "common/atomic_file.h"
#include "common/error.h"

namespace sb::render {

Image::Image(int w, int h, Rgb8 fill) : width(w), height(h) {
  SB_CHECK(w >= 0 && h >= 0, "image size " << w << "x" << h);
  rgb.resize(static_cast<size_t>(w) * h * 3);
  for (size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = fill.r;
    rgb[i + 1] = fill.g;
    rgb[i + 2] = fill.b;
  }
}

Rgb8 Image::At(int x, int y) const {
  SB_CHECK(x >= 0 && x < width && y >= 0 && y < height,
           "pixel (" << x << ", " << y << ") outside " << width << "x" << height);
  const size_t i = (static_cast<size_t>(y) * width + x) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

void Image::Set(int x, int y, Rgb8 c) {
  SB_CHECK(x >= 0 && x < width && y >= 0 && y < height,
           "pixel (" << x << ", " << y << ") outside " << width << "x" << height);
  const size_t i = (static_cast<size_t>(y) * width + x) * 3;
  rgb[i] = c.r;
  rgb[i + 1] = c.g;
  rgb[i + 2] = c.b;
}

void FillRect(Image* image, int x0, int y0, int x1, int y1, Rgb8 c) {
  BlendRect(image, x0, y0, x1, y1, c, 1.0);
}

void BlendRect(Image* image, int x0, int y0, int x1, int y1, Rgb8 c, double alpha) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, image->width);
  y1 = std::min(y1, image->height);
  alpha = std::clamp(alpha, 0.0, 1.0);
  // integer blend weights keep the result exact and platform-independent
  const int a = static_cast<int>(std::lround(alpha * 256.0));
  const uint8_t src[3] = {c.r, c.g, c.b};
  for (int y = y0; y < y1; ++y) {
    uint8_t* row = image->rgb.data() + (static_cast<size_t>(y) * image->width) * 3;
    for (int x = x0; x < x1; ++x) {
      for (int k = 0; k < 3; ++k) {
        uint8_t& d = row[x * 3 + k];
        d = static_cast<uint8_t>((d * (256 - a) + src[k] * a + 128) >> 8);
      }
    }
  }
}

Image Downsample(const Image& image, int factor) {
  SB_CHECK(factor >= 1, "factor " << factor);
  if (factor == 1) return image;
  SB_CHECK(image.width % factor == 0 && image.height % factor == 0,
           image.width << "x" << image.height << " not a multiple of " << factor);
  Image out(image.width / factor, image.height / factor);
  const int n = factor * factor;
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      int sum[3] = {0, 0, 0};
      for (int dy = 0; dy < factor; ++dy) {
        const uint8_t* p = image.rgb.data() +
                           ((static_cast<size_t>(y * factor + dy)) * image.width + x * factor) * 3;
        for (int dx = 0; dx < factor; ++dx) {
          sum[0] += p[dx * 3];
          sum[1] += p[dx * 3 + 1];
          sum[2] += p[dx * 3 + 2];
        }
      }
      uint8_t* q = out.rgb.data() + (static_cast<size_t>(y) * out.width + x) * 3;
      for (int k = 0; k < 3; ++k) q[k] = static_cast<uint8_t>((sum[k] + n / 2) / n);
    }
  }
  return out;
}

Image Resize(const Image& image, int width, int height) {
  SB_CHECK(width > 0 && height > 0 && !image.empty(), "resize to " << width << "x" << height);
  Image out(width, height);
  const double sx = static_cast<double>(image.width) / width;
  const double sy = static_cast<double>(image.height) / height;
  for (int y = 0; y < height; ++y) {
    const int y0 = static_cast<int>(std::floor(y * sy));
    const int y1 =
        std::max(y0 + 1, std::min(image.height, static_cast<int>(std::floor((y + 1) * sy))));
    for (int x = 0; x < width; ++x) {
      const int x0 = static_cast<int>(std::floor(x * sx));
      const int x1 =
          std::max(x0 + 1, std::min(image.width, static_cast<int>(std::floor((x + 1) * sx))));
      long sum[3] = {0, 0, 0};
      for (int yy = y0; yy < y1; ++yy) {
        const uint8_t* p = image.rgb.data() + (static_cast<size_t>(yy) * image.width + x0) * 3;
        for (int xx = 0; xx < x1 - x0; ++xx) {
          sum[0] += p[xx * 3];
          sum[1] += p[xx * 3 + 1];
          sum[2] += p[xx * 3 + 2];
        }
      }
      const long n = static_cast<long>(x1 - x0) * (y1 - y0);
      out.Set(
          x, y,
          {static_cast<uint8_t>((sum[0] + n / 2) / n), static_cast<uint8_t>((sum[1] + n / 2) / n),
           static_cast<uint8_t>((sum[2] + n / 2) / n)});
    }
  }
  return out;
}

void Blit(const Image& src, int x, int y, Image* dst) {
  for (int sy = 0; sy < src.height; ++sy) {
    const int dy = y + sy;
    if (dy < 0 || dy >= dst->height) continue;
    for (int sx = 0; sx < src.width; ++sx) {
      const int dx = x + sx;
      if (dx < 0 || dx >= dst->width) continue;
      dst->Set(dx, dy, src.At(sx, sy));
    }
  }
}

std::string EncodePng(const Image& image) {
  SB_CHECK(!image.empty(), "empty image");
  std::string out;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size);
  };
  const int ok = stbi_write_png_to_func(append, &out, image.width, image.height, 3,
                                        image.rgb.data(), image.width * 3);
  SB_CHECK(ok != 0, "stbi_write_png_to_func failed");
  return out;
}

void WritePng(const std::string& path, const Image& image) {
  CheckWritable(path);
  WriteFileAtomic(path, EncodePng(image));
}

}  // namespace sb::render
