// The spectators in the GL context: their cut-out figures as textures (made once), each
// person drawn as an upright quad at its feet that turns to face the camera, cut out by the
// texture's alpha. Nearest texel, no blending: a pixel shows the figure exactly where the
// ray through its centre meets an opaque texel of the quad (what the occlusion test checks).
#pragma once

#include "Simulator/SpectatorFigure.h"
#include "Simulator/Spectators.h"

#include <GL/gl.h>

#include <Eigen/Core>
#include <vector>

namespace tessera
{
/** The quad a person is drawn on, seen from `camera`: feet centre, unit vector along the texture's columns. */
struct FigureQuad
{
  Eigen::Vector3f base;  // feet, middle of the figure
  Eigen::Vector3f right; // horizontal, perpendicular to the line of sight, along increasing columns
  float width, height;   // m
};
FigureQuad figureQuad(const PersonPose& person, const Eigen::Vector3f& camera);

class SpectatorDrawing
{
public:
  /** Makes the figures drawn from `seed` in the current GL context. */
  explicit SpectatorDrawing(std::uint32_t seed);
  /** Draws `people` as seen from `camera` (global frame); restores culling and alpha test. */
  void draw(const std::vector<PersonPose>& people, const Eigen::Vector3f& camera) const;

private:
  std::vector<GLuint> textures;
};
} // namespace tessera
