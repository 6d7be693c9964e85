// The NAO camera's auto exposure and auto white balance, simulated. What is public about the
// camera (Aldebaran's NAO documentation, "Video camera"): an Aptina MT9M114 system-on-chip
// sensor delivering YUV422 at up to 30 frames a second, with auto exposure and auto white
// balance done on the chip; with auto exposure on, the "Brightness" setting (0..255, default
// 55) is the target the exposure is driven to. How fast the chip converges is not
// documented; the scene sets it as a reaction time (default 0.5 s, 15 frames at 30 Hz, an
// assumption of this simulator, not a figure of the camera's).
//
// The model: the renderer's picture is the scene's light as an sRGB-encoded value; the
// sensor is linear, so exposure and white balance are gains on linear RGB before the gamma
// curve, and they clip at full scale. After each frame the camera measures what it delivered
// and moves its gains towards the ones that would have hit its targets (mean luma for the
// exposure, neutral near-grey pixels for the white balance), by the fraction of the way that
// makes an exponential approach remove 95 % of the (logarithmic) error within the reaction time.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace tessera
{
struct Image;

/** The camera's automatics, scene key "camera". */
struct CameraAutomatics
{
  bool autoExposure = true;
  bool autoWhiteBalance = true;
  float targetLuma = 110.f;  // mean Y (0..255) the exposure is driven to
  float reactionTime = 0.5f; // s in which 95 % of a step's (logarithmic) error is taken out
  float minExposure = 0.25f; // range of the exposure gain (times the nominal exposure)
  float maxExposure = 4.f;
  float greyChroma = 32.f;   // |U - 128| + |V - 128| below which a pixel counts as near grey for the white balance
  float maxColourGain = 2.f; // red and blue gains stay within [1 / this, this] of green's

  /** Throws ConfigError naming `origin` and the key of a value out of range. */
  void validate(const std::string& origin = "camera") const;
};

/** One camera's exposure and white balance state. */
class CameraExposure
{
public:
  explicit CameraExposure(const CameraAutomatics& automatics = {});

  /** The gains on linear RGB the next frame is taken with: exposure times white balance. */
  Eigen::Vector3f gains() const { return exposure * balance; }
  float exposureGain() const { return exposure; }
  const Eigen::Vector3f& whiteBalance() const { return balance; }

  /** Measures the frame the camera just delivered (taken at `time`, s) and adjusts the gains. */
  void update(const Image& image, double time);

private:
  CameraAutomatics automatics;
  float exposure = 1.f;
  Eigen::Vector3f balance = Eigen::Vector3f::Ones(); // green stays 1
  double lastTime = -1.0;                            // negative: no frame yet
};

/** Linear value (0..1) of an sRGB-encoded level (0..255), IEC 61966-2-1. */
float srgbToLinear(float level);
/** The sRGB-encoded level (0..255, unrounded) of a linear value, clipped to 0..1 first. */
float linearToSrgb(float linear);

/**
 * Scales `width` x `height` RGBA pixels (rows `stride` pixels apart) in place by `gains` on
 * linear light: each channel decoded, multiplied, clipped at full scale and encoded again.
 */
void applyLinearGains(std::uint8_t* rgba, int width, int height, int stride, const Eigen::Vector3f& gains);
} // namespace tessera
