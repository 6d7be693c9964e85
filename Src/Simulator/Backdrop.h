// The backdrop photograph at a given time: the scene's equirectangular panorama with the
// scheduled changes (regions covered by crops of other photos) that are active then.
// Column u of the W-wide panorama looks at azimuth rotation + pi * (1 - 2 (u + 0.5) / W);
// row v at elevation pi / 2 - pi * (v + 0.5) / H.
#pragma once

#include "Simulator/Scene.h"

#include <cstdint>
#include <opencv2/core.hpp>

namespace tessera
{
class Backdrop
{
public:
  /** Loads the photos of `spec`; throws ConfigError naming a photo that cannot be read. */
  explicit Backdrop(const BackdropSpec& spec);

  /** Bit i set: change i is active at `time` (changes beyond the 64th are ignored). */
  std::uint64_t activeChanges(double time) const;
  /** The panorama (RGB, 8 bit) with the given changes applied. */
  cv::Mat compose(std::uint64_t active) const;

  const BackdropSpec& spec() const { return spec_; }
  int width() const { return base.cols; }
  int height() const { return base.rows; }

private:
  BackdropSpec spec_;
  cv::Mat base;                 // RGB
  std::vector<cv::Mat> sources; // RGB, resized to base's size, one per change
};
} // namespace tessera
