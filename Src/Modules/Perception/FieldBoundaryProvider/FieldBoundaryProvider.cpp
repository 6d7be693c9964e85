#include "Modules/Perception/FieldBoundaryProvider/FieldBoundaryProvider.h"

#include "Tools/Geometry/Projection.h"

#include <algorithm>
#include <cmath>

namespace tessera
{
void FieldBoundaryProviderParameters::validate() const
{
  checkAtLeast("scanStep", scanStep, 1);
  checkAtLeast("maxGap", maxGap, 0);
  checkNonNegative("lineGapFactor", lineGapFactor);
}

bool FieldBoundaryProvider::isLine(int x, int top, int bottom) const
{
  // A line crossing the column steeply is thin across it, though long along it. (Where
  // it meets the green, a YUV422 pixel pair may mix both colours' chroma into neither.)
  if(static_cast<float>(bottom - top + 1) <= verticalLimit[static_cast<std::size_t>(bottom)])
    return true;
  const ColourTable& table = *colourTable;
  const Image& img = *image;
  const int y = (top + bottom) / 2;
  auto white = [&](int xx) { return table.classify(img.y(xx, y), img.u(xx, y), img.v(xx, y)) == ColourClass::white; };
  int left = x, right = x;
  while(left > 0 && white(left - 1))
    --left;
  while(right + 1 < img.width && white(right + 1))
    ++right;
  return static_cast<float>(right - left + 1) <= horizontalLimit[static_cast<std::size_t>(y)];
}

int FieldBoundaryProvider::scanColumn(int x, int yStop) const
{
  const Image& img = *image;
  const ColourTable& table = *colourTable;
  const int maxGap = parameters->maxGap;
  int top = img.height;
  // The image's bottom edge counts as the start of a gap: a column may begin on a line
  // or a short obstacle and still reach the carpet.
  int gapStart = img.height;
  int notWhite = 0; // pixels in the gap that are not white: a line's edges may be mixed, see isLine()
  for(int y = img.height - 1; y >= yStop; --y)
  {
    const ColourClass c = table.classify(img.y(x, y), img.u(x, y), img.v(x, y));
    if(c == ColourClass::green)
    {
      if(gapStart >= 0)
      {
        const int gap = gapStart - 1 - y;
        if(gap > maxGap && !(notWhite <= maxGap && isLine(x, y + 1, gapStart - 1)))
          break;
        gapStart = -1;
      }
      top = y;
    }
    else
    {
      if(gapStart < 0)
        gapStart = y + 1, notWhite = 0;
      notWhite += c != ColourClass::white;
    }
  }
  return top;
}

void FieldBoundaryProvider::update()
{
  FieldBoundary& out = *fieldBoundary;
  const Image& img = *image;
  out.columns.clear();
  out.hull.clear();
  out.imageHeight = img.height;
  out.timestamp = img.timestamp;
  out.isValid = false;
  if(!cameraMatrix->isValid || img.empty())
    return;
  const Horizon h = horizon(*cameraMatrix, *cameraInfo);
  if(!h.exists && h.looksUp)
    return;

  // How thick a field line is at each row, down and across, measured in the image's
  // middle column: the ground distance one pixel covers there, against the line's width.
  verticalLimit.assign(static_cast<std::size_t>(img.height), 0.f);
  horizontalLimit.assign(static_cast<std::size_t>(img.height), 0.f);
  const float centreX = 0.5f * static_cast<float>(img.width);
  const float lineWidth = fieldDimensions->lineWidth;
  const float factor = parameters->lineGapFactor, slack = static_cast<float>(parameters->maxGap);
  for(int y = 0; y < img.height; ++y)
  {
    const float row = static_cast<float>(y);
    const auto a = imageToGround({centreX, row + 0.5f}, *cameraMatrix, *cameraInfo);
    const auto below = imageToGround({centreX, row + 1.5f}, *cameraMatrix, *cameraInfo);
    const auto beside = imageToGround({centreX + 1.f, row + 0.5f}, *cameraMatrix, *cameraInfo);
    const float down = a && below ? (*a - *below).norm() : 0.f;
    const float across = a && beside ? (*a - *beside).norm() : 0.f;
    verticalLimit[static_cast<std::size_t>(y)] = down > 0.f ? factor * lineWidth / down + slack : 0.f;
    horizontalLimit[static_cast<std::size_t>(y)] = across > 0.f ? factor * lineWidth / across + slack : 0.f;
  }

  const int step = parameters->scanStep;
  for(int x = step / 2; x < img.width; x += step)
  {
    // Rows whose centre is at or above the horizon show no ground.
    int yStop = 0;
    if(h.exists)
    {
      const std::optional<float> yh = h.yAt(static_cast<float>(x) + 0.5f);
      if(yh)
        yStop = std::clamp(static_cast<int>(std::floor(*yh - 0.5f)) + 1, 0, img.height);
    }
    const int top = scanColumn(x, yStop);
    out.columns.emplace_back(static_cast<float>(x) + 0.5f, static_cast<float>(top));
  }

  // Upper hull (image y down): pop the middle point while it lies on or below the chord.
  for(const Eigen::Vector2f& c : out.columns)
  {
    if(c.y() >= static_cast<float>(img.height))
      continue;
    while(out.hull.size() >= 2)
    {
      const Eigen::Vector2f& a = out.hull[out.hull.size() - 2];
      const Eigen::Vector2f& b = out.hull.back();
      const float cross = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
      if(cross > 0.f)
        break;
      out.hull.pop_back();
    }
    out.hull.push_back(c);
  }
  out.isValid = !out.hull.empty();
}

MAKE_MODULE(FieldBoundaryProvider)
} // namespace tessera
