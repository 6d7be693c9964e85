#include "Simulator/DisplayLists.h"

#include "Simulator/GlShapes.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tessera
{
namespace
{
constexpr Colour carpetGreen{0.16f, 0.50f, 0.18f};
constexpr Colour lineWhite{0.93f, 0.93f, 0.93f};
constexpr Colour goalYellow{0.92f, 0.80f, 0.10f};
constexpr Colour goalWhite{0.96f, 0.96f, 0.96f};
constexpr Colour netGrey{0.85f, 0.85f, 0.85f};
constexpr Colour bodyWhite{0.90f, 0.90f, 0.92f};
constexpr Colour jointGrey{0.45f, 0.46f, 0.50f};
constexpr Colour ballOrange{1.00f, 0.42f, 0.05f};
constexpr Colour teamColours[2] = {{0.10f, 0.30f, 0.90f}, {0.90f, 0.12f, 0.12f}};
constexpr Colour wallGrey{0.78f, 0.78f, 0.80f};
} // namespace

GLuint compileField(const FieldDimensions& f)
{
  // Carpet and lines are unlit: a lab's carpet looks evenly lit, and flat shading keeps
  // its colour exactly what the scene says.
  return compileList(
      [&]
      {
        colour(carpetGreen);
        glBegin(GL_QUADS);
        groundQuad(-f.carpetHalfLength(), -f.carpetHalfWidth(), f.carpetHalfLength(), f.carpetHalfWidth());
        glEnd();
        // Lines lie on the carpet; drawn without depth test right after it (see Renderer::drawWorld).
        colour(lineWhite);
        const float l = f.halfLength(), w = f.halfWidth(), lw = f.lineWidth;
        glBegin(GL_QUADS);
        groundQuad(-l, w - lw, l, w);
        groundQuad(-l, -w, l, -w + lw);
        groundQuad(-l, -w + lw, -l + lw, w - lw);
        groundQuad(l - lw, -w + lw, l, w - lw);
        groundQuad(-0.5f * lw, -w + lw, 0.5f * lw, w - lw);
        for(const float side : {-1.f, 1.f})
        {
          auto area = [&](float length, float width)
          {
            if(length <= 0.f || width <= 0.f)
              return;
            const float front = side * (l - length), goal = side * (l - lw);
            const float x0 = std::min(front, goal), x1 = std::max(front, goal);
            if(side > 0)
              groundQuad(front, -0.5f * width, front + lw, 0.5f * width);
            else
              groundQuad(front - lw, -0.5f * width, front, 0.5f * width);
            groundQuad(x0, 0.5f * width - lw, x1, 0.5f * width);
            groundQuad(x0, -0.5f * width, x1, -0.5f * width + lw);
          };
          area(f.penaltyAreaLength, f.penaltyAreaWidth);
          area(f.goalAreaLength, f.goalAreaWidth);
          const float mark = side * (l - f.penaltyMarkDistance), half = 0.05f;
          groundQuad(mark - half, -0.5f * lw, mark + half, 0.5f * lw);
          groundQuad(mark - 0.5f * lw, -half, mark + 0.5f * lw, -0.5f * lw);
          groundQuad(mark - 0.5f * lw, 0.5f * lw, mark + 0.5f * lw, half);
        }
        groundQuad(-0.05f, -0.5f * lw, -0.5f * lw, 0.5f * lw);
        groundQuad(0.5f * lw, -0.5f * lw, 0.05f, 0.5f * lw);
        glEnd();
        groundRing(0.f, 0.f, f.centreCircleRadius - 0.5f * lw, f.centreCircleRadius + 0.5f * lw, 96);
      });
}

GLuint compileGoals(const FieldDimensions& f)
{
  return compileList(
      [&]
      {
        for(const float side : {-1.f, 1.f})
        {
          const float x = side * goalPostX(f), y = f.goalPostY(), r = f.goalPostRadius;
          const float top = f.goalHeight + 2.f * r, back = x + side * f.goalDepth;
          colour(f.goalColour == GoalColour::yellow ? goalYellow : goalWhite);
          cylinder({x, -y, 0.f}, {x, -y, top}, r, 16);
          cylinder({x, y, 0.f}, {x, y, top}, r, 16);
          cylinder({x, -y - r, f.goalHeight + r}, {x, y + r, f.goalHeight + r}, r, 16);
          colour(netGrey);
          const float s = 0.015f;
          for(const float yy : {-y, y})
          {
            cylinder({x, yy, f.goalHeight + r}, {back, yy, f.goalHeight + r}, s, 8);
            cylinder({back, yy, 0.f}, {back, yy, f.goalHeight + r}, s, 8);
          }
          cylinder({back, -y, f.goalHeight + r}, {back, y, f.goalHeight + r}, s, 8);
        }
      });
}

GLuint compileWalls(const RoomWalls& walls)
{
  const Eigen::Vector2f low = walls.low(), high = walls.high();
  const float h = walls.height;
  const float t = wallThickness;
  return compileList(
      [&]
      {
        colour(wallGrey);
        box({high.x(), low.y() - t, 0.f}, {high.x() + t, high.y() + t, h});
        box({low.x() - t, low.y() - t, 0.f}, {low.x(), high.y() + t, h});
        box({low.x(), high.y(), 0.f}, {high.x(), high.y() + t, h});
        box({low.x(), low.y() - t, 0.f}, {high.x(), low.y(), h});
      });
}

GLuint compileBall(const FieldDimensions& f)
{
  return compileList(
      [&]
      {
        if(f.ballColour == BallColour::orange)
          sphere(f.ballRadius, 20, 12, [](const Eigen::Vector3f&) { return ballOrange; });
        else
        {
          // Black patches around the 12 vertices of an icosahedron, like a football's pentagons.
          const float g = 0.5f * (1.f + std::sqrt(5.f));
          std::vector<Eigen::Vector3f> vertices;
          for(const float a : {-1.f, 1.f})
            for(const float b : {-g, g})
            {
              vertices.push_back(Eigen::Vector3f(0.f, a, b).normalized());
              vertices.push_back(Eigen::Vector3f(a, b, 0.f).normalized());
              vertices.push_back(Eigen::Vector3f(b, 0.f, a).normalized());
            }
          sphere(f.ballRadius, 32, 20,
                 [vertices](const Eigen::Vector3f& n)
                 {
                   for(const Eigen::Vector3f& v : vertices)
                     if(n.dot(v) > 0.93f)
                       return Colour{0.08f, 0.08f, 0.08f};
                   return Colour{0.97f, 0.97f, 0.97f};
                 });
        }
      });
}

GLuint compileBody(float standHipHeight, const RobotDimensions& dimensions, int team)
{
  const float hip = standHipHeight, neck = dimensions.hipToNeckLength;
  return compileList(
      [&]
      {
        for(const float side : {-1.f, 1.f})
        {
          const float y = side * dimensions.yHipOffset;
          colour(bodyWhite);
          box({-0.045f, y - 0.04f, -hip + 0.10f}, {0.05f, y + 0.04f, -0.01f});         // thigh and knee
          box({-0.04f, y - 0.035f, -hip + 0.03f}, {0.045f, y + 0.035f, -hip + 0.11f}); // shin
          box({-0.055f, y - 0.045f, -hip}, {0.105f, y + 0.045f, -hip + 0.03f});        // foot
          colour(jointGrey);
          box({-0.03f, side > 0 ? 0.075f : -0.125f, 0.02f}, {0.035f, side > 0 ? 0.125f : -0.075f, neck - 0.02f}); // arm
          colour(bodyWhite);
          box({-0.035f, side > 0 ? 0.08f : -0.13f, neck - 0.07f},
              {0.04f, side > 0 ? 0.13f : -0.08f, neck - 0.005f}); // shoulder
        }
        colour(jointGrey);
        box({-0.05f, -0.07f, -0.03f}, {0.045f, 0.07f, 0.05f}); // hips
        colour(teamColours[team]);
        box({-0.055f, -0.077f, 0.04f}, {0.06f, 0.077f, neck - 0.06f}); // jersey over the chest
        colour(bodyWhite);
        box({-0.05f, -0.075f, neck - 0.065f}, {0.055f, 0.075f, neck - 0.015f}); // shoulders and neck
      });
}

GLuint compileHead()
{
  return compileList(
      [&]
      {
        colour(bodyWhite);
        box({-0.055f, -0.065f, 0.005f}, {0.055f, 0.065f, 0.125f});
        colour(jointGrey);
        box({0.055f, -0.045f, 0.035f}, {0.06f, 0.045f, 0.075f}); // the visor with the eyes
      });
}

GLuint compileMarker(int team)
{
  return compileList(
      [&]
      {
        colour(teamColours[team]);
        glBegin(GL_TRIANGLES);
        glNormal3f(0, 0, 1);
        glVertex3f(0.26f, 0.f, 0.f), glVertex3f(-0.12f, 0.14f, 0.f), glVertex3f(-0.12f, -0.14f, 0.f);
        glEnd();
      });
}
} // namespace tessera
