// The rendered camera image against an independent pinhole computation: the camera pose
// worked out with plain trigonometry from the robot's pose, hip height, neck and camera
// mount (not through the simulator's chain), and the focal lengths of CameraInfo. A
// goal post's base and the ball must appear where that model says, within 2 px; so must a
// marker of a box room's wall photo. Also: the same state gives a bit-identical image, whatever
// the renderer drew before (even where nothing is drawn), and a scheduled backdrop change shows up.
#include "Simulator/Renderer.h"
#include "Representations/Infrastructure/Image.h"
#include "Simulator/Backdrop.h"
#include "Simulator/Scene.h"
#include "Simulator/World.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>

namespace tessera
{
namespace
{
struct Rgb
{
  int r, g, b;
};

/** The pinhole model of the issue: robot at (x, y, heading), head yaw 0, pitch p. */
struct Pinhole
{
  Pose2f robot;
  float hipHeight, pitch;
  RobotDimensions d;
  CameraInfo info;

  Eigen::Vector2f project(const Eigen::Vector3f& p) const
  {
    const CameraMount& m = d.upperCamera;
    // Camera centre in the robot's frame: neck above the hip, mount offset pitched by p.
    const float cx = m.xOffset * std::cos(pitch) + m.zOffset * std::sin(pitch);
    const float cz = hipHeight + d.hipToNeckLength - m.xOffset * std::sin(pitch) + m.zOffset * std::cos(pitch);
    // The point relative to the camera centre, in the robot's frame.
    const float dxw = p.x() - robot.translation.x(), dyw = p.y() - robot.translation.y();
    const float c = std::cos(robot.rotation), s = std::sin(robot.rotation);
    const float dx = c * dxw + s * dyw - cx, dy = -s * dxw + c * dyw, dz = p.z() - cz;
    // Optical axis pitched down by a = p + tilt: x_cam = (cos a, 0, -sin a), z_cam = (sin a, 0, cos a).
    const float a = pitch + m.tilt;
    const float depth = dx * std::cos(a) - dz * std::sin(a), up = dx * std::sin(a) + dz * std::cos(a);
    return {0.5f * info.width - info.focalLength() * dy / depth,
            0.5f * info.height - info.focalLengthHeight() * up / depth};
  }
};

Scene labWithOneRobot(const Pose2f& pose)
{
  Scene scene = loadScene(TESSERA_SOURCE_DIR "/Scenes/Lab2012.json");
  scene.robots = {{1, 1, pose, 0.f, 0.f}};
  scene.noise.enabled = false; // the pinhole model is the nominal robot: no camera mount error
  return scene;
}

/**
 * The upper camera's image (RGB, 640 x 480) of one nominal robot at `pose`, head pitched by
 * `pitch`, in `scene` with its backdrop photo replaced by `photo`, shown as it is (no camera automatics).
 */
std::vector<std::uint8_t> viewWithPhoto(Scene scene, const std::filesystem::path& photo, const Pose2f& pose,
                                        float pitch)
{
  scene.backdrop.file = photo;
  scene.robots = {{1, 1, pose, 0.f, 0.f}};
  scene.noise.enabled = false; // the pinhole model is the nominal robot: no camera mount error
  scene.camera.autoExposure = scene.camera.autoWhiteBalance = false;
  World world(scene);
  world.robots()[0].headPitch = pitch;
  Renderer renderer(scene);
  std::vector<std::uint8_t> rgb;
  renderer.renderCameraRgb(world.cameraPose(0, true), CameraInfo{}, world.renderState(), 0, rgb);
  return rgb;
}

Rgb at(const std::vector<std::uint8_t>& rgb, int width, int x, int y)
{
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}
bool isYellow(const Rgb& c)
{
  return c.r > 80 && c.g > 0.7 * c.r && c.b < 0.4 * c.r;
}
bool isOrange(const Rgb& c)
{
  return c.r > 80 && c.g < 0.6 * c.r && c.g > 0.15 * c.r && c.b < 0.3 * c.r;
}
} // namespace

TEST(Renderer, GoalPostBaseAndBallWhereThePinholeModelSays)
{
  const Pose2f pose(0.1f, 1.0f, -0.1f);
  const float pitch = 0.25f;
  Scene scene = labWithOneRobot(pose);
  World world(scene);
  world.robots()[0].headPitch = pitch;
  const Eigen::Vector2f ballPosition(2.0f, 0.3f);
  world.setBall(ballPosition);
  Renderer renderer(scene);
  const CameraInfo info; // upper, 640 x 480
  std::vector<std::uint8_t> rgb;
  renderer.renderCameraRgb(world.cameraPose(0, true), info, world.renderState(), 0, rgb);

  const Pinhole pinhole{pose, scene.walk.standHipHeight, pitch, RobotDimensions{}, info};

  // Ball: the centroid of its orange pixels is (for so small a ball) the image of its centre.
  const Eigen::Vector2f ball = pinhole.project({ballPosition.x(), ballPosition.y(), scene.field.ballRadius});
  double sx = 0, sy = 0, n = 0;
  for(int y = std::max(0, int(ball.y()) - 25); y < std::min(info.height, int(ball.y()) + 25); ++y)
    for(int x = std::max(0, int(ball.x()) - 25); x < std::min(info.width, int(ball.x()) + 25); ++x)
      if(isOrange(at(rgb, info.width, x, y)))
        sx += x + 0.5, sy += y + 0.5, ++n;
  ASSERT_GT(n, 100) << "no ball near " << ball.transpose();
  EXPECT_NEAR(sx / n, ball.x(), 1.0);
  EXPECT_NEAR(sy / n, ball.y(), 1.0);

  // Both posts of the +x goal: the lowest yellow pixel in the post's column is where the
  // base circle's point nearest to the camera projects.
  for(const float side : {-1.f, 1.f})
  {
    const Eigen::Vector2f post(goalPostX(scene.field), side * scene.field.goalPostY());
    const Eigen::Vector2f toCamera = (pose.translation - post).normalized();
    const Eigen::Vector2f nearest = post + scene.field.goalPostRadius * toCamera;
    const Eigen::Vector2f base = pinhole.project({nearest.x(), nearest.y(), 0.f});
    const Eigen::Vector2f centre = pinhole.project({post.x(), post.y(), 0.f});
    ASSERT_GT(base.x(), 5.f);
    ASSERT_LT(base.x(), info.width - 5.f);
    ASSERT_LT(base.y(), info.height - 5.f);
    const int column = static_cast<int>(centre.x());
    int lowest = -1;
    for(int y = 0; y < info.height; ++y)
      if(isYellow(at(rgb, info.width, column, y)))
        lowest = y;
    ASSERT_GE(lowest, 0) << "no post in column " << column;
    EXPECT_NEAR(lowest + 1.0, base.y(), 2.0) << "post at y " << post.y();
    // Horizontally: 10 cm up the post, its yellow run spans the pinhole silhouette of the
    // post's circle at that height (the extreme columns of points sampled around it).
    const float z = 0.1f;
    const int row = static_cast<int>(pinhole.project({post.x(), post.y(), z}).y());
    float silhouetteLeft = 1e9f, silhouetteRight = -1e9f;
    for(int k = 0; k < 720; ++k)
    {
      const float t = 2.f * pi * static_cast<float>(k) / 720.f, r = scene.field.goalPostRadius;
      const float u = pinhole.project({post.x() + r * std::cos(t), post.y() + r * std::sin(t), z}).x();
      silhouetteLeft = std::min(silhouetteLeft, u), silhouetteRight = std::max(silhouetteRight, u);
    }
    int left = column, right = column;
    while(left > 0 && isYellow(at(rgb, info.width, left - 1, row)))
      --left;
    while(right < info.width - 1 && isYellow(at(rgb, info.width, right + 1, row)))
      ++right;
    EXPECT_NEAR(left, silhouetteLeft, 2.0) << "post at y " << post.y() << " row " << row;
    EXPECT_NEAR(right + 1, silhouetteRight, 2.0) << "post at y " << post.y() << " row " << row;
  }
}

TEST(Renderer, BoxRoomWallShowsThePhotoWhereThePinholeModelSays)
{
  // A grey panorama with a red disc of 1.5 deg radius around azimuth 0.2, elevation 0.15
  // (Backdrop.h's mapping of columns and rows to directions, rotation 0).
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tessera-boxroom-test";
  std::filesystem::create_directories(dir);
  const int w = 2048, h = 1024;
  const float azimuth = 0.2f, elevation = 0.15f;
  const Eigen::Vector3f marker(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                               std::sin(elevation));
  cv::Mat photo(h, w, CV_8UC3, cv::Scalar(128, 128, 128));
  for(int v = 0; v < h; ++v)
    for(int u = 0; u < w; ++u)
    {
      const float az = pi * (1.f - 2.f * (u + 0.5f) / w), el = 0.5f * pi - pi * (v + 0.5f) / h;
      const Eigen::Vector3f d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      if(d.dot(marker) > std::cos(degToRad(1.5f)))
        photo.at<cv::Vec3b>(v, u) = {0, 0, 255}; // BGR
    }
  cv::imwrite((dir / "marker.png").string(), photo);

  const Pose2f pose(0.1f, 1.5f, 0.4f);
  const float pitch = -0.35f; // looking up at the wall
  const Scene scene = loadScene(TESSERA_SOURCE_DIR "/Scenes/LabRoom2012.json");
  const CameraInfo info;
  const std::vector<std::uint8_t> rgb = viewWithPhoto(scene, dir / "marker.png", pose, pitch);
  std::filesystem::remove_all(dir);

  // Where the marker's direction from the photo's centre (1.3 m above the field centre) meets
  // the +x wall, 4.7 m out, and where the pinhole model projects that point.
  const Eigen::Vector3f eye(0.f, 0.f, 1.3f);
  const Eigen::Vector3f onWall = eye + (4.7f / marker.x()) * marker;
  ASSERT_LT(onWall.z(), 3.f); // below the ceiling
  const Pinhole pinhole{pose, scene.walk.standHipHeight, pitch, RobotDimensions{}, info};
  const Eigen::Vector2f expected = pinhole.project(onWall);
  ASSERT_GT(expected.x(), 40.f);
  ASSERT_LT(expected.x(), info.width - 40.f);
  ASSERT_GT(expected.y(), 40.f);
  ASSERT_LT(expected.y(), info.height - 40.f);
  auto isRed = [](const Rgb& c) { return c.r > 150 && c.g < 90 && c.b < 90; };
  EXPECT_TRUE(isRed(at(rgb, info.width, static_cast<int>(expected.x()), static_cast<int>(expected.y()))));
  double sx = 0, sy = 0, n = 0;
  for(int y = 0; y < info.height; ++y)
    for(int x = 0; x < info.width; ++x)
      if(isRed(at(rgb, info.width, x, y)))
        sx += x + 0.5, sy += y + 0.5, ++n;
  ASSERT_GT(n, 300);
  EXPECT_NEAR(sx / n, expected.x(), 2.0);
  EXPECT_NEAR(sy / n, expected.y(), 2.0);
  // Elsewhere the wall is the panorama's grey.
  const Rgb grey = at(rgb, info.width, static_cast<int>(expected.x()), static_cast<int>(expected.y()) - 60);
  EXPECT_EQ(grey.r, 128); // the backdrop is unlit: exactly the photo
  EXPECT_EQ(grey.g, 128);
}

TEST(Renderer, OffCentreRoomsCornerStandsWhereThePinholeModelSays)
{
  // WorkshopRoom2012: a room of 10.4 x 7.9 m centred on (0.5, -0.25), its +x and +y walls meeting
  // in the vertical edge at (5.7, 3.7). A panorama red up to the azimuth of that edge as seen
  // from the photo's centre (the room's centre, 1.3 m up: azimuth atan2(3.95, 5.2)) and blue
  // beyond it puts the colour edge on the room's corner, if the faces stand where the room is and
  // their photos are cut from its centre (cut from the field centre, the edge would fall on the
  // +y wall at x = 3.7 / tan(0.6496) = 4.87 m).
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tessera-offcentre-test";
  std::filesystem::create_directories(dir);
  const int w = 2048, h = 1024;
  const float cornerAzimuth = std::atan2(3.95f, 5.2f);
  cv::Mat photo(h, w, CV_8UC3, cv::Scalar(128, 128, 128));
  for(int u = 0; u < w; ++u)
  {
    const float az = pi * (1.f - 2.f * (u + 0.5f) / w); // Backdrop.h's mapping, rotation 0
    if(az > 0.f && az < 1.4f)
      photo.col(u).setTo(az < cornerAzimuth ? cv::Scalar(0, 0, 255) : cv::Scalar(255, 0, 0)); // BGR
  }
  cv::imwrite((dir / "split.png").string(), photo);

  const Pose2f pose(0.5f, 0.65f, 1.5f); // 5.5 m from the corner, which lies 0.09 rad right of straight ahead
  const float pitch = -0.2f;
  const Scene scene = loadScene(TESSERA_SOURCE_DIR "/Scenes/WorkshopRoom2012.json");
  ASSERT_EQ(scene.backdrop.room.centre, Eigen::Vector2f(0.5f, -0.25f));
  const CameraInfo info;
  const std::vector<std::uint8_t> rgb = viewWithPhoto(scene, dir / "split.png", pose, pitch);
  std::filesystem::remove_all(dir);

  const Pinhole pinhole{pose, scene.walk.standHipHeight, pitch, RobotDimensions{}, info};
  // Red and blue, or (the texels at a face's edge are interpolated) a blend of the two.
  auto redness = [](const Rgb& c) { return c.r + c.b > 200 && c.g < 40 ? c.r - c.b : 0; };
  for(const float z : {0.6f, 1.2f, 2.0f})
  {
    SCOPED_TRACE(z);
    const Eigen::Vector2f corner = pinhole.project({5.7f, 3.7f, z});
    ASSERT_GT(corner.x(), 60.f);
    ASSERT_LT(corner.x(), info.width - 60.f);
    ASSERT_GT(corner.y(), 0.f);
    ASSERT_LT(corner.y(), info.height - 1.f);
    // Left of the edge the +y wall (blue), right of it the +x wall (red): the column where the
    // colour turns from more blue to more red.
    const int row = static_cast<int>(corner.y());
    int edge = -1;
    for(int x = static_cast<int>(corner.x()) - 50; x < static_cast<int>(corner.x()) + 50; ++x)
      if(redness(at(rgb, info.width, x - 1, row)) < 0 && redness(at(rgb, info.width, x, row)) > 0)
        edge = x;
    ASSERT_GE(edge, 0) << "no blue-red edge in row " << row << " near column " << corner.x();
    EXPECT_NEAR(edge, corner.x(), 1.5);
  }
}

TEST(Renderer, SameStateGivesBitIdenticalImages)
{
  for(const char* name : {"Lab2012", "LabRoom2012"})
  {
    const Scene scene = loadScene(std::filesystem::path(TESSERA_SOURCE_DIR) / "Scenes" / (std::string(name) + ".json"));
    Image images[3];
    for(int k = 0; k < 2; ++k)
    {
      World world(scene);
      for(int i = 0; i < 100; ++i)
      {
        world.robots()[0].command.walkSpeed = Pose2f(0.2f, 0.2f, 0.f);
        world.step();
      }
      Renderer renderer(scene);
      renderer.renderCamera(world.cameraPose(0, true), CameraInfo{}, world.renderState(), 0, images[k]);
      if(k == 0) // and again with the same renderer, after drawing something else
      {
        renderer.renderCamera(world.cameraPose(1, false), CameraIntrinsics{}.lower, world.renderState(), 1, images[2]);
        renderer.renderCamera(world.cameraPose(0, true), CameraInfo{}, world.renderState(), 0, images[2]);
        EXPECT_EQ(images[0].yuyv, images[2].yuyv) << name;
      }
    }
    ASSERT_EQ(images[0].yuyv.size(), 640u * 480u * 2u);
    EXPECT_EQ(images[0].yuyv, images[1].yuyv) << name;
  }
}

TEST(Renderer, AViewDoesNotDependOnWhatTheRendererDrewBefore)
{
  // Straight up from the centre of Workshop2012: its cylinder backdrop is open at the top
  // (elevations beyond 1.25 rad), 8 m wide at 25 m height, about 18 deg around the zenith.
  const Scene scene = loadScene(TESSERA_SOURCE_DIR "/Scenes/Workshop2012.json");
  World world(scene);
  Eigen::Isometry3f up = Eigen::Isometry3f::Identity();
  up.linear() << 0, 0, -1, 0, 1, 0, 1, 0, 0; // optical axis (camera x) along global z, camera y along global y
  up.translation() = Eigen::Vector3f(0.f, 0.f, 0.5f);
  Image fresh, after;
  Renderer(scene).renderCamera(up, CameraInfo{}, world.renderState(), -1, fresh);
  Renderer renderer(scene);
  Image other;
  renderer.renderCamera(world.cameraPose(0, true), CameraInfo{}, world.renderState(), 0, other);
  renderer.renderCamera(up, CameraInfo{}, world.renderState(), -1, after);
  EXPECT_EQ(fresh.yuyv, after.yuyv);
  // Nothing is drawn in the middle: black there, and the backdrop's wall around it.
  EXPECT_EQ(fresh.y(320, 240), 0);
  EXPECT_EQ(fresh.u(320, 240), 128);
  EXPECT_EQ(fresh.v(320, 240), 128);
  EXPECT_GT(fresh.y(2, 2), 0);
}

TEST(Renderer, LowerCameraHasItsResolution)
{
  const Scene scene = labWithOneRobot(Pose2f(0.f, -1.5f, 1.f)); // no line within its view
  World world(scene);
  Renderer renderer(scene);
  Image image;
  renderer.renderCamera(world.cameraPose(0, false), CameraIntrinsics{}.lower, world.renderState(), 0, image);
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 240);
  EXPECT_EQ(image.camera, CameraId::lower);
  // Looking 40 deg down at the carpet: green (U < 128, V < 128).
  EXPECT_LT(image.u(160, 120), 128);
  EXPECT_LT(image.v(160, 120), 128);
}

