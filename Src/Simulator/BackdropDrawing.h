// The backdrop as the renderer draws it: the composed photos as textures, on a box room's
// faces or on a lat-long grid whose texture coordinates follow the panorama's columns and
// rows (Backdrop.h), on a sphere or on a cylinder (elevation through tan). The textures are
// composed again only when the set of active changes switches. Lives in the GL context that
// was current when it was made; draw it there.
#pragma once

#include "Simulator/Backdrop.h"

#include <GL/gl.h>

#include <cstdint>
#include <vector>

namespace tessera
{
class BackdropDrawing
{
public:
  /** Makes the textures with the photos at time 0 and compiles the geometry; `backdrop` must outlive it. */
  explicit BackdropDrawing(const Backdrop& backdrop);

  /** Draws the backdrop as it is at `time` (unlit, textured). */
  void draw(double time);

private:
  void update(double time);

  const Backdrop& backdrop;
  GLuint panoramaTexture = 0;       // the panorama on a sphere or cylinder
  std::vector<GLuint> faceTextures; // a box room's faces' photos
  std::uint64_t state = ~std::uint64_t(0);
  GLuint list = 0;
};
} // namespace tessera
