#pragma once
// A decoded PNG (8-bit greyscale, RGB or RGBA, not interlaced: what
// Chromium's screenshots are), for tests that look at what a page drew.

#include <cstdint>
#include <string>
#include <vector>

namespace fetchworld::test {

struct Rgb {
  int r, g, b;
};

class PngImage {
 public:
  // Throws std::runtime_error for anything else than the forms above.
  explicit PngImage(const std::string& bytes);

  int width() const { return width_; }
  int height() const { return height_; }
  Rgb at(int x, int y) const;

 private:
  int width_ = 0, height_ = 0, channels_ = 0;
  std::vector<std::uint8_t> pixels_;  // rows of width_ * channels_ bytes
};

}  // namespace fetchworld::test
