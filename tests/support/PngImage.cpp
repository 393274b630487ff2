#include "PngImage.h"

#include <zlib.h>

#include <cstdlib>
#include <stdexcept>

namespace fetchworld::test {
namespace {
std::uint32_t be32(const std::string& s, std::size_t at) {
  return (std::uint32_t(std::uint8_t(s[at])) << 24) |
         (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}
}  // namespace

PngImage::PngImage(const std::string& bytes) {
  if (bytes.size() < 8 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) {
    throw std::runtime_error("not a PNG");
  }
  std::string compressed;
  for (std::size_t at = 8; at + 12 <= bytes.size();) {
    const std::uint32_t length = be32(bytes, at);
    const std::string type = bytes.substr(at + 4, 4);
    if (at + 12 + length > bytes.size()) throw std::runtime_error("truncated PNG chunk");
    if (type == "IHDR") {
      width_ = static_cast<int>(be32(bytes, at + 8));
      height_ = static_cast<int>(be32(bytes, at + 12));
      const int depth = std::uint8_t(bytes[at + 16]), colour = std::uint8_t(bytes[at + 17]);
      const int interlace = std::uint8_t(bytes[at + 20]);
      if (depth != 8 || interlace != 0 || (colour != 0 && colour != 2 && colour != 6)) {
        throw std::runtime_error("unsupported PNG form");
      }
      channels_ = colour == 0 ? 1 : colour == 2 ? 3 : 4;
    } else if (type == "IDAT") {
      compressed += bytes.substr(at + 8, length);
    }
    at += 12 + length;
  }
  if (channels_ == 0) throw std::runtime_error("PNG without IHDR");
  const std::size_t stride = static_cast<std::size_t>(width_) * channels_;
  std::vector<std::uint8_t> raw((stride + 1) * height_);
  uLongf size = raw.size();
  if (uncompress(raw.data(), &size, reinterpret_cast<const Bytef*>(compressed.data()),
                 compressed.size()) != Z_OK ||
      size != raw.size()) {
    throw std::runtime_error("PNG data does not inflate to its size");
  }
  pixels_.assign(stride * height_, 0);
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t filter = raw[y * (stride + 1)];
    const std::uint8_t* in = &raw[y * (stride + 1) + 1];
    std::uint8_t* out = &pixels_[y * stride];
    const std::uint8_t* up = y > 0 ? &pixels_[(y - 1) * stride] : nullptr;
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= std::size_t(channels_) ? out[i - channels_] : 0;
      const int b = up ? up[i] : 0;
      const int c = (up && i >= std::size_t(channels_)) ? up[i - channels_] : 0;
      int predicted = 0;
      switch (filter) {
        case 0:
          predicted = 0;
          break;
        case 1:
          predicted = a;
          break;
        case 2:
          predicted = b;
          break;
        case 3:
          predicted = (a + b) / 2;
          break;
        case 4:
          predicted = paeth(a, b, c);
          break;
        default:
          throw std::runtime_error("bad PNG filter");
      }
      out[i] = static_cast<std::uint8_t>(in[i] + predicted);
    }
  }
}

Rgb PngImage::at(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_)
    throw std::out_of_range("pixel outside the image");
  const std::uint8_t* p = &pixels_[(static_cast<std::size_t>(y) * width_ + x) * channels_];
  return channels_ == 1 ? Rgb{p[0], p[0], p[0]} : Rgb{p[0], p[1], p[2]};
}

}  // namespace fetchworld::test
