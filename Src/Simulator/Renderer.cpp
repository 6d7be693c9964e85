#include "Simulator/Renderer.h"

#include "Representations/Infrastructure/Image.h"
#include "Simulator/YuvConversion.h"
#include "Libs/Math/Angle.h"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <array>
#include <cmath>
#include <stdexcept>

namespace tessera
{
namespace
{
using Colour = std::array<float, 3>;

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
constexpr float wallThickness = 0.05f; // m, of plain walls as drawn (a box room's walls are its photos)

void colour(const Colour& c) { glColor3f(c[0], c[1], c[2]); }

/** A flat quad on the ground (z = 0), counter-clockwise seen from above. */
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

/** A closed cylinder from a to b. */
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
      const float t = 2.f * pi * static_cast<float>(normal.dot(axis) > 0 ? i : segments - i) / static_cast<float>(segments);
      const Eigen::Vector3f p = centre + radius * (std::cos(t) * u + std::sin(t) * v);
      glVertex3fv(p.data());
    }
    glEnd();
  }
}

/** A unit-radius sphere whose vertex colours come from `paint(direction)`. */
template <typename Paint> void sphere(float radius, int slices, int stacks, Paint paint)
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

/** Head frame (origin: neck joint) -> torso frame: yaw, then pitch (positive: down). */
Eigen::Isometry3f headToTorso(const RobotDimensions& d, float headYaw, float headPitch)
{
  Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
  t.translate(Eigen::Vector3f(0.f, 0.f, d.hipToNeckLength));
  t.rotate(Eigen::AngleAxisf(headYaw, Eigen::Vector3f::UnitZ()));
  t.rotate(Eigen::AngleAxisf(headPitch, Eigen::Vector3f::UnitY()));
  return t;
}

/** Column-major 4x4 for glLoadMatrixf / glMultMatrixf. */
Eigen::Matrix4f glMatrix(const Eigen::Isometry3f& t) { return t.matrix(); }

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
} // namespace

Eigen::Vector2f overviewArea(const Scene& scene)
{
  Eigen::Vector2f half(scene.field.carpetHalfLength(), scene.field.carpetHalfWidth());
  if(scene.walls)
    half = half.cwiseMax(0.5f * scene.walls->size + Eigen::Vector2f::Constant(wallThickness));
  return half + Eigen::Vector2f::Constant(0.3f);
}

struct Renderer::Gl
{
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer; // RGBA, bottom row first
  int bufferWidth = 0, bufferHeight = 0;
  GLuint backdropTexture = 0;       // the panorama on a sphere or cylinder
  std::vector<GLuint> faceTextures; // a box room's faces' photos
  std::uint64_t backdropState = ~std::uint64_t(0);
  GLuint fieldList = 0, goalList = 0, wallList = 0, backdropList = 0, ballList = 0, bodyList[2] = {0, 0}, headList = 0,
         markerList[2] = {0, 0};
};