TEST(Backdrop, ChangeCoversItsRegionOnlyWhileActive)
{
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tessera-backdrop-test";
  std::filesystem::create_directories(dir);
  cv::imwrite((dir / "red.png").string(), cv::Mat(180, 360, CV_8UC3, cv::Scalar(0, 0, 255)));
  cv::imwrite((dir / "blue.png").string(), cv::Mat(90, 180, CV_8UC3, cv::Scalar(255, 0, 0)));
  BackdropSpec spec;
  spec.file = dir / "red.png";
  // Azimuth pi/2 +- pi/4 -> columns 360 * (1 - az / pi) / 2 = 45 .. 135; elevation 0 .. 0.5 -> rows 61 .. 90.
  spec.changes.push_back({"blue", 10.f, 20.f, 0.5f * pi, 0.5f * pi, 0.f, 0.5f, 0.5f * pi});
  spec.changeFiles.push_back(dir / "blue.png");
  const Backdrop backdrop(spec);
  EXPECT_EQ(backdrop.activeChanges(9.9), 0u);
  EXPECT_EQ(backdrop.activeChanges(10.0), 1u);
  EXPECT_EQ(backdrop.activeChanges(20.0), 0u);
  const cv::Mat off = backdrop.compose(0), on = backdrop.compose(1);
  auto isBlue = [](const cv::Mat& m, int row, int column) { return m.at<cv::Vec3b>(row, column)[2] == 255; };
  EXPECT_FALSE(isBlue(off, 80, 90));
  EXPECT_TRUE(isBlue(on, 80, 90));                                                  // inside
  EXPECT_TRUE(isBlue(on, 62, 46));                                                  // near a corner
  EXPECT_FALSE(isBlue(on, 80, 40));                                                 // left of it
  EXPECT_FALSE(isBlue(on, 80, 140));                                                // right of it
  EXPECT_FALSE(isBlue(on, 55, 90));                                                 // above
  EXPECT_FALSE(isBlue(on, 95, 90));                                                 // below the horizon
  EXPECT_TRUE(isBlue(off, 80, 90) == false && off.at<cv::Vec3b>(80, 90)[0] == 255); // red in RGB order
  std::filesystem::remove_all(dir);
}
} // namespace tessera
