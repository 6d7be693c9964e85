#include "Simulator/GlShapes.h"

#include "Libs/Math/Angle.h"

#include <Eigen/Geometry>
#include <cmath>
#include <utility>

namespace tessera
{
void groundQuad(float x0, float y0, float x1, float y1)
{
  glNormal3f(0.f, 0.f, 1.f);
  glVertex3f(x0, y0, 0.f);
  glVertex3f(x1, y0, 0.f);
  glVertex3f(x1, y1, 0.f);
  glVertex3f(x0, y1, 0.f);
}

void groundRing(float cx, float cy, float inner, float outer, int segments)
{
  glBegin(GL_QUAD_STRIP);
  glNormal3f(0.f, 0.f, 1.f);
  for(int i = 0; i <= segments; ++i)
  {
    const float a = 2.f * pi * static_cast<float>(i) / static_cast<float>(segments);
    glVertex3f(cx + inner * std::cos(a), cy + inner * std::sin(a), 0.f);
    glVertex3f(cx + outer * std::cos(a), cy + outer * std::sin(a), 0.f);
  }
  glEnd();
}

void box(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi)
{
  const float x0 = lo.x(), y0 = lo.y(), z0 = lo.z(), x1 = hi.x(), y1 = hi.y(), z1 = hi.z();
  glBegin(GL_QUADS);
  glNormal3f(1, 0, 0), glVertex3f(x1, y0, z0), glVertex3f(x1, y1, z0), glVertex3f(x1, y1, z1), glVertex3f(x1, y0, z1);
  glNormal3f(-1, 0, 0), glVertex3f(x0, y1, z0), glVertex3f(x0, y0, z0), glVertex3f(x0, y0, z1), glVertex3f(x0, y1, z1);
  glNormal3f(0, 1, 0), glVertex3f(x1, y1, z0), glVertex3f(x0, y1, z0), glVertex3f(x0, y1, z1), glVertex3f(x1, y1, z1);
  glNormal3f(0, -1, 0), glVertex3f(x0, y0, z0), glVertex3f(x1, y0, z0), glVertex3f(x1, y0, z1), glVertex3f(x0, y0, z1);
  glNormal3f(0, 0, 1), glVertex3f(x0, y0, z1), glVertex3f(x1, y0, z1), glVertex3f(x1, y1, z1), glVertex3f(x0, y1, z1);
  glNormal3f(0, 0, -1), glVertex3f(x0, y1, z0), glVertex3f(x1, y1, z0), glVertex3f(x1, y0, z0), glVertex3f(x0, y0, z0);
  glEnd();
}

void cylinder(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float radius, int segments)
{
  const Eigen::Vector3f axis = (b - a).normalized();
  const Eigen::Vector3f u = axis.unitOrthogonal(), v = axis.cross(u);
  glBegin(GL_QUAD_STRIP);
  for(int i = 0; i <= segments; ++i)
  {
    const float t = 2.f * pi * static_cast<float>(i) / static_cast<float>(segments);
    const Eigen::Vector3f n = std::cos(t) * u + std::sin(t) * v;
    glNormal3fv(n.data());
    const Eigen::Vector3f p = a + radius * n, q = b + radius * n;
    glVertex3fv(q.data());
    glVertex3fv(p.data());
  }
  glEnd();
  for(const auto& [centre, normal] : {std::pair{a, Eigen::Vector3f(-axis)}, std::pair{b, axis}})
  {
    glBegin(GL_TRIANGLE_FAN);
    glNormal3fv(normal.data());
    glVertex3fv(centre.data());
    for(int i = 0; i <= segments; ++i)
    {
      const float t =
          2.f * pi * static_cast<float>(normal.dot(axis) > 0 ? i : segments - i) / static_cast<float>(segments);
      const Eigen::Vector3f p = centre + radius * (std::cos(t) * u + std::sin(t) * v);
      glVertex3fv(p.data());
    }
    glEnd();
  }
}

void sphere(float radius, int slices, int stacks, const std::function<Colour(const Eigen::Vector3f&)>& paint)
{
  for(int j = 0; j < stacks; ++j)
  {
    glBegin(GL_QUAD_STRIP);
    for(int i = 0; i <= slices; ++i)
      for(int k : {j + 1, j})
      {
        const float el = -0.5f * pi + pi * static_cast<float>(k) / static_cast<float>(stacks);
        const float az = 2.f * pi * static_cast<float>(i) / static_cast<float>(slices);
        const Eigen::Vector3f n(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
        colour(paint(n));
        glNormal3fv(n.data());
        const Eigen::Vector3f p = radius * n;
        glVertex3fv(p.data());
      }
    glEnd();
  }
}
} // namespace tessera
