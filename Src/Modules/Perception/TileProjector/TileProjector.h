// Provides the BackgroundTiles of this frame (Bader et al. 2012, Sec. 4.1): the wall
// tiles that, seen from the estimated robot pose (RobotPose, possibly last frame's),
// lie wholly inside the image and in front of the camera, projected with the
// CameraMatrix and CameraInfo and ordered by bearing. Partly visible tiles are dropped,
// and so is a tile whose pixels would show the carpet (a ray to a corner below the camera
// meeting the ground on the carpet): the wall provider builds none, but a wall may be
// hand-made. Without a valid pose or camera matrix nothing valid is provided: the tiles
// would land at arbitrary places.
#pragma once

#include "Framework/Module.h"
#include "Representations/Configuration/BackgroundWall.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Perception/BackgroundTiles.h"
#include "Representations/Perception/CameraMatrix.h"

namespace tessera
{
struct TileProjectorParameters
{
  float minTilePixels = 100.f; // smaller quads (area in pixels) give too few pixels for a histogram
  float imageMargin = 0.f;     // a tile must stay this many pixels inside the image border
  float minDepth = 0.1f;       // every corner must be this far in front of the camera (m)

  /** Sizes >= 0, the depth > 0. */
  void validate() const;
};
TESSERA_SERIALIZE(TileProjectorParameters, minTilePixels, imageMargin, minDepth)

class TileProjector : public Module
{
  Requires<CameraMatrix> cameraMatrix{this};
  Requires<CameraInfo> cameraInfo{this};
  Requires<BackgroundWall> backgroundWall{this};
  Requires<FieldDimensions> fieldDimensions{this};
  Uses<RobotPose> robotPose{this};
  Provides<BackgroundTiles> backgroundTiles{this};
  Parameters<TileProjectorParameters> parameters{this};

public:
  void update() override;
};
} // namespace tessera
