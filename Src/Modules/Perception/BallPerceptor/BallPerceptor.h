// Provides the BallPercept from the Image, the ColourTable, the FieldBoundary and the
// CameraMatrix, for the 2012 rules' orange ball (BallColour::orange in FieldDimensions;
// other ball colours are not looked for, the percept stays unseen). Below the field
// boundary a grid as fine as a ball's radius at each row looks for orange; around each
// orange pixel the blob's edge is found in sixteen directions and a circle fitted to it.
// The circle's centre, as a ray meeting the plane of ball centres (z = ball radius),
// gives the position; a blob is a ball if its radius is the one a ball would have there
// (this is what tells the ball from a red jersey, which is larger and higher up).
#pragma once

#include "Framework/Module.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Infrastructure/Image.h"
#include "Representations/Perception/BallPercept.h"
#include "Representations/Perception/CameraMatrix.h"
#include "Representations/Perception/ColourTable.h"
#include "Representations/Perception/FieldBoundary.h"

#include <Eigen/Core>
#include <optional>

namespace tessera
{
struct BallPerceptorParameters
{
  int minStep = 2;             // pixels: the finest scan grid ...
  int maxStep = 16;            // ... and the coarsest
  float minRadiusRatio = 0.6f; // measured / expected radius in the image
  float maxRadiusRatio = 1.5f;
  int minEdgePoints = 6; // of the 16 directions, those that found an edge inside the image
  int maxGap = 1;        // pixels of another colour skipped inside the blob

  /** 1 <= minStep <= maxStep, ratios >= 0 and ordered, at most 16 edge points. */
  void validate() const;
};
TESSERA_SERIALIZE(BallPerceptorParameters, minStep, maxStep, minRadiusRatio, maxRadiusRatio, minEdgePoints, maxGap)

class BallPerceptor : public Module
{
  Requires<Image> image{this};
  Requires<CameraInfo> cameraInfo{this};
  Requires<CameraMatrix> cameraMatrix{this};
  Requires<ColourTable> colourTable{this};
  Requires<FieldBoundary> fieldBoundary{this};
  Requires<FieldDimensions> fieldDimensions{this};
  Provides<BallPercept> ballPercept{this};
  Parameters<BallPerceptorParameters> parameters{this};

public:
  void update() override;

private:
  struct Candidate
  {
    Eigen::Vector2f centre = Eigen::Vector2f::Zero();   // pixels
    float radius = 0.f;                                 // pixels
    Eigen::Vector2f position = Eigen::Vector2f::Zero(); // ground, robot frame
    float score = 0.f;                                  // |log(measured / expected radius)|
  };
  struct Box
  {
    float x0, y0, x1, y1;
    bool contains(float x, float y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
  };
  bool isBall(int x, int y) const;
  /** Steps from (x, y) in direction (dx, dy) to the blob's last pixel, skipping maxGap others. */
  int extent(float x, float y, float dx, float dy) const;
  /** The ball whose blob holds the orange pixel (x, y), if it is one; `blob` gets the blob's extent either way. */
  std::optional<Candidate> examine(int x, int y, Box& blob) const;
  /** The ball's radius in pixels if its centre were on the ray through this pixel; 0 if that ray misses the ground. */
  float expectedRadius(const Eigen::Vector2f& pixel) const;
};
} // namespace tessera
