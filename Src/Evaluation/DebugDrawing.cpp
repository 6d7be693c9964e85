#include "Evaluation/DebugDrawing.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace tessera
{
cv::Scalar yuvToBgr(float y, float cb, float cr)
{
  const auto clamp = [](float v) { return std::clamp(v, 0.f, 255.f); };
  return cv::Scalar(clamp(y + 1.772f * (cb - 128.f)), clamp(y - 0.344136f * (cb - 128.f) - 0.714136f * (cr - 128.f)),
                    clamp(y + 1.402f * (cr - 128.f)));
}

cv::Scalar histogramBinColour(std::size_t bin)
{
  if(bin == ColourHistogram::black)
    return cv::Scalar(20, 20, 20);
  if(bin == ColourHistogram::white)
    return cv::Scalar(245, 245, 245);
  const std::size_t layer = (bin - 2) / 4, colourClass = (bin - 2) % 4;
  const float y = 45.f + 80.f * static_cast<float>(layer);
  return yuvToBgr(y, (colourClass & 1) ? 178.f : 78.f, (colourClass & 2) ? 178.f : 78.f);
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
  // OpenCV's YUV conversions assume BT.601 video range; the NAO delivers full range.
  cv::Mat bgr(image.height, image.width, CV_8UC3);
  for(int y = 0; y < image.height; ++y)
    for(int x = 0; x < image.width; ++x)
    {
      const cv::Scalar c = yuvToBgr(image.y(x, y), image.u(x, y), image.v(x, y));
      bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<std::uint8_t>(c[0]), static_cast<std::uint8_t>(c[1]),
                                          static_cast<std::uint8_t>(c[2]));
    }
  return bgr;
}

void drawTiles(cv::Mat& bgr, const BackgroundTiles& tiles, int scale)
{
  // Sub-pixel outlines: coordinates carry 4 fractional bits.
  const auto point = [&](const Eigen::Vector2f& p) {
    return cv::Point(static_cast<int>(std::lround(p.x() * scale * 16.f)), static_cast<int>(std::lround(p.y() * scale * 16.f)));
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
