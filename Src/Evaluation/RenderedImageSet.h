// A simulated robot's camera pictures in the layout logimport reads: a folder of JPEG or PNG
// images and its table (Platform/Import/ImageTable.h) with the true poses, taken at random
// places on the field with random head yaw; optionally also the log of the same frames as
// the simulator delivers them (YUV422 straight from the renderer). Importing the folder and
// evaluating both logs with compasseval --log tells what the pictures' encoding costs.
#pragma once

#include "Framework/Config.h"
#include "Representations/Configuration/CameraCalibration.h"

#include <cstdint>
#include <filesystem>
#include <string>

namespace tessera
{
struct RenderedImageSetSetup
{
  std::filesystem::path scene;
  ConfigOptions config;                          // robot, location (default: the scene's)
  int team = 1, number = 1;                      // the scene's robot that takes the pictures
  std::filesystem::path folder;                  // gets images.csv and the images
  int poses = 100;                               // pictures
  std::uint32_t seed = 1;                        // of the poses
  float headYawRange = 1.5f;                     // rad, head yaw uniform in +-range
  float headPitchLow = 0.f, headPitchHigh = 0.f; // rad, head pitch uniform in [low, high] (equal: that pitch)
  // How the camera really is, unknown to the table and the log (they keep the camera model):
  // with `offCamera`, the upper camera sits off its mount by `cameraOffset` (instead of the
  // scene's noise draw), and opening angles > 0 are its lens's (0: the model's). A camera
  // calibration is tested by finding them again.
  bool offCamera = false;
  CameraCorrection cameraOffset; // rad
  float openingAngleWidth = 0.f, openingAngleHeight = 0.f;
  std::string format = "jpg"; // "jpg" or "png"
  int jpegQuality = 90;       // 1..100
  std::filesystem::path log;  // "": none; else the rendered frames as a log

  /** Ranges checked, the key named in the error. */
  void validate() const;
};

/** Renders and writes the set (the table atomically, last); returns the number of pictures. */
int writeRenderedImageSet(const RenderedImageSetSetup& setup);
} // namespace tessera
