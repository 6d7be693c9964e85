// The SelfLocator's sensor resetting (augmented MCL): poses drawn from this frame's
// percepts, to replace particles when the filter has lost the robot. Two posts of one
// goal give two poses, mirror images of each other; one post or the centre circle a
// circle of poses. Which of a pose and its mirror image to keep is the caller's choice:
// the percepts explain both alike.
#pragma once

#include "Libs/Matching/OrientationDensity.h"
#include "Libs/Math/Pose2f.h"
#include "Modules/Modeling/SelfLocator/PerceptModel.h"
#include "Tools/Field/FieldModel.h"

#include <Eigen/Core>
#include <array>
#include <random>

namespace tessera
{
/**
 * The pose that sees the posts of one goal at `left` and `right` (robot frame; left as
 * seen from the field, so at the larger bearing) if they are the opponent goal's; the
 * second pose is its mirror image, which sees the own goal the same way.
 */
std::array<Pose2f, 2> posesFromGoal(const Eigen::Vector2f& left, const Eigen::Vector2f& right, const FieldModel& field);

/**
 * The pose that sees a post standing at `post` (field frame) at `bearing` and `distance`,
 * when the direction from the robot to the post is `direction` (field frame).
 */
Pose2f poseSeeingPost(const Eigen::Vector2f& post, float bearing, float distance, float direction);

/**
 * A pose drawn from the percepts with their noise (`parameters`), so that new samples
 * spread like the truth could: from a goal, else a post, else the centre circle, else
 * anywhere on the carpet. Orientations the percepts leave open are drawn from `compass`,
 * or uniformly without it.
 */
Pose2f drawFromPercepts(const Observations& observations, const FieldModel& field,
                        const PerceptModelParameters& parameters, const OrientationBins* compass, std::mt19937& random);

/** An orientation (rad) drawn from the density `compass`, or uniformly without it. */
float drawOrientation(const OrientationBins* compass, std::mt19937& random);
} // namespace tessera
