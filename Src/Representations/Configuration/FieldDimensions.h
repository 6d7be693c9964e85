// The field as the rules define it (metres). Origin at the centre, x towards the
// opponent goal, y to the left. Defaults are the SPL 2012 field; the current rules'
// field comes from a location's `fieldDimensions.json`.
#pragma once

#include "Framework/Representation.h"

namespace tessera
{
enum class GoalColour
{
  yellow, // SPL 2012
  white   // the current rules
};
TESSERA_ENUM(GoalColour, {GoalColour::yellow, "yellow"}, {GoalColour::white, "white"})

enum class BallColour
{
  orange,    // SPL 2012
  blackWhite // the current rules
};
TESSERA_ENUM(BallColour, {BallColour::orange, "orange"}, {BallColour::blackWhite, "blackWhite"})

struct FieldDimensions
{
  float fieldLength = 6.0f;      // between the goal lines' outer edges
  float fieldWidth = 4.0f;       // between the side lines' outer edges
  float borderStripWidth = 0.7f; // carpet beyond the lines
  float lineWidth = 0.05f;
  float centreCircleRadius = 0.6f; // to the line's centre
  float penaltyAreaLength = 0.6f;
  float penaltyAreaWidth = 2.2f;
  float goalAreaLength = 0.f; // 0: the field has no separate goal area
  float goalAreaWidth = 0.f;
  float penaltyMarkDistance = 1.8f; // from the goal line
  float goalInnerWidth = 1.4f;      // between the posts' inner faces
  float goalHeight = 0.8f;          // to the crossbar's underside
  float goalDepth = 0.4f;
  float goalPostRadius = 0.05f;
  GoalColour goalColour = GoalColour::yellow;
  float ballRadius = 0.0325f;
  BallColour ballColour = BallColour::orange;

  float halfLength() const { return 0.5f * fieldLength; }
  float halfWidth() const { return 0.5f * fieldWidth; }
  float carpetHalfLength() const { return halfLength() + borderStripWidth; }
  float carpetHalfWidth() const { return halfWidth() + borderStripWidth; }
  /** y of a goal post's centre: posts stand on the goal line, inner faces goalInnerWidth apart. */
  float goalPostY() const { return 0.5f * goalInnerWidth + goalPostRadius; }

  /** Lengths are finite and positive (the border strip and a goal area may be 0). */
  void validate() const;
};
TESSERA_REPRESENTATION(FieldDimensions, fieldLength, fieldWidth, borderStripWidth, lineWidth, centreCircleRadius,
                       penaltyAreaLength, penaltyAreaWidth, goalAreaLength, goalAreaWidth, penaltyMarkDistance,
                       goalInnerWidth, goalHeight, goalDepth, goalPostRadius, goalColour, ballRadius, ballColour)
} // namespace tessera
