#include "Simulator/SpectatorDrawing.h"

#include <cmath>

namespace tessera
{
FigureQuad figureQuad(const PersonPose& person, const Eigen::Vector3f& camera)
{
  Eigen::Vector2f towardsCamera = camera.head<2>() - person.position;
  if(towardsCamera.norm() < 1e-4f)
    towardsCamera = Eigen::Vector2f::UnitX();
  towardsCamera.normalize();
  // Columns run to the viewer's right: looking along -towardsCamera, right is towardsCamera turned by +90 deg.
  const Eigen::Vector3f right(-towardsCamera.y(), towardsCamera.x(), 0.f);
  return {Eigen::Vector3f(person.position.x(), person.position.y(), 0.f), right,
          person.height * SpectatorFigure::aspect(), person.height};
}

SpectatorDrawing::SpectatorDrawing(std::uint32_t seed)
{
  textures.resize(spectatorFigureCount);
  glGenTextures(spectatorFigureCount, textures.data());
  for(int i = 0; i < spectatorFigureCount; ++i)
  {
    const SpectatorFigure figure = makeSpectatorFigure(seed, i);
    glBindTexture(GL_TEXTURE_2D, textures[static_cast<std::size_t>(i)]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, SpectatorFigure::width, SpectatorFigure::height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, figure.rgba.data());
  }
}

void SpectatorDrawing::draw(const std::vector<PersonPose>& people, const Eigen::Vector3f& camera) const
{
  if(people.empty())
    return;
  // The quad turns to the camera, so its winding does too: no culling. Unlit: the figure is shaded already.
  glDisable(GL_CULL_FACE);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.5f);
  glEnable(GL_TEXTURE_2D);
  glColor3f(1.f, 1.f, 1.f);
  for(const PersonPose& person : people)
  {
    const FigureQuad q = figureQuad(person, camera);
    const Eigen::Vector3f left = q.base - 0.5f * q.width * q.right, right = q.base + 0.5f * q.width * q.right;
    const Eigen::Vector3f up(0.f, 0.f, q.height);
    glBindTexture(GL_TEXTURE_2D, textures[static_cast<std::size_t>(person.figure % spectatorFigureCount)]);
    glBegin(GL_QUADS);
    // Texture rows run from the head (t = 0) down to the feet (t = 1).
    glTexCoord2f(0.f, 1.f);
    glVertex3fv(left.data());
    glTexCoord2f(1.f, 1.f);
    glVertex3fv(right.data());
    glTexCoord2f(1.f, 0.f);
    glVertex3fv(Eigen::Vector3f(right + up).data());
    glTexCoord2f(0.f, 0.f);
    glVertex3fv(Eigen::Vector3f(left + up).data());
    glEnd();
  }
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_ALPHA_TEST);
  glEnable(GL_CULL_FACE);
}
} // namespace tessera
