// The renderer's shapes in fixed-function GL, drawn in immediate mode (to be compiled into
// display lists): quads and rings on the ground, boxes, closed cylinders, spheres with vertex
// colours, and display lists of them. Each needs a current context; normals point outwards.
#pragma once

#include <GL/gl.h>

#include <Eigen/Core>
#include <array>
#include <functional>

namespace tessera
{
using Colour = std::array<float, 3>;

inline void colour(const Colour& c)
{
  glColor3f(c[0], c[1], c[2]);
}

/** Compiles what `draw` draws into a new display list; returns the list's name. */
template <typename Draw> GLuint compileList(Draw draw)
{
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  draw();
  glEndList();
  return list;
}

/** A flat quad on the ground (z = 0), counter-clockwise seen from above; inside glBegin(GL_QUADS). */
void groundQuad(float x0, float y0, float x1, float y1);
/** A flat ring on the ground around (cx, cy). */
void groundRing(float cx, float cy, float inner, float outer, int segments);
/** An axis-aligned box between the corners `lo` and `hi`. */
void box(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi);
/** A closed cylinder from a to b. */
void cylinder(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float radius, int segments);
/** A sphere around the origin whose vertex colours come from `paint(direction)`. */
void sphere(float radius, int slices, int stacks, const std::function<Colour(const Eigen::Vector3f&)>& paint);
} // namespace tessera
