#include "Simulator/BackdropDrawing.h"

#include "Libs/Math/Angle.h"
#include "Simulator/GlShapes.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace tessera
{
namespace
{
GLuint makeTexture(GLint wrapS)
{
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrapS);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return texture;
}

void upload(GLuint texture, const cv::Mat& rgb)
{
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, static_cast<GLint>(rgb.step / 3));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, rgb.cols, rgb.rows, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb.data);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
}

/** A box room's faces, each with its photo. */
void drawFaces(const std::vector<RoomFace>& faces, const std::vector<GLuint>& textures)
{
  for(std::size_t i = 0; i < faces.size(); ++i)
  {
    // Texture rows run from the top of the face down (RoomFace).
    const RoomFace& f = faces[i];
    glBindTexture(GL_TEXTURE_2D, textures[i]);
    glBegin(GL_QUADS);
    for(const auto& [s, t] : {std::pair{0.f, 0.f}, std::pair{1.f, 0.f}, std::pair{1.f, 1.f}, std::pair{0.f, 1.f}})
    {
      const Eigen::Vector3f p = f.corner + s * f.right + t * f.up;
      glTexCoord2f(s, 1.f - t);
      glVertex3fv(p.data());
    }
    glEnd();
  }
}

/** The panorama on a lat-long grid of the backdrop's sphere or cylinder. */
void drawPanorama(const BackdropSpec& b, GLuint texture)
{
  const int columns = 96, rows = 48;
  const float maxElevation = b.shape == BackdropShape::sphere ? 0.5f * pi : 1.25f;
  glBindTexture(GL_TEXTURE_2D, texture);
  for(int j = 0; j < rows; ++j)
  {
    glBegin(GL_QUAD_STRIP);
    for(int i = 0; i <= columns; ++i)
      for(int k : {j, j + 1})
      {
        const float u = static_cast<float>(i) / columns, v = static_cast<float>(k) / rows;
        const float az = b.rotation + pi * (1.f - 2.f * u);
        const float el = std::clamp(0.5f * pi - pi * v, -maxElevation, maxElevation);
        Eigen::Vector3f p;
        if(b.shape == BackdropShape::sphere)
          p = {b.radius * std::cos(el) * std::cos(az), b.radius * std::cos(el) * std::sin(az),
               b.centreHeight + b.radius * std::sin(el)};
        else
          p = {b.radius * std::cos(az), b.radius * std::sin(az), b.centreHeight + b.radius * std::tan(el)};
        glTexCoord2f(u, v);
        glVertex3fv(p.data());
      }
    glEnd();
  }
}
} // namespace

BackdropDrawing::BackdropDrawing(const Backdrop& backdrop) : backdrop(backdrop)
{
  const std::vector<RoomFace>& faces = backdrop.faces();
  if(faces.empty())
    panoramaTexture = makeTexture(GL_REPEAT);
  for(std::size_t i = 0; i < faces.size(); ++i)
    faceTextures.push_back(makeTexture(GL_CLAMP_TO_EDGE));
  update(0.0);
  list = compileList(
      [&]
      {
        glColor3f(1.f, 1.f, 1.f);
        if(faces.empty())
          drawPanorama(backdrop.spec(), panoramaTexture);
        else
          drawFaces(faces, faceTextures);
      });
}

void BackdropDrawing::draw(double time)
{
  update(time);
  glEnable(GL_TEXTURE_2D);
  glCallList(list);
  glDisable(GL_TEXTURE_2D);
}

void BackdropDrawing::update(double time)
{
  const std::uint64_t active = backdrop.activeChanges(time);
  if(active == state)
    return;
  const cv::Mat rgb = backdrop.compose(active);
  if(backdrop.faces().empty())
    upload(panoramaTexture, rgb);
  for(std::size_t i = 0; i < backdrop.faces().size(); ++i)
    upload(faceTextures[i], backdrop.facePhoto(rgb, i));
  state = active;
}
} // namespace tessera
