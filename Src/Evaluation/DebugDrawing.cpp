#include "Evaluation/DebugDrawing.h"

#include "Libs/Colour/FullRangeYuv.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace tessera
{
cv::Scalar yuvToBgr(std::uint8_t y, std::uint8_t u, std::uint8_t v)
{
  const Rgb c = yuvToRgb(y, u, v);
  return cv::Scalar(c.b, c.g, c.r);
}

cv::Scalar histogramBinColour(std::size_t bin)
{
  if(bin == ColourHistogram::black)
    return cv::Scalar(20, 20, 20);
  if(bin == ColourHistogram::white)
    return cv::Scalar(245, 245, 245);
  const std::size_t layer = (bin - 2) / 4, colourClass = (bin - 2) % 4;
  const auto y = static_cast<std::uint8_t>(45 + 80 * layer);
  return yuvToBgr(y, (colourClass & 1) ? 178 : 78, (colourClass & 2) ? 178 : 78);
}

cv::Scalar tileColour(int index)
{
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar((index * 37) % 180, 230, 255)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return cv::Scalar(c[0], c[1], c[2]);
}

cv::Mat imageToBgr(const Image& image)
{
  cv::Mat bgr(image.height, image.width, CV_8UC3);
  yuyvToBgr(image.yuyv.data(), image.width, image.height, bgr.data);
  return bgr;
}

void drawTiles(cv::Mat& bgr, const BackgroundTiles& tiles, int scale)
{
  // Sub-pixel outlines: coordinates carry 4 fractional bits.
  const auto point = [&](const Eigen::Vector2f& p)
  {
    return cv::Point(static_cast<int>(std::lround(p.x() * scale * 16.f)),
                     static_cast<int>(std::lround(p.y() * scale * 16.f)));
  };
  for(const VisibleTile& t : tiles.tiles)
  {
    std::vector<cv::Point> quad;
    Eigen::Vector2f centre = Eigen::Vector2f::Zero();
    for(const Eigen::Vector2f& c : t.quad)
    {
      quad.push_back(point(c));
      centre += 0.25f * c;
    }
    cv::polylines(bgr, quad, true, tileColour(t.index), 2, cv::LINE_AA, 4);
    const std::string label = std::to_string(t.index);
    const cv::Point at = point(centre) / 16 - cv::Point(4 * static_cast<int>(label.size()), -4);
    cv::putText(bgr, label, at, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(bgr, label, at, cv::FONT_HERSHEY_SIMPLEX, 0.4, tileColour(t.index), 1, cv::LINE_AA);
  }
}

void drawHistogram(cv::Mat& canvas, const cv::Rect& area, const ColourHistogram& histogram, float fullScale)
{
  float sum = 0.f;
  for(float b : histogram.bins)
    sum += b;
  if(sum <= 0.f)
    return;
  const int bins = static_cast<int>(ColourHistogram::numberOfBins);
  const int barWidth = std::max(1, area.width / bins);
  for(int bin = 0; bin < bins; ++bin)
  {
    const float share = std::min(1.f, histogram[static_cast<std::size_t>(bin)] / fullScale);
    const int height = std::max(1, static_cast<int>(std::lround(share * static_cast<float>(area.height))));
    const cv::Rect bar(area.x + bin * barWidth, area.y + area.height - height, std::max(1, barWidth - 1), height);
    cv::rectangle(canvas, bar, histogramBinColour(static_cast<std::size_t>(bin)), cv::FILLED);
  }
  cv::line(canvas, cv::Point(area.x, area.y + area.height), cv::Point(area.x + bins * barWidth, area.y + area.height),
           cv::Scalar(200, 200, 200), 1);
}
} // namespace tessera
