// Provides the GoalPercept from the Image, the ColourTable, the FieldBoundary and the
// CameraMatrix. A goal post crosses the field boundary: it stands on the goal line, in
// front of the carpet's end, and rises above it. So the perceptor looks for runs of the
// goal colour (FieldDimensions::goalColour: yellow in 2012, white now) just below and just
// above the boundary, follows each down to its foot, which must stand on green with carpet
// behind it up to the boundary, and keeps it if its width and height in the image are
// what a post would have there. The foot point, projected to the ground and moved back by
// the post's radius, gives the post's centre; the crossbar, where it shows, tells which
// post of its goal it is, as seen from the field (from behind the goal line that is the
// wrong way round). Backdrop photos may show the goal colour too, which is why a post
// must reach down into the field.
#pragma once

#include "Framework/Module.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Infrastructure/Image.h"
#include "Representations/Perception/CameraMatrix.h"
#include "Representations/Perception/ColourTable.h"
#include "Representations/Perception/FieldBoundary.h"
#include "Representations/Perception/GoalPercept.h"

namespace tessera
{
struct GoalPerceptorParameters
{
  int scanStep = 2;           // pixels between the columns searched above the boundary
  int rowBelowBoundary = 2;   // pixels below the boundary the first search row lies ...
  int rowAboveBoundary = 3;   // ... and above it the second
  int maxGap = 1;             // pixels of another colour a post's run may skip
  float minWidthRatio = 0.5f; // measured / expected width of a post at its foot
  float maxWidthRatio = 1.8f;
  float minHeightRatio = 0.6f; // measured / expected height up to the top (or the image's top)
  float maxHeightRatio = 1.4f;
  float minMergedHeightRatio = 0.f; // the same where the post runs into something of its colour (a wall behind it)
  int footGreenSearch = 3;          // pixels below the foot within which green must start (plus half the width)
  float minCarpetBehind = 0.3f;     // m of carpet between a post and the field boundary behind it (border strip: 0.7)
  float crossbarMinLength = 2.f;    // post widths the crossbar must continue sideways to count
  float pairTolerance = 0.3f;       // relative: two posts this close to a goal's width apart form a goal

  /** Pixel counts and ratios >= 0, steps >= 1, each minimum at most its maximum. */
  void validate() const;
};
TESSERA_SERIALIZE(GoalPerceptorParameters, scanStep, rowBelowBoundary, rowAboveBoundary, maxGap, minWidthRatio,
                  maxWidthRatio, minHeightRatio, maxHeightRatio, minMergedHeightRatio, footGreenSearch, minCarpetBehind,
                  crossbarMinLength, pairTolerance)

class GoalPerceptor : public Module
{
  Requires<Image> image{this};
  Requires<CameraInfo> cameraInfo{this};
  Requires<CameraMatrix> cameraMatrix{this};
  Requires<ColourTable> colourTable{this};
  Requires<FieldBoundary> fieldBoundary{this};
  Requires<FieldDimensions> fieldDimensions{this};
  Provides<GoalPercept> goalPercept{this};
  Parameters<GoalPerceptorParameters> parameters{this};

public:
  void update() override;

private:
  /** A post candidate between columns left..right (inclusive) on the search row; nothing if it is none. */
  std::optional<GoalPost> examine(int left, int right, int row) const;
  /** A post's run of the goal colour in one row: the row, its centre (continuous x) and width. */
  struct Run
  {
    int row;
    float centre;
    int width;
    bool merged; // it ended where the run became much wider: the post met something of its colour
  };
  /** The post followed from its run at `row` up (dy = -1) or down (1), re-centred in every row: its last run. */
  Run track(float centre, int row, int dy, int width) const;
  bool isGoal(int x, int y) const;
  /** From (x, y), the steps in direction (dx, dy) to the last pixel of the goal colour, skipping maxGap others. */
  int follow(int x, int y, int dx, int dy) const;
  /** From (x, y) sideways (dx = -1 or 1), the last pixel of a bar of the goal colour, following its slope. */
  Eigen::Vector2i followBar(int x, int y, int dx) const;
  /** Does a crossbar leave the post's edge column at this row towards dx? */
  bool crossbarLeaves(int edge, int row, int dx, int width) const;

  ColourClass goalColour = ColourClass::yellow;
};
} // namespace tessera
