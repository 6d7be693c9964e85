// Off-screen rendering of a scene with OSMesa: a robot's camera view (NAO pinhole
// intrinsics from CameraInfo, pose of the camera in the global frame) delivered as a
// YUV422 Image, and a bird's-eye overview of the field. One Renderer owns one GL context
// and can serve every robot of a world; its static geometry is compiled once. A context is
// current in one thread at a time: use a Renderer in the thread that made it (RendererPool.h
// gives each thread its own). What a view shows depends only on the state and the camera,
// never on what the renderer drew before.
#pragma once

#include "Representations/Configuration/RobotDimensions.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Simulator/Backdrop.h"
#include "Simulator/Scene.h"
#include "Simulator/Spectators.h"

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

namespace tessera
{
struct Image;

/** What moves: drawn where the world says it is this frame. */
struct RenderState
{
  struct Robot
  {
    int team = 1;
    int number = 1;
    Eigen::Isometry3f torso = Eigen::Isometry3f::Identity(); // torso frame (origin: hip centre) -> global
    float headYaw = 0.f;
    float headPitch = 0.f;
  };
  std::vector<Robot> robots;
  Eigen::Vector3f ballPosition = Eigen::Vector3f::Zero();
  Eigen::Quaternionf ballOrientation = Eigen::Quaternionf::Identity();
  double time = 0.0;                                   // s, selects the backdrop's active changes
  Eigen::Vector3f lightGain = Eigen::Vector3f::Ones(); // the lights now over the nominal, on linear RGB (Lighting.h)
  std::vector<PersonPose> people;                      // spectators, drawn facing the camera
};

/** Half the length and width of what the overview shows: the carpet or the walls, with a margin. */
Eigen::Vector2f overviewArea(const Scene& scene);

class Renderer
{
public:
  explicit Renderer(const Scene& scene, const RobotDimensions& dimensions = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /**
   * Renders what a camera at `cameraPose` (camera frame -> global; x along the optical axis)
   * sees. `ownRobot` (an index into state.robots, or -1) is the robot carrying the camera:
   * its head is not drawn, since the camera sits inside it. `cameraGains` are the camera's
   * exposure and white balance on linear RGB (CameraExposure.h); with the state's lightGain
   * they scale what the camera sees.
   */
  void renderCamera(const Eigen::Isometry3f& cameraPose, const CameraInfo& info, const RenderState& state, int ownRobot,
                    Image& image, const Eigen::Vector3f& cameraGains = Eigen::Vector3f::Ones());
  /** The same, as 8-bit RGB rows top to bottom (for PNGs and tests). */
  void renderCameraRgb(const Eigen::Isometry3f& cameraPose, const CameraInfo& info, const RenderState& state,
                       int ownRobot, std::vector<std::uint8_t>& rgb,
                       const Eigen::Vector3f& cameraGains = Eigen::Vector3f::Ones());
  /** The field from straight above (orthographic, overviewArea), robots marked with heading and team colour. */
  void renderOverview(int width, int height, const RenderState& state, std::vector<std::uint8_t>& rgb);

  /** Mesa's renderer string, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)". */
  std::string glRenderer() const;

private:
  struct Gl;
  void makeCurrent(int width, int height);
  void drawCamera(const Eigen::Isometry3f& cameraPose, const CameraInfo& info, const RenderState& state, int ownRobot,
                  const Eigen::Vector3f& cameraGains);
  void drawWorld(const RenderState& state, int ownRobot, bool overview);
  void readRgb(int width, int height, std::vector<std::uint8_t>& rgb) const;

  Scene scene;
  RobotDimensions dimensions;
  Backdrop backdrop;
  std::unique_ptr<Gl> gl;
};
} // namespace tessera