Renderer::Renderer(const Scene& scene, const RobotDimensions& dimensions)
    : scene(scene), dimensions(dimensions), backdrop(scene.backdrop), gl(std::make_unique<Gl>())
{
  gl->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if(!gl->context)
    throw std::runtime_error("Renderer: OSMesaCreateContextExt failed (is libosmesa6 installed?)");
  makeCurrent(640, 480);

  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_NORMALIZE);
  const float ambient[] = {scene.light.ambient, scene.light.ambient, scene.light.ambient, 1.f};
  const float diffuse[] = {scene.light.diffuse, scene.light.diffuse, scene.light.diffuse, 1.f};
  const float none[] = {0.f, 0.f, 0.f, 1.f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, none);
  glEnable(GL_LIGHT0);

  const FieldDimensions& f = scene.field;
  // Carpet and lines are unlit: a lab's carpet looks evenly lit, and flat shading keeps
  // its colour exactly what the scene says.
  gl->fieldList = glGenLists(1);
  glNewList(gl->fieldList, GL_COMPILE);
  {
    colour(carpetGreen);
    glBegin(GL_QUADS);
    groundQuad(-f.carpetHalfLength(), -f.carpetHalfWidth(), f.carpetHalfLength(), f.carpetHalfWidth());
    glEnd();
    // Lines lie on the carpet; drawn without depth test right after it (see drawWorld).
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
      auto area = [&](float length, float width) {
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
  }
  glEndList();

  gl->goalList = glGenLists(1);
  glNewList(gl->goalList, GL_COMPILE);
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
  glEndList();

  // Plain walls, if the scene has them: boards standing on the ground just outside their inner faces.
  if(scene.walls)
  {
    const float hx = 0.5f * scene.walls->size.x(), hy = 0.5f * scene.walls->size.y(), h = scene.walls->height;
    const float t = wallThickness;
    gl->wallList = glGenLists(1);
    glNewList(gl->wallList, GL_COMPILE);
    colour(wallGrey);
    box({hx, -hy - t, 0.f}, {hx + t, hy + t, h});
    box({-hx - t, -hy - t, 0.f}, {-hx, hy + t, h});
    box({-hx, hy, 0.f}, {hx, hy + t, h});
    box({-hx, -hy - t, 0.f}, {hx, -hy, h});
    glEndList();
  }

  // The backdrop: a box room's faces with their photos, or a lat-long grid whose texture
  // coordinates follow the panorama's columns and rows (Backdrop.h), on a sphere or on a
  // cylinder (elevation through tan).
  const std::vector<RoomFace>& faces = backdrop.faces();
  if(faces.empty())
    gl->backdropTexture = makeTexture(GL_REPEAT);
  for(std::size_t i = 0; i < faces.size(); ++i)
    gl->faceTextures.push_back(makeTexture(GL_CLAMP_TO_EDGE));
  updateBackdrop(0.0);
  gl->backdropList = glGenLists(1);
  glNewList(gl->backdropList, GL_COMPILE);
  glColor3f(1.f, 1.f, 1.f);
  for(std::size_t i = 0; i < faces.size(); ++i)
  {
    // Texture rows run from the top of the face down (RoomFace).
    const RoomFace& f = faces[i];
    glBindTexture(GL_TEXTURE_2D, gl->faceTextures[i]);
    glBegin(GL_QUADS);
    for(const auto& [s, t] : {std::pair{0.f, 0.f}, std::pair{1.f, 0.f}, std::pair{1.f, 1.f}, std::pair{0.f, 1.f}})
    {
      const Eigen::Vector3f p = f.corner + s * f.right + t * f.up;
      glTexCoord2f(s, 1.f - t);
      glVertex3fv(p.data());
    }
    glEnd();
  }
  if(faces.empty())
  {
    const BackdropSpec& b = scene.backdrop;
    const int columns = 96, rows = 48;
    const float maxElevation = b.shape == BackdropShape::sphere ? 0.5f * pi : 1.25f;
    glBindTexture(GL_TEXTURE_2D, gl->backdropTexture);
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
  glEndList();

  gl->ballList = glGenLists(1);
  glNewList(gl->ballList, GL_COMPILE);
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
    sphere(f.ballRadius, 32, 20, [vertices](const Eigen::Vector3f& n) {
      for(const Eigen::Vector3f& v : vertices)
        if(n.dot(v) > 0.93f)
          return Colour{0.08f, 0.08f, 0.08f};
      return Colour{0.97f, 0.97f, 0.97f};
    });
  }
  glEndList();

  // A NAO in its torso frame (origin: hip centre), legs reaching the ground while it stands.
  const float hip = scene.walk.standHipHeight, neck = dimensions.hipToNeckLength;
  for(int team = 0; team < 2; ++team)
  {
    gl->bodyList[team] = glGenLists(1);
    glNewList(gl->bodyList[team], GL_COMPILE);
    for(const float side : {-1.f, 1.f})
    {
      const float y = side * dimensions.yHipOffset;
      colour(bodyWhite);
      box({-0.045f, y - 0.04f, -hip + 0.10f}, {0.05f, y + 0.04f, -0.01f});           // thigh and knee
      box({-0.04f, y - 0.035f, -hip + 0.03f}, {0.045f, y + 0.035f, -hip + 0.11f});   // shin
      box({-0.055f, y - 0.045f, -hip}, {0.105f, y + 0.045f, -hip + 0.03f});          // foot
      colour(jointGrey);
      box({-0.03f, side > 0 ? 0.075f : -0.125f, 0.02f}, {0.035f, side > 0 ? 0.125f : -0.075f, neck - 0.02f}); // arm
      colour(bodyWhite);
      box({-0.035f, side > 0 ? 0.08f : -0.13f, neck - 0.07f}, {0.04f, side > 0 ? 0.13f : -0.08f, neck - 0.005f}); // shoulder
    }
    colour(jointGrey);
    box({-0.05f, -0.07f, -0.03f}, {0.045f, 0.07f, 0.05f}); // hips
    colour(teamColours[team]);
    box({-0.055f, -0.077f, 0.04f}, {0.06f, 0.077f, neck - 0.06f}); // jersey over the chest
    colour(bodyWhite);
    box({-0.05f, -0.075f, neck - 0.065f}, {0.055f, 0.075f, neck - 0.015f}); // shoulders and neck
    glEndList();

    // What the overview draws on the ground under a robot: a team-coloured arrow, x forward.
    gl->markerList[team] = glGenLists(1);
    glNewList(gl->markerList[team], GL_COMPILE);
    colour(teamColours[team]);
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1);
    glVertex3f(0.26f, 0.f, 0.f), glVertex3f(-0.12f, 0.14f, 0.f), glVertex3f(-0.12f, -0.14f, 0.f);
    glEnd();
    glEndList();
  }
  gl->headList = glGenLists(1);
  glNewList(gl->headList, GL_COMPILE);
  colour(bodyWhite);
  box({-0.055f, -0.065f, 0.005f}, {0.055f, 0.065f, 0.125f});
  colour(jointGrey);
  box({0.055f, -0.045f, 0.035f}, {0.06f, 0.045f, 0.075f}); // the visor with the eyes
  glEndList();
}

