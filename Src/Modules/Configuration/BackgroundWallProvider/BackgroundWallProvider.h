// Provides the BackgroundWall, the virtual wall of Bader et al. (2012, Sec. 4.1), from
// FieldDimensions and its parameters (backgroundWallProvider.json): a rectangle standing
// `offset` beyond the carpet's edge, or a circle of `radius`, cut into columns about
// `tileWidth` wide and into `rows` (bottom and top height each), with an optional
// ceiling row that leans inwards from the wall's top. Columns run counter-clockwise
// seen from above; their number is even and the wall is point-symmetric about the field
// centre, so tile (row, column) mirrors tile (row, column + columns / 2). With more than one
// of `depthScales` the robot learns for each column which depth shows the same background
// from everywhere (BackgroundModel): for a wall set up without measuring the venue.
#pragma once

#include "Framework/Module.h"
#include "Representations/Configuration/BackgroundWall.h"
#include "Representations/Configuration/FieldDimensions.h"

#include <string>
#include <vector>

namespace tessera
{
enum class WallShape
{
  rectangle,
  circle
};
TESSERA_ENUM(WallShape, {WallShape::rectangle, "rectangle"}, {WallShape::circle, "circle"})

struct WallRow
{
  float bottom = 0.2f; // m above the ground
  float top = 1.2f;

  /** At or above the ground (tiles below it would show the field), the top above the bottom. */
  void validate() const;
};
TESSERA_SERIALIZE(WallRow, bottom, top)

/**
 * A ring of tiles above the wall: its outer edge is the wall's outline at height
 * `bottom`, its inner edge the outline scaled by `innerScale` towards the centre at
 * height `top` (equal heights: a flat ceiling; top higher: a dome-like slope).
 */
struct CeilingRow
{
  bool enabled = false;
  float bottom = 2.5f;
  float top = 3.5f;
  float innerScale = 0.6f;

  /** 0 < bottom <= top, innerScale in [0, 1). */
  void validate() const;
};
TESSERA_SERIALIZE(CeilingRow, enabled, bottom, top, innerScale)

struct BackgroundWallProviderParameters
{
  WallShape shape = WallShape::rectangle;
  float offset = 0.5f;    // rectangle: how far beyond the carpet's edge (m)
  float radius = 6.f;     // circle (m)
  float tileWidth = 0.5f; // wanted width; each side (or the circle) gets a whole number of tiles
  std::vector<WallRow> rows = std::vector<WallRow>(1); // one row of WallRow{} by default
  CeilingRow ceiling;
  // Depths a column may stand at, as factors of its distance from the centre: increasing,
  // the first (where every column starts) >= 1. One: the wall stands where it is set up.
  std::vector<float> depthScales = {1.f};

  /** The shape's size > 0, tiles > 0 wide, some rows or a ceiling, each valid; depths as above. */
  void validate() const;

  // Along one side of the rectangle or half the circle (a 9 x 6 m field in 0.5 m tiles: about 25).
  static constexpr int maxTilesAlongASide = 1000;
  static constexpr int maxDepths = 16; // each depth is a ring to learn
  static constexpr float maxDepthScale = 100.f;
};
TESSERA_SERIALIZE(BackgroundWallProviderParameters, shape, offset, radius, tileWidth, rows, ceiling, depthScales)

/**
 * The wall for these parameters around this field. Throws ConfigError naming `origin`
 * and the parameter if the parameters are not valid or the wall would not stand outside
 * the carpet.
 */
BackgroundWall makeBackgroundWall(const BackgroundWallProviderParameters& parameters,
                                  const FieldDimensions& fieldDimensions,
                                  const std::string& origin = "backgroundWallProvider parameters");

class BackgroundWallProvider : public Module
{
  Requires<FieldDimensions> fieldDimensions{this};
  Provides<BackgroundWall> backgroundWall{this};
  Parameters<BackgroundWallProviderParameters> parameters{this};

public:
  void update() override;

private:
  // The wall is computed again only when the carpet it stands around changes.
  float builtForHalfLength = -1.f;
  float builtForHalfWidth = -1.f;
};
} // namespace tessera
