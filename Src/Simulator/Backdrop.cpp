#include "Simulator/Backdrop.h"

#include "Framework/ConfigError.h"
#include "Libs/Math/Angle.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace tessera
{
namespace
{
// The room's floor lies this far below the carpet, so that the carpet (drawn first) hides it
// without the two fighting over depth; the walls reach down to it.
constexpr float floorBelowCarpet = 0.01f; // m

/**
 * Where the panorama was taken: above the room's centre, not the field's. A photographer
 * stands in the middle of the room; a field laid out off-centre in it does not move the
 * room's walls or what is on them, so from the field centre the faces meet at their seams
 * with the kinks a real room's corners show from anywhere but its middle.
 */
Eigen::Vector3f photoCentre(const BackdropSpec& spec)
{
  return {spec.room.centre.x(), spec.room.centre.y(), spec.centreHeight};
}

/** A box room's six faces; each photo has twice the panorama's finest resolution on it. */
std::vector<RoomFace> roomFaces(const BackdropSpec& spec, int panoramaWidth)
{
  const float hx = 0.5f * spec.room.size.x(), hy = 0.5f * spec.room.size.y(), z0 = -floorBelowCarpet;
  const float top = spec.room.height;
  const Eigen::Vector3f up(0.f, 0.f, top - z0);
  std::vector<RoomFace> faces = {
      {{hx, hy, z0}, {0.f, -2.f * hy, 0.f}, up},                      // +x: seen from inside, right is -y
      {{-hx, hy, z0}, {2.f * hx, 0.f, 0.f}, up},                      // +y
      {{-hx, -hy, z0}, {0.f, 2.f * hy, 0.f}, up},                     // -x
      {{hx, -hy, z0}, {-2.f * hx, 0.f, 0.f}, up},                     // -y
      {{-hx, -hy, z0}, {2.f * hx, 0.f, 0.f}, {0.f, 2.f * hy, 0.f}},   // floor, seen from above
      {{-hx, hy, top}, {2.f * hx, 0.f, 0.f}, {0.f, -2.f * hy, 0.f}}}; // ceiling, seen from below
  for(RoomFace& f : faces)
    f.corner += Eigen::Vector3f(spec.room.centre.x(), spec.room.centre.y(), 0.f);
  const Eigen::Vector3f eye = photoCentre(spec);
  const float perRadian = static_cast<float>(panoramaWidth) / (2.f * pi);
  for(RoomFace& f : faces)
  {
    // The panorama is finest on a face where the face is nearest to the photo's centre.
    const float distance = std::abs(f.right.cross(f.up).normalized().dot(f.corner - eye));
    const float perMetre = 2.f * perRadian / distance;
    auto texels = [&](const Eigen::Vector3f& edge)
    { return std::clamp(static_cast<int>(std::lround(edge.norm() * perMetre)), 16, 2048); };
    f.width = texels(f.right);
    f.height = texels(f.up);
  }
  return faces;
}

cv::Mat loadRgb(const std::filesystem::path& file)
{
  cv::Mat bgr = cv::imread(file.string(), cv::IMREAD_COLOR);
  if(bgr.empty())
    throw ConfigError(file.string() +
                      ": cannot read the backdrop photo; run Make/setup.sh to fetch and convert it again");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}
} // namespace

Backdrop::Backdrop(const BackdropSpec& spec) : spec_(spec), base(loadRgb(spec.file))
{
  for(const std::filesystem::path& file : spec.changeFiles)
  {
    cv::Mat source = loadRgb(file);
    if(source.size() != base.size())
      cv::resize(source, source, base.size(), 0, 0, cv::INTER_AREA);
    sources.push_back(source);
  }
  if(spec.shape != BackdropShape::box)
    return;
  faces_ = roomFaces(spec, base.cols);
  const Eigen::Vector3f eye = photoCentre(spec);
  const float w = static_cast<float>(base.cols), h = static_cast<float>(base.rows);
  for(const RoomFace& f : faces_)
  {
    cv::Mat map(f.height, f.width, CV_32FC2);
    for(int r = 0; r < f.height; ++r)
      for(int c = 0; c < f.width; ++c)
      {
        const float s = (static_cast<float>(c) + 0.5f) / static_cast<float>(f.width);
        const float t = 1.f - (static_cast<float>(r) + 0.5f) / static_cast<float>(f.height);
        const Eigen::Vector3f d = f.corner + s * f.right + t * f.up - eye;
        const float azimuth = std::atan2(d.y(), d.x()), elevation = std::atan2(d.z(), d.head<2>().norm());
        // The inverse of the mapping in the header; +1: the panorama gets a wrapped column on either side.
        const float u = 0.5f * w * (1.f - normalizeAngle(azimuth - spec.rotation) / pi) - 0.5f + 1.f;
        const float v = h * (0.5f - elevation / pi) - 0.5f;
        map.at<cv::Vec2f>(r, c) = {u, v};
      }
    faceMaps.push_back(map);
  }
}

cv::Mat Backdrop::facePhoto(const cv::Mat& panorama, std::size_t i) const
{
  cv::Mat wrapped, photo;
  cv::copyMakeBorder(panorama, wrapped, 0, 0, 1, 1, cv::BORDER_WRAP);
  cv::remap(wrapped, photo, faceMaps.at(i), cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return photo;
}

std::uint64_t Backdrop::activeChanges(double time) const
{
  std::uint64_t active = 0;
  for(std::size_t i = 0; i < spec_.changes.size() && i < 64; ++i)
    if(time >= spec_.changes[i].from && time < spec_.changes[i].to)
      active |= std::uint64_t(1) << i;
  return active;
}

cv::Mat Backdrop::compose(std::uint64_t active) const
{
  cv::Mat result = base.clone();
  const int w = base.cols, h = base.rows;
  // Inverse of the column mapping in the header, as a real-valued column.
  auto columnOf = [&](float azimuth)
  {
    const float u = 0.5f * (1.f - normalizeAngle(azimuth - spec_.rotation) / pi);
    return u * static_cast<float>(w) - 0.5f;
  };
  auto rowOf = [&](float elevation) { return (0.5f - elevation / pi) * static_cast<float>(h) - 0.5f; };
  for(std::size_t i = 0; i < spec_.changes.size() && i < 64; ++i)
  {
    if(!(active & (std::uint64_t(1) << i)))
      continue;
    const BackdropChange& c = spec_.changes[i];
    const int columns = std::max(1, static_cast<int>(std::lround(c.width / (2.f * pi) * static_cast<float>(w))));
    // Left edge in the image = the larger azimuth.
    const int first = static_cast<int>(std::lround(columnOf(c.azimuth + 0.5f * c.width)));
    const int sourceFirst = static_cast<int>(std::lround(columnOf(c.sourceAzimuth + 0.5f * c.width)));
    const int top = std::clamp(static_cast<int>(std::lround(rowOf(c.elevationHigh))), 0, h - 1);
    const int bottom = std::clamp(static_cast<int>(std::lround(rowOf(c.elevationLow))), top, h - 1);
    for(int k = 0; k < columns; ++k)
    {
      const int to = ((first + k) % w + w) % w, from = ((sourceFirst + k) % w + w) % w;
      for(int row = top; row <= bottom; ++row)
        result.at<cv::Vec3b>(row, to) = sources[i].at<cv::Vec3b>(row, from);
    }
  }
  return result;
}
} // namespace tessera
