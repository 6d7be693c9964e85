#include "Representations/Configuration/FieldDimensions.h"

#include "Framework/Validation.h"

namespace tessera
{
void FieldDimensions::validate() const
{
  checkPositive("fieldLength", fieldLength);
  checkPositive("fieldWidth", fieldWidth);
  checkNonNegative("borderStripWidth", borderStripWidth);
  checkPositive("lineWidth", lineWidth);
  checkPositive("centreCircleRadius", centreCircleRadius);
  checkPositive("penaltyAreaLength", penaltyAreaLength);
  checkPositive("penaltyAreaWidth", penaltyAreaWidth);
  checkNonNegative("goalAreaLength", goalAreaLength);
  checkNonNegative("goalAreaWidth", goalAreaWidth);
  checkPositive("penaltyMarkDistance", penaltyMarkDistance);
  checkPositive("goalInnerWidth", goalInnerWidth);
  checkPositive("goalHeight", goalHeight);
  checkPositive("goalDepth", goalDepth);
  checkPositive("goalPostRadius", goalPostRadius);
  checkPositive("ballRadius", ballRadius);
}
} // namespace tessera
