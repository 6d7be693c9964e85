// Provides the BackgroundTiles of this frame (Bader et al. 2012, Sec. 4.1): the wall
// tiles that, seen from the estimated robot pose (RobotPose, possibly last frame's),
// lie wholly inside the image and in front of the camera, projected with the
// CameraMatrix and CameraInfo and ordered by bearing. Partly visible tiles are dropped,
// and so is a tile whose pixels would show the carpet (a ray to a corner below the camera
// meeting the ground on the carpet): the wall provider builds none, but a wall may be
// hand-made. Without a valid pose or camera matrix nothing valid is provided: the tiles
// would land at arbitrary places. Each column stands at the depth the knowledge base
// (BackgroundModel, last frame's) keeps for it; on a wall of several depths, every
// probeInterval-th frame also projects the other columns at one depth, the depths in turn
// (with probeAllDepths at every depth), so that the knowledge base can tell which depth is right.
#pragma once

#include "Framework/Module.h"
#include "Representations/Configuration/BackgroundWall.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Modeling/BackgroundModel.h"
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
  int probeInterval = 1;       // frames between probes of another depth (0: none)
  bool probeAllDepths = false; // a probe shows every depth at once (an evaluation's cost), not one in turn

  /** Sizes >= 0, the depth > 0, the interval >= 0. */
  void validate() const;
};
TESSERA_SERIALIZE(TileProjectorParameters, minTilePixels, imageMargin, minDepth, probeInterval, probeAllDepths)

class TileProjector : public Module
{
  Requires<CameraMatrix> cameraMatrix{this};
  Requires<CameraInfo> cameraInfo{this};
  Requires<BackgroundWall> backgroundWall{this};
  Requires<FieldDimensions> fieldDimensions{this};
  Uses<RobotPose> robotPose{this};
  Uses<BackgroundModel> backgroundModel{this};
  Provides<BackgroundTiles> backgroundTiles{this};
  Parameters<TileProjectorParameters> parameters{this};

public:
  void update() override;

private:
  int frameCount = 0; // since the start, for the probes' turns
  int probesMade = 0;
};
} // namespace tessera