Renderer::~Renderer()
{
  if(gl->context)
    OSMesaDestroyContext(gl->context);
}

std::string Renderer::glRenderer() const
{
  const_cast<Renderer*>(this)->makeCurrent(gl->bufferWidth, gl->bufferHeight);
  const GLubyte* name = glGetString(GL_RENDERER);
  return name ? reinterpret_cast<const char*>(name) : "";
}

void Renderer::makeCurrent(int width, int height)
{
  // The buffer only grows: smaller views use its lower-left corner through the viewport,
  // so switching between cameras of different sizes costs nothing.
  if(width > gl->bufferWidth || height > gl->bufferHeight)
  {
    gl->bufferWidth = std::max(width, gl->bufferWidth);
    gl->bufferHeight = std::max(height, gl->bufferHeight);
    gl->buffer.assign(static_cast<std::size_t>(gl->bufferWidth) * gl->bufferHeight * 4, 0);
  }
  else if(OSMesaGetCurrentContext() == gl->context)
  {
    glViewport(0, 0, width, height);
    glScissor(0, 0, width, height);
    return;
  }
  if(!OSMesaMakeCurrent(gl->context, gl->buffer.data(), GL_UNSIGNED_BYTE, gl->bufferWidth, gl->bufferHeight))
    throw std::runtime_error("Renderer: OSMesaMakeCurrent failed");
  glViewport(0, 0, width, height);
  glScissor(0, 0, width, height);
  glEnable(GL_SCISSOR_TEST);
}

void Renderer::updateBackdrop(double time)
{
  const std::uint64_t state = backdrop.activeChanges(time);
  if(state == gl->backdropState)
    return;
  const cv::Mat rgb = backdrop.compose(state);
  if(backdrop.faces().empty())
    upload(gl->backdropTexture, rgb);
  for(std::size_t i = 0; i < backdrop.faces().size(); ++i)
    upload(gl->faceTextures[i], backdrop.facePhoto(rgb, i));
  gl->backdropState = state;
}

void Renderer::drawWorld(const RenderState& state, int ownRobot, bool overview)
{
  // Lighting follows the view: the light's direction is set in world coordinates.
  const Eigen::Vector3f towardsLight = -scene.light.direction.normalized();
  const float position[] = {towardsLight.x(), towardsLight.y(), towardsLight.z(), 0.f};
  glLightfv(GL_LIGHT0, GL_POSITION, position);

  glDisable(GL_LIGHTING);
  // Carpet, then lines in the same plane: drawn first with the depth test always passing
  // (but depth written), so the lines cannot z-fight with the carpet.
  glDepthFunc(GL_ALWAYS);
  glCallList(gl->fieldList);
  glDepthFunc(GL_LEQUAL);
  if(overview)
    for(const RenderState::Robot& robot : state.robots)
    {
      glPushMatrix();
      const Eigen::Vector3f x = robot.torso.rotation().col(0);
      glTranslatef(robot.torso.translation().x(), robot.torso.translation().y(), 0.001f);
      glRotatef(radToDeg(std::atan2(x.y(), x.x())), 0.f, 0.f, 1.f);
      glCallList(gl->markerList[robot.team == 2]);
      glPopMatrix();
    }

  glEnable(GL_LIGHTING);
  glCallList(gl->goalList);
  if(gl->wallList && (overview || scene.backdrop.shape != BackdropShape::box))
    glCallList(gl->wallList);
  for(std::size_t i = 0; i < state.robots.size(); ++i)
  {
    const RenderState::Robot& robot = state.robots[i];
    glPushMatrix();
    glMultMatrixf(glMatrix(robot.torso).data());
    glCallList(gl->bodyList[robot.team == 2]);
    if(static_cast<int>(i) != ownRobot)
    {
      glMultMatrixf(glMatrix(headToTorso(dimensions, robot.headYaw, robot.headPitch)).data());
      glCallList(gl->headList);
    }
    glPopMatrix();
  }
  glPushMatrix();
  glTranslatef(state.ballPosition.x(), state.ballPosition.y(), state.ballPosition.z());
  const Eigen::AngleAxisf ballRotation(state.ballOrientation);
  glRotatef(radToDeg(ballRotation.angle()), ballRotation.axis().x(), ballRotation.axis().y(), ballRotation.axis().z());
  glCallList(gl->ballList);
  glPopMatrix();
  glDisable(GL_LIGHTING);

  if(!overview)
  {
    // Last, so that early depth rejection skips every pixel something else already covers.
    updateBackdrop(state.time);
    glEnable(GL_TEXTURE_2D);
    glCallList(gl->backdropList);
    glDisable(GL_TEXTURE_2D);
  }
}

