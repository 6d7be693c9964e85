// The backdrop photograph at a given time: the scene's equirectangular panorama with the
// scheduled changes (regions covered by crops of other photos) that are active then, and for a
// box room the flat photo on each of its faces, cut from that panorama.
// Column u of the W-wide panorama looks at azimuth rotation + pi * (1 - 2 (u + 0.5) / W);
// row v at elevation pi / 2 - pi * (v + 0.5) / H.
#pragma once

#include "Simulator/Scene.h"

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace tessera
{
/**
 * A flat face of a box room (a wall, the floor or the ceiling), a rectangle in the global
 * frame seen from inside: texel (column c, row r) of its W x H photo lies at
 * corner + (c + 0.5) / W * right + (1 - (r + 0.5) / H) * up.
 */
struct RoomFace
{
  Eigen::Vector3f corner = Eigen::Vector3f::Zero(); // bottom left, seen from inside
  Eigen::Vector3f right = Eigen::Vector3f::Zero();  // from there to the bottom right corner
  Eigen::Vector3f up = Eigen::Vector3f::Zero();     // from there to the top left corner
  int width = 0, height = 0;                        // texels
};

class Backdrop
{
public:
  /** Loads the photos of `spec`; throws ConfigError naming a photo that cannot be read. */
  explicit Backdrop(const BackdropSpec& spec);

  /** Bit i set: change i is active at `time` (changes beyond the 64th are ignored). */
  std::uint64_t activeChanges(double time) const;
  /** The panorama (RGB, 8 bit) with the given changes applied. */
  cv::Mat compose(std::uint64_t active) const;

  /** A box room's faces: the walls at +x, +y, -x and -y, the floor, the ceiling (none for other shapes). */
  const std::vector<RoomFace>& faces() const { return faces_; }
  /**
   * Face i's photo (RGB) cut from a composed panorama: each texel shows what the panorama shows
   * in its direction from the photo's centre, centreHeight above the room's centre (which need
   * not be the field's), bilinearly interpolated.
   */
  cv::Mat facePhoto(const cv::Mat& panorama, std::size_t i) const;

  const BackdropSpec& spec() const { return spec_; }
  int width() const { return base.cols; }
  int height() const { return base.rows; }

private:
  BackdropSpec spec_;
  cv::Mat base;                 // RGB
  std::vector<cv::Mat> sources; // RGB, resized to base's size, one per change
  std::vector<RoomFace> faces_;
  std::vector<cv::Mat> faceMaps; // per face: the panorama column and row each texel samples (CV_32FC2)
};
} // namespace tessera
