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
  // What draws, samples or simulates the field grows with its size (the overview of a 1e9 m
  // field would need more memory than any machine has); no field is 100 m long.
  constexpr float maxLength = 100.f;
  for(const auto& [key, length] : {std::pair{"fieldLength", fieldLength}, std::pair{"fieldWidth", fieldWidth},
                                   std::pair{"borderStripWidth", borderStripWidth}, std::pair{"goalHeight", goalHeight},
                                   std::pair{"goalDepth", goalDepth}, std::pair{"ballRadius", ballRadius}})
    checkRange(key, length, 0.f, maxLength);
}
} // namespace tessera
