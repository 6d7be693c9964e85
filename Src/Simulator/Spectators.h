// People around the field: walkers going round the border, people standing at it, and
// crowds that gather behind a goal and leave again (or stay: a lasting change of the venue).
// Where each of them is at a time is worked out from the scene's "people" object and its seed
// alone, so a match is reproducible and the world keeps no state for them. They stand
// outside the carpet and neither touch the ball nor the robots; the camera sees them as
// cut-out figures (SpectatorFigure.h) in front of the backdrop and the lower tiles.
#pragma once

#include "Representations/Configuration/FieldDimensions.h"

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace tessera
{
/** People who gather behind a goal from `arrive` on and walk off again at `leave` (s). */
struct CrowdSpec
{
  int count = 8;
  float behind = 1.f; // +1: behind the goal at +x (global frame), -1: at -x
  float arrive = 0.f; // s when the first of them stands in place
  float leave = -1.f; // s when the last of them has walked off; negative: they stay
  float depth = 1.5f; // m the crowd reaches back from the walking path
  float width = 3.f;  // m along the goal line the crowd spreads over
};

struct PeopleSpec
{
  int walkers = 0;         // going round the field along the path
  int standing = 0;        // standing still at random places of the path
  float distance = 0.7f;   // m from the carpet's edge to the path that runs round it
  float walkSpeed = 1.2f;  // m/s, each walker within +-20 % of it
  float minHeight = 1.55f; // m, people's heights are drawn uniformly in between
  float maxHeight = 1.95f;
  std::vector<CrowdSpec> crowds;

  bool any() const { return walkers > 0 || standing > 0 || !crowds.empty(); }
  /** Throws ConfigError naming `origin` and the key of a value out of range. */
  void validate(const std::string& origin = "people") const;
};

/** One person at one moment: feet on the ground at `position` (global frame). */
struct PersonPose
{
  Eigen::Vector2f position = Eigen::Vector2f::Zero();
  float height = 1.75f; // m
  int figure = 0;       // which cut-out figure (SpectatorFigure.h)
};

class Spectators
{
public:
  Spectators() = default;
  /** Draws everybody's plan from `seed`; the path runs `spec.distance` beyond the carpet. */
  Spectators(const PeopleSpec& spec, const FieldDimensions& field, std::uint32_t seed);

  /** Everybody present at `time` (s). */
  std::vector<PersonPose> at(double time) const;
  /** Half the length and width of the walking path's rectangle (m). */
  Eigen::Vector2f pathHalfSize() const { return path; }

private:
  struct Walker
  {
    float start, speed, height; // arc length on the path at time 0 (m), signed speed (m/s)
    int figure;
  };
  struct Member
  {
    Eigen::Vector2f entry, spot; // where they come from (on the path) and where they stand
    float arrive, leave, speed, height;
    int figure;
  };
  Eigen::Vector2f pointOnPath(float arc) const;

  Eigen::Vector2f path = Eigen::Vector2f::Zero();
  std::vector<Walker> walkers;
  std::vector<PersonPose> standing;
  std::vector<Member> members;
};
} // namespace tessera
