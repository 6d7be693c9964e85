#include "Modules/Perception/GoalPerceptor/GoalPerceptor.h"

#include "Tools/Geometry/Projection.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tessera
{
void GoalPerceptorParameters::validate() const
{
  checkAtLeast("scanStep", scanStep, 1);
  checkAtLeast("rowBelowBoundary", rowBelowBoundary, 0);
  checkAtLeast("rowAboveBoundary", rowAboveBoundary, 0);
  checkAtLeast("maxGap", maxGap, 0);
  checkNonNegative("minWidthRatio", minWidthRatio);
  checkNotBelow("maxWidthRatio", maxWidthRatio, "minWidthRatio", minWidthRatio);
  checkNonNegative("minHeightRatio", minHeightRatio);
  checkNotBelow("maxHeightRatio", maxHeightRatio, "minHeightRatio", minHeightRatio);
  checkNonNegative("minMergedHeightRatio", minMergedHeightRatio);
  checkAtLeast("footGreenSearch", footGreenSearch, 0);
  checkNonNegative("minCarpetBehind", minCarpetBehind);
  checkNonNegative("crossbarMinLength", crossbarMinLength);
  checkNonNegative("pairTolerance", pairTolerance);
}

bool GoalPerceptor::isGoal(int x, int y) const
{
  const Image& img = *image;
  return x >= 0 && y >= 0 && x < img.width && y < img.height &&
         colourTable->classify(img.y(x, y), img.u(x, y), img.v(x, y)) == goalColour;
}

int GoalPerceptor::follow(int x, int y, int dx, int dy) const
{
  const int maxGap = parameters->maxGap;
  int steps = 0, gap = 0;
  for(int k = 1;; ++k)
  {
    if(isGoal(x + k * dx, y + k * dy))
    {
      steps = k;
      gap = 0;
    }
    else if(++gap > maxGap || x + k * dx < 0 || y + k * dy < 0 || x + k * dx >= image->width ||
            y + k * dy >= image->height)
      return steps;
  }
}

Eigen::Vector2i GoalPerceptor::followBar(int x, int y, int dx) const
{
  Eigen::Vector2i end(x, y);
  int gap = 0;
  for(int xx = x + dx; xx >= 0 && xx < image->width; xx += dx)
  {
    int dy = 0;
    while(dy <= 1 && !isGoal(xx, end.y() + dy))
      dy = dy <= 0 ? 1 - dy : -dy; // 0, 1, -1
    if(dy <= 1)
    {
      end = {xx, end.y() + dy};
      gap = 0;
    }
    else if(++gap > parameters->maxGap)
      break;
  }
  return end;
}

bool GoalPerceptor::crossbarLeaves(int edge, int row, int dx, int width) const
{
  const Eigen::Vector2i end = followBar(edge, row, dx);
  if(static_cast<float>(std::abs(end.x() - edge)) < parameters->crossbarMinLength * static_cast<float>(width))
    return false;
  // A bar is thin: half-way along it, the goal colour must not reach far above or below
  // it, or this is some patch of the backdrop beside the post.
  const int x = (edge + end.x()) / 2, y = (row + end.y()) / 2, off = (3 * width) / 2 + 1;
  return !isGoal(x, y - off) && !isGoal(x, y + off);
}

GoalPerceptor::Run GoalPerceptor::track(float centre, int row, int dy, int width) const
{
  Run last{row, centre, width, false};
  int gap = 0;
  for(int y = row + dy; y >= 0 && y < image->height; y += dy)
  {
    const int x = static_cast<int>(last.centre);
    int start = -1;
    for(const int d : {0, -1, 1, -2, 2})
      if(start < 0 && isGoal(x + d, y))
        start = x + d;
    if(start < 0)
    {
      if(++gap > parameters->maxGap)
        break;
      continue;
    }
    const int left = start - follow(start, y, -1, 0), right = start + follow(start, y, 1, 0);
    // Much wider is where the post meets something of its colour: the crossbar above, a
    // white goal's line below.
    if(right - left + 1 > 2 * std::max(width, 2))
    {
      last.merged = true;
      break;
    }
    last = {y, 0.5f * static_cast<float>(left + right + 1), right - left + 1, false};
    gap = 0;
  }
  return last;
}

std::optional<GoalPost> GoalPerceptor::examine(int left, int right, int row) const
{
  const GoalPerceptorParameters& p = *parameters;
  const FieldDimensions& f = *fieldDimensions;
  const CameraInfo& info = *cameraInfo;
  const int height = image->height;

  // The post's edges on the search row, to the pixel.
  int centre = (left + right) / 2;
  if(!isGoal(centre, row))
    centre = left;
  left = centre - follow(centre, row, -1, 0);
  right = centre + follow(centre, row, 1, 0);
  // A post cut by the image's side shows neither its width nor its centre.
  if(left == 0 || right == image->width - 1)
    return std::nullopt;
  const int width = right - left + 1;
  const float centreX = 0.5f * static_cast<float>(left + right + 1);

  // The foot: the post followed down row by row, re-centred on its run in each (a post
  // near the image's side leans), to where the goal colour ends.
  const Run lowest = track(centreX, row, 1, width);
  const int foot = lowest.row + 1; // the first row below the post
  if(foot >= height)
    return std::nullopt; // the foot is below the image: no distance
  const int greenSearch = p.footGreenSearch + width / 2;
  bool onGreen = false;
  for(int y = foot; y < std::min(height, foot + greenSearch) && !onGreen; ++y)
  {
    const int x = static_cast<int>(lowest.centre);
    onGreen = colourTable->classify(image->y(x, y), image->u(x, y), image->v(x, y)) == ColourClass::green;
  }
  if(!onGreen)
    return std::nullopt;

  const Eigen::Vector2f footPixel(lowest.centre, static_cast<float>(foot));
  const std::optional<Eigen::Vector2f> front = imageToGround(footPixel, *cameraMatrix, info);
  if(!front || front->norm() < 1e-3f)
    return std::nullopt;
  // The lowest visible point of a round post is the front of its base, a radius closer
  // than its axis.
  const Eigen::Vector2f axis = *front + f.goalPostRadius * front->normalized();

  // A post stands on the goal line, a border strip in front of the carpet's end: the
  // field boundary behind it must be that much farther away. Something of the goal's
  // colour in the backdrop ends at the boundary instead.
  const std::optional<Eigen::Vector2f> edge =
      imageToGround({lowest.centre, fieldBoundary->yAt(lowest.centre)}, *cameraMatrix, info);
  if(edge && edge->norm() < axis.norm() + p.minCarpetBehind)
    return std::nullopt;

  // Width: a post of diameter 2r at the depth of its axis.
  const Eigen::Vector3f axisInCamera = cameraMatrix->pose.inverse() * Eigen::Vector3f(axis.x(), axis.y(), 0.f);
  if(axisInCamera.x() <= minProjectionDepth)
    return std::nullopt;
  const float expectedWidth = info.focalLength() * 2.f * f.goalPostRadius / axisInCamera.x();
  const float widthRatio = static_cast<float>(width) / expectedWidth;
  if(widthRatio < p.minWidthRatio || widthRatio > p.maxWidthRatio)
    return std::nullopt;

  // Height: from the foot up to the post's top, or to the image's top if it is cut off
  // there. Where the post runs into something of its colour (the crossbar, a yellow wall
  // behind it), its top is unknown and only a lower bound is checked.
  const Run highest = track(centreX, row, -1, width);
  const int top = highest.row;
  const float postHeight = f.goalHeight + 2.f * f.goalPostRadius;
  const std::optional<Eigen::Vector2f> topPixel = robotToImage({axis.x(), axis.y(), postHeight}, *cameraMatrix, info);
  const float expectedTop = topPixel ? std::max(topPixel->y(), 0.f) : 0.f;
  const float expectedHeight = static_cast<float>(foot) - expectedTop;
  const float heightRatio = static_cast<float>(foot - top) / std::max(expectedHeight, 1.f);
  if(heightRatio > p.maxHeightRatio || heightRatio < (highest.merged ? p.minMergedHeightRatio : p.minHeightRatio))
    return std::nullopt;

  GoalPost post;
  post.position = axis;
  post.positionInImage = footPixel;
  post.distance = axis.norm();
  post.bearing = std::atan2(axis.y(), axis.x());
  // The crossbar leaves the post just below its top towards the goal's other post: seen
  // from the field, a crossbar going right starts at the left post. Where it leaves
  // follows from the foot's distance, which is more reliable than the post's measured top.
  const std::optional<Eigen::Vector2f> barPixel =
      robotToImage({axis.x(), axis.y(), f.goalHeight + f.goalPostRadius}, *cameraMatrix, info);
  if(barPixel && barPixel->y() >= static_cast<float>(width))
  {
    const int barRow = static_cast<int>(barPixel->y());
    const bool toLeft = crossbarLeaves(left, barRow, -1, width);
    const bool toRight = crossbarLeaves(right, barRow, 1, width);
    if(toLeft != toRight)
      post.side = toRight ? PostSide::left : PostSide::right;
  }
  return post;
}

void GoalPerceptor::update()
{
  GoalPercept& out = *goalPercept;
  out.posts.clear();
  out.timestamp = image->timestamp;
  const FieldBoundary& boundary = *fieldBoundary;
  if(!cameraMatrix->isValid || !boundary.isValid || image->empty())
    return;
  goalColour = fieldDimensions->goalColour == GoalColour::white ? ColourClass::white : ColourClass::yellow;

  const GoalPerceptorParameters& p = *parameters;
  const int step = p.scanStep;
  // Posts are searched for on a row just below the boundary first, where nothing else has
  // their colour, then on one just above it, where posts far away still show but the
  // backdrop may touch them; a run there beside a post found already is that post.
  std::vector<std::pair<int, int>> taken; // columns of the runs that gave posts
  for(const int offset : {p.rowBelowBoundary, -p.rowAboveBoundary})
  {
    auto searchRow = [&](int x)
    {
      const int y = static_cast<int>(std::floor(boundary.yAt(static_cast<float>(x) + 0.5f))) + offset;
      return std::clamp(y, 0, image->height - 1);
    };
    int runStart = -1, runEnd = -1;
    auto finish = [&]()
    {
      if(runStart < 0)
        return;
      const bool seen = std::any_of(taken.begin(), taken.end(),
                                    [&](const std::pair<int, int>& t)
                                    { return runStart <= t.second + step && runEnd >= t.first - step; });
      if(!seen)
        if(std::optional<GoalPost> post = examine(runStart, runEnd, searchRow((runStart + runEnd) / 2)))
        {
          out.posts.push_back(*post);
          taken.emplace_back(runStart, runEnd);
        }
      runStart = -1;
    };
    // Runs of columns whose search row shows the goal colour; one missed column is bridged.
    for(int x = step / 2; x < image->width; x += step)
    {
      if(isGoal(x, searchRow(x)))
      {
        if(runStart < 0)
          runStart = x;
        runEnd = x;
      }
      else if(runStart >= 0 && x - runEnd > step)
        finish();
    }
    finish();
  }
  std::sort(out.posts.begin(), out.posts.end(),
            [](const GoalPost& a, const GoalPost& b) { return a.positionInImage.x() < b.positionInImage.x(); });

  // Two posts a goal's width apart are one goal: the one on the left in the image is its left post.
  const FieldDimensions& f = *fieldDimensions;
  const float goalWidth = 2.f * f.goalPostY();
  if(out.posts.size() == 2)
  {
    GoalPost& a = out.posts[0];
    GoalPost& b = out.posts[1];
    const float apart = (a.position - b.position).norm();
    if(std::abs(apart - goalWidth) <= p.pairTolerance * goalWidth)
    {
      GoalPost& imageLeft = a.positionInImage.x() < b.positionInImage.x() ? a : b;
      GoalPost& imageRight = &imageLeft == &a ? b : a;
      if(imageLeft.side != PostSide::right && imageRight.side != PostSide::left)
      {
        imageLeft.side = PostSide::left;
        imageRight.side = PostSide::right;
      }
    }
  }
}

MAKE_MODULE(GoalPerceptor)
} // namespace tessera
