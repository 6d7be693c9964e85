#include "Simulator/Backdrop.h"

#include "Framework/ConfigError.h"
#include "Tools/Math/Angle.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace tessera
{
namespace
{
cv::Mat loadRgb(const std::filesystem::path& file)
{
  cv::Mat bgr = cv::imread(file.string(), cv::IMREAD_COLOR);
  if(bgr.empty())
    throw ConfigError(file.string() + ": cannot read the backdrop photo; run Make/setup.sh to fetch and convert it again");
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
  auto columnOf = [&](float azimuth) {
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
