// Provides the FieldBoundary from the Image, the ColourTable and the CameraMatrix: every
// scanStep pixels a column is scanned from the bottom up to the horizon, and the carpet
// ends where its green run ends. Gaps in the green are bridged when they are short
// (noise) or white and, down the column or across it, no thicker than a field line would
// be at that row (lines); a longer gap is something standing on the field, or the end of
// the carpet. The upper convex hull over the columns' ends then bridges what stands on
// the field.
#pragma once

#include "Framework/Module.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Infrastructure/Image.h"
#include "Representations/Perception/CameraMatrix.h"
#include "Representations/Perception/ColourTable.h"
#include "Representations/Perception/FieldBoundary.h"

#include <vector>

namespace tessera
{
struct FieldBoundaryProviderParameters
{
  int scanStep = 4;           // pixels between scan columns
  int maxGap = 4;             // pixels of any colour a green run may skip
  float lineGapFactor = 2.5f; // a white gap may be this many field line widths (at its row) thick, plus maxGap

  /** A step of at least 1, gaps >= 0. */
  void validate() const;
};
TESSERA_SERIALIZE(FieldBoundaryProviderParameters, scanStep, maxGap, lineGapFactor)

class FieldBoundaryProvider : public Module
{
  Requires<Image> image{this};
  Requires<CameraInfo> cameraInfo{this};
  Requires<CameraMatrix> cameraMatrix{this};
  Requires<ColourTable> colourTable{this};
  Requires<FieldDimensions> fieldDimensions{this};
  Provides<FieldBoundary> fieldBoundary{this};
  Parameters<FieldBoundaryProviderParameters> parameters{this};

public:
  void update() override;

private:
  /** The carpet's top edge in column x, scanning up to yStop; image height if there is no carpet. */
  int scanColumn(int x, int yStop) const;

  /** Is the white gap from row top to bottom in column x a field line crossing it? */
  bool isLine(int x, int top, int bottom) const;

  // Per row: how long a white run down and across may be for a field line (pixels).
  std::vector<float> verticalLimit, horizontalLimit;
};
} // namespace tessera
