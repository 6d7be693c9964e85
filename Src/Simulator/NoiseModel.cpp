#include "Simulator/NoiseModel.h"

#include "Framework/Validation.h"

namespace tessera
{
void NoiseModel::validate() const
{
  // Upper bounds far above anything realistic: they catch degrees given for radians.
  checkRange("sway.stepDuration", sway.stepDuration, 0.05f, 2.f);
  checkRange("sway.roll", sway.roll, 0.f, 0.3f);
  checkRange("sway.pitch", sway.pitch, 0.f, 0.3f);
  checkRange("sway.variation", sway.variation, 0.f, 1.f);
  checkRange("inertial.bias", inertial.bias, 0.f, 0.2f);
  checkRange("inertial.noise", inertial.noise, 0.f, 0.2f);
  checkRange("inertial.lag", inertial.lag, 0.f, 0.5f);
  checkRange("headJoints", headJoints, 0.f, 0.2f);
  checkRange("cameraMount.tilt", cameraMount.tilt, 0.f, 0.2f);
  checkRange("cameraMount.roll", cameraMount.roll, 0.f, 0.2f);
  checkRange("cameraMount.pan", cameraMount.pan, 0.f, 0.2f);
  checkRange("image.luma", image.luma, 0.f, 64.f);
  checkRange("image.chroma", image.chroma, 0.f, 64.f);
}

std::mt19937 robotRandom(std::uint32_t seed, int team, int number, NoiseSource source)
{
  std::seed_seq sequence{seed, static_cast<std::uint32_t>(team), static_cast<std::uint32_t>(number),
                         static_cast<std::uint32_t>(source)};
  return std::mt19937(sequence);
}
} // namespace tessera