void Renderer::drawCamera(const Eigen::Isometry3f& cameraPose, const CameraInfo& info, const RenderState& state,
                          int ownRobot)
{
  makeCurrent(info.width, info.height);
  // Pinhole with the principal point at the image centre (CameraInfo::opticalCenter) and
  // the focal lengths of CameraInfo: a point at camera coordinates (x, y, z) lands on
  // pixel (cx - fx y / x, cy - fy z / x), pixel centres at half-integers.
  const BackdropSpec& b = scene.backdrop;
  const float reach = b.shape == BackdropShape::box
                          ? Eigen::Vector3f(0.5f * b.room.size.x(), 0.5f * b.room.size.y(), b.room.height).norm()
                          : b.radius;
  const double near = 0.01, far = 4.0 * reach + 10.0;
  const double fx = info.focalLength(), fy = info.focalLengthHeight();
  const double cx = info.opticalCenter().x(), cy = info.opticalCenter().y();
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-near * cx / fx, near * (info.width - cx) / fx, -near * (info.height - cy) / fy, near * cy / fy, near, far);
  glMatrixMode(GL_MODELVIEW);
  // NAO camera frame (x forward, y left, z up) -> GL eye frame (x right, y up, -z forward).
  Eigen::Matrix4f cameraToEye;
  cameraToEye << 0, -1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 0, 0, 0, 0, 1;
  const Eigen::Matrix4f view = cameraToEye * cameraPose.inverse(Eigen::Isometry).matrix();
  glLoadMatrixf(view.data());
  // Black where nothing is drawn (the open top of a cylinder backdrop seen from a robot lying
  // on its back): without the clear the previous view would show through, and a robot's image
  // would depend on which robot this renderer drew before.
  glClearColor(0.f, 0.f, 0.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  drawWorld(state, ownRobot, false);
  glFinish();
}

void Renderer::renderCamera(const Eigen::Isometry3f& cameraPose, const CameraInfo& info, const RenderState& state,
                            int ownRobot, Image& image)
{
  drawCamera(cameraPose, info, state, ownRobot);
  rgbaToYuyv(gl->buffer.data(), info.width, info.height, gl->bufferWidth, true, image);
  image.camera = info.camera;
  image.timestamp = state.time;
}

void Renderer::readRgb(int width, int height, std::vector<std::uint8_t>& rgb) const
{
  rgb.resize(static_cast<std::size_t>(width) * height * 3);
  for(int row = 0; row < height; ++row)
  {
    const std::uint8_t* in = gl->buffer.data() + static_cast<std::size_t>(height - 1 - row) * gl->bufferWidth * 4;
    std::uint8_t* out = rgb.data() + static_cast<std::size_t>(row) * width * 3;
    for(int x = 0; x < width; ++x, in += 4, out += 3)
      out[0] = in[0], out[1] = in[1], out[2] = in[2];
  }
}

void Renderer::renderCameraRgb(const Eigen::Isometry3f& cameraPose, const CameraInfo& info, const RenderState& state,
                               int ownRobot, std::vector<std::uint8_t>& rgb)
{
  drawCamera(cameraPose, info, state, ownRobot);
  readRgb(info.width, info.height, rgb);
}

void Renderer::renderOverview(int width, int height, const RenderState& state, std::vector<std::uint8_t>& rgb)
{
  makeCurrent(width, height);
  const Eigen::Vector2f area = overviewArea(scene);
  float halfX = area.x(), halfY = area.y();
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  if(halfX / halfY > aspect)
    halfY = halfX / aspect;
  else
    halfX = halfY * aspect;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-halfX, halfX, -halfY, halfY, -1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.f, 0.f, -5.f);
  glClearColor(0.18f, 0.18f, 0.2f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  drawWorld(state, -1, true);
  glFinish();
  readRgb(width, height, rgb);
}
} // namespace tessera
