#include "Simulator/Renderer.h"

#include "Libs/Math/Angle.h"
#include "Representations/Infrastructure/Image.h"
#include "Simulator/BackdropDrawing.h"
#include "Simulator/CameraExposure.h"
#include "Simulator/DisplayLists.h"
#include "Simulator/SpectatorDrawing.h"
#include "Simulator/YuvConversion.h"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace tessera
{
namespace
{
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
Eigen::Matrix4f glMatrix(const Eigen::Isometry3f& t)
{
  return t.matrix();
}
} // namespace

Eigen::Vector2f overviewArea(const Scene& scene)
{
  Eigen::Vector2f half(scene.field.carpetHalfLength(), scene.field.carpetHalfWidth());
  if(scene.walls)
    half = half.cwiseMax(scene.walls->high().cwiseAbs().cwiseMax(scene.walls->low().cwiseAbs()) +
                         Eigen::Vector2f::Constant(wallThickness));
  return half + Eigen::Vector2f::Constant(0.3f);
}

struct Renderer::Gl
{
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer; // RGBA, bottom row first
  int bufferWidth = 0, bufferHeight = 0;
  std::optional<BackdropDrawing> backdrop;
  std::optional<SpectatorDrawing> spectators;
  GLuint fieldList = 0, goalList = 0, wallList = 0, ballList = 0, bodyList[2] = {0, 0}, headList = 0,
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

  // The static geometry and the backdrop's textures, made once in this context.
  const FieldDimensions& f = scene.field;
  gl->fieldList = compileField(f);
  gl->goalList = compileGoals(f);
  if(scene.walls)
    gl->wallList = compileWalls(*scene.walls);
  gl->backdrop.emplace(backdrop);
  gl->spectators.emplace(scene.seed);
  gl->ballList = compileBall(f);
  for(int team = 0; team < 2; ++team)
  {
    gl->bodyList[team] = compileBody(scene.walk.standHipHeight, dimensions, team);
    gl->markerList[team] = compileMarker(team);
  }
  gl->headList = compileHead();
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
    gl->backdrop->draw(state.time);
  }
}

void Renderer::drawCamera(const Eigen::Isometry3f& cameraPose, const CameraInfo& info, const RenderState& state,
                          int ownRobot, const Eigen::Vector3f& cameraGains)
{
  makeCurrent(info.width, info.height);
  // Pinhole with the principal point at the image centre (CameraInfo::opticalCenter) and
  // the focal lengths of CameraInfo: a point at camera coordinates (x, y, z) lands on
  // pixel (cx - fx y / x, cy - fy z / x), pixel centres at half-integers.
  const BackdropSpec& b = scene.backdrop;
  // The farthest corner of a box room from the field centre (the room may be off-centre).
  const Eigen::Vector2f corner = b.room.high().cwiseAbs().cwiseMax(b.room.low().cwiseAbs());
  const float reach =
      b.shape == BackdropShape::box ? Eigen::Vector3f(corner.x(), corner.y(), b.room.height).norm() : b.radius;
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
  gl->spectators->draw(state.people, cameraPose.translation());
  glFinish();
  // The venue's light and the camera's exposure and white balance, on linear light (CameraExposure.h).
  const Eigen::Vector3f gains = cameraGains.cwiseProduct(state.lightGain);
  if(gains != Eigen::Vector3f::Ones())
    applyLinearGains(gl->buffer.data(), info.width, info.height, gl->bufferWidth, gains);
}

void Renderer::renderCamera(const Eigen::Isometry3f& cameraPose, const CameraInfo& info, const RenderState& state,
                            int ownRobot, Image& image, const Eigen::Vector3f& cameraGains)
{
  drawCamera(cameraPose, info, state, ownRobot, cameraGains);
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
                               int ownRobot, std::vector<std::uint8_t>& rgb, const Eigen::Vector3f& cameraGains)
{
  drawCamera(cameraPose, info, state, ownRobot, cameraGains);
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
