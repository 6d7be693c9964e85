#include "Modules/Modeling/SelfLocator/SelfLocator.h"

#include "Libs/Math/Angle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace tessera
{
namespace
{
/** Probability -> log-odds, kept finite. */
float logit(float p)
{
  p = std::clamp(p, 1e-4f, 1.f - 1e-4f);
  return std::log(p / (1.f - p));
}

float logistic(float x)
{
  return 1.f / (1.f + std::exp(-x));
}
} // namespace

std::array<Pose2f, 2> posesFromGoal(const Eigen::Vector2f& left, const Eigen::Vector2f& right, const FieldModel& field)
{
  // The opponent goal's left post is field.posts[0], its right one field.posts[1].
  const Eigen::Vector2f& fieldLeft = field.posts[0].position;
  const Eigen::Vector2f& fieldRight = field.posts[1].position;
  const Eigen::Vector2f seen = right - left, known = fieldRight - fieldLeft;
  const float rotation = normalizeAngle(std::atan2(known.y(), known.x()) - std::atan2(seen.y(), seen.x()));
  const Eigen::Vector2f middleSeen = 0.5f * (left + right), middleKnown = 0.5f * (fieldLeft + fieldRight);
  const Pose2f pose(rotation, middleKnown - Eigen::Rotation2Df(rotation) * middleSeen);
  return {pose, pose.mirrored()};
}

Pose2f poseSeeingPost(const Eigen::Vector2f& post, float bearing, float distance, float direction)
{
  return Pose2f(normalizeAngle(direction - bearing),
                post - distance * Eigen::Vector2f(std::cos(direction), std::sin(direction)));
}

/** The percepts of one frame, with what the sensor models need precomputed. */
struct SelfLocator::Observations
{
  struct Post
  {
    float bearing, distance;
    float bearingWeight, distanceWeight; // 1 / (2 sigma^2)
    PostSide side;
    Eigen::Vector2f position;
    Eigen::Vector2f direction; // unit vector at the bearing
  };
  struct Point
  {
    Eigen::Vector2f position;
    float weight; // 1 / (2 sigma^2)
  };
  std::vector<Post> posts;
  std::vector<Point> points;
  float lineExponent = 1.f; // tempers the line points to effectiveLinePoints
  bool circle = false;
  Eigen::Vector2f circleCentre = Eigen::Vector2f::Zero();
  float circleWeight = 0.f;
  std::optional<std::array<int, 2>> goal; // indices of a left and a right post of one goal

  float count() const
  {
    return static_cast<float>(posts.size()) + lineExponent * static_cast<float>(points.size()) + (circle ? 1.f : 0.f);
  }
};

void SelfLocatorParameters::validate() const
{
  checkAtLeast("particles", particles, 1);
  if(!(compassReliability > 0.5f && compassReliability < 1.f))
    throw ValueError("compassReliability",
                     "must lie between 0.5 and 1 (exclusive), got " + std::to_string(compassReliability));
}

void SelfLocator::initialize()
{
  random.seed(static_cast<std::mt19937::result_type>(parameters->seed));
}

float SelfLocator::gaussian(float sigma)
{
  return sigma > 0.f ? std::normal_distribution<float>(0.f, sigma)(random) : 0.f;
}

float SelfLocator::uniform(float from, float to)
{
  return std::uniform_real_distribution<float>(from, to)(random);
}

bool SelfLocator::compassUsable() const
{
  const SelfLocatorParameters& p = *parameters;
  const OrientationPDF& pdf = *orientationPDF;
  if(!p.useOrientationPDF || !pdf.isValid || pdf.informativeness < p.minInformativeness)
    return false;
  // The percepts leave two orientations, the estimate's and its mirror image's; a density
  // that supports neither (e.g. matched against a partly learned background) is not
  // evidence for either and is left out.
  if(!estimateKnown || !lastEstimate)
    return true;
  const float deviation = angleDistance(pdf.peak, lastEstimate->rotation);
  return std::min(deviation, pi - deviation) <= p.maxCompassDeviation;
}

void SelfLocator::place(InitialPlacement placement)
{
  const SelfLocatorParameters& p = *parameters;
  samples.assign(static_cast<std::size_t>(p.particles), Particle{});
  const FieldDimensions& f = *fieldDimensions;
  switch(placement)
  {
  case InitialPlacement::sidelines:
    placeOnSidelines(-f.halfLength(), 0.f);
    break;
  case InitialPlacement::startPose:
    for(Particle& particle : samples)
      particle.pose =
          Pose2f(normalizeAngle(p.startPose.rotation + gaussian(p.startRotationDeviation)),
                 p.startPose.translation + Eigen::Vector2f(gaussian(p.startDeviation), gaussian(p.startDeviation)));
    break;
  case InitialPlacement::ownHalf:
    for(Particle& particle : samples)
      particle.pose = Pose2f(uniform(-pi, pi), uniform(-field->carpetHalfLength, 0.f),
                             uniform(-field->carpetHalfWidth, field->carpetHalfWidth));
    break;
  case InitialPlacement::uniform:
    for(Particle& particle : samples)
      particle.pose = Pose2f(uniform(-pi, pi), uniform(-field->carpetHalfLength, field->carpetHalfLength),
                             uniform(-field->carpetHalfWidth, field->carpetHalfWidth));
    break;
  }
  for(Particle& particle : samples)
    particle.weight = 1.f / static_cast<float>(samples.size());
  averagesStarted = false;
  lastEstimate.reset();
  estimateKnown = placement != InitialPlacement::uniform;
  sideOdds = estimateKnown ? logit(p.knownSideConfidence) : 0.f;
  validity = 0.f;
  placed = true;
}

void SelfLocator::placeOnSidelines(float minX, float maxX)
{
  // Either side line, facing into the field.
  const SelfLocatorParameters& p = *parameters;
  const float y = fieldDimensions->halfWidth();
  for(std::size_t i = 0; i < samples.size(); ++i)
  {
    const float side = i % 2 == 0 ? 1.f : -1.f;
    samples[i].pose = Pose2f(normalizeAngle(-side * pi / 2.f + gaussian(p.startRotationDeviation)),
                             minX == maxX ? minX + gaussian(p.startDeviation) : uniform(minX, maxX),
                             side * y + gaussian(p.startDeviation));
  }
}

void SelfLocator::followGameState()
{
  const GameState& state = *gameState;
  if(parameters->resetOnGameState && lastPhase)
  {
    if(state.phase == GamePhase::initial && *lastPhase != GamePhase::initial)
      place(InitialPlacement::sidelines);
    else if(lastPenalized && !state.penalized)
    {
      // The rules put a robot back on a side line, level with its own penalty mark.
      place(InitialPlacement::sidelines);
      placeOnSidelines(-(fieldDimensions->halfLength() - fieldDimensions->penaltyMarkDistance),
                       -(fieldDimensions->halfLength() - fieldDimensions->penaltyMarkDistance));
    }
  }
  lastPhase = state.phase;
  lastPenalized = state.penalized;
}

void SelfLocator::moveByOdometry()
{
  const SelfLocatorParameters& p = *parameters;
  const Pose2f& odometry = odometryData->odometry;
  const Pose2f offset = lastOdometry ? lastOdometry->inverse() * odometry : Pose2f();
  lastOdometry = odometry;
  const float walked = offset.translation.norm();
  const float translationSigma = p.translationNoise * walked + p.translationDiffusion;
  const float rotationSigma =
      p.rotationNoise * std::abs(offset.rotation) + p.rotationPerMetre * walked + p.rotationDiffusion;
  for(Particle& particle : samples)
  {
    const Pose2f noisy(offset.rotation + gaussian(rotationSigma),
                       offset.translation + Eigen::Vector2f(gaussian(translationSigma), gaussian(translationSigma)));
    particle.pose = particle.pose * noisy;
  }
}

void SelfLocator::compassFactors()
{
  // The density's mass within orientationWindow of each bin, against a flat density's:
  // a window of 90 degrees asks the compass only what the symmetric field leaves open
  // (which of two opposite orientations), not the finer orientation the lines give better.
  const SelfLocatorParameters& p = *parameters;
  const OrientationBins& density = orientationPDF->density;
  const int half = std::clamp(static_cast<int>(std::lround(radToDeg(p.orientationWindow))), 0, orientationBins / 2 - 1);
  const float flat = static_cast<float>(2 * half + 1) / static_cast<float>(orientationBins);
  const float floor = std::clamp(p.orientationFloor, 0.f, 1.f);
  float mass = 0.f;
  for(int k = -half; k <= half; ++k)
    mass += density[static_cast<std::size_t>((k + orientationBins) % orientationBins)];
  for(int bin = 0; bin < orientationBins; ++bin)
  {
    compassTable[static_cast<std::size_t>(bin)] = floor + (1.f - floor) * std::max(0.f, mass) / flat;
    // Slide the window one bin on.
    mass += density[static_cast<std::size_t>((bin + half + 1) % orientationBins)] -
            density[static_cast<std::size_t>((bin - half + orientationBins) % orientationBins)];
  }
}

float SelfLocator::compassFactor(float orientation) const
{
  return compassTable[static_cast<std::size_t>(orientationBin(orientation))];
}

float SelfLocator::weighByPercepts(const Observations& o, bool compass)
{
  const SelfLocatorParameters& p = *parameters;
  const double outlier = p.outlierProbability, inlier = 1.0 - outlier;
  if(compass)
    compassFactors();

  std::vector<double> logFactors(samples.size(), 0.0);
  double maxLog = -std::numeric_limits<double>::infinity();
  for(std::size_t i = 0; i < samples.size(); ++i)
  {
    const Pose2f& pose = samples[i].pose;
    const float c = std::cos(pose.rotation), s = std::sin(pose.rotation);
    const Eigen::Vector2f& t = pose.translation;
    double posts = 1.0;
    for(const Observations::Post& post : o.posts)
    {
      float best = 0.f;
      for(const FieldPost& known : field->posts)
      {
        if(post.side != PostSide::unknown && post.side != known.side)
          continue;
        const float dx = known.position.x() - t.x(), dy = known.position.y() - t.y();
        const float rx = c * dx + s * dy, ry = -s * dx + c * dy;
        // The angle from the seen direction to the predicted one, without normalizing.
        const float bearingError = std::atan2(post.direction.x() * ry - post.direction.y() * rx,
                                              post.direction.x() * rx + post.direction.y() * ry);
        const float distanceError = std::sqrt(rx * rx + ry * ry) - post.distance;
        best = std::max(best, std::exp(-bearingError * bearingError * post.bearingWeight -
                                       distanceError * distanceError * post.distanceWeight));
      }
      posts *= outlier + inlier * best;
    }
    double lines = 1.0;
    for(const Observations::Point& point : o.points)
    {
      const Eigen::Vector2f onField(c * point.position.x() - s * point.position.y() + t.x(),
                                    s * point.position.x() + c * point.position.y() + t.y());
      const float d = distanceMap.distance(onField);
      lines *= outlier + inlier * std::exp(-d * d * point.weight);
    }
    double logFactor = std::log(posts) + o.lineExponent * std::log(lines);
    if(o.circle)
    {
      const Eigen::Vector2f predicted(-c * t.x() - s * t.y(), s * t.x() - c * t.y());
      logFactor += std::log(outlier + inlier * std::exp(-(predicted - o.circleCentre).squaredNorm() * o.circleWeight));
    }
    logFactors[i] = logFactor;
    maxLog = std::max(maxLog, logFactor);
  }

  // How well the particles explained the percepts, per percept: what augmented MCL averages.
  const float count = o.count();
  double expected = 0.0;
  for(std::size_t i = 0; i < samples.size(); ++i)
    expected += samples[i].weight * std::exp(logFactors[i] - maxLog);
  if(count > 0.f)
  {
    const float perPercept = static_cast<float>(std::exp((maxLog + std::log(std::max(expected, 1e-300))) / count));
    if(!averagesStarted)
    {
      // The long-term average starts from what a right pose would score, so that a start
      // with no particle near the truth (uniform) resets at once.
      slowAverage = std::max(perPercept, p.expectedLikelihood);
      fastAverage = perPercept;
      averagesStarted = true;
    }
    slowAverage += p.alphaSlow * (perPercept - slowAverage);
    fastAverage += p.alphaFast * (perPercept - fastAverage);
  }

  double sum = 0.0;
  for(std::size_t i = 0; i < samples.size(); ++i)
  {
    double factor = std::exp(logFactors[i] - maxLog);
    if(compass)
      factor *= compassFactor(samples[i].pose.rotation);
    samples[i].weight = static_cast<float>(samples[i].weight * factor);
    sum += samples[i].weight;
  }
  if(!(sum > 0.0))
    for(Particle& particle : samples)
      particle.weight = 1.f;
  sum = sum > 0.0 ? sum : static_cast<double>(samples.size());
  for(Particle& particle : samples)
    particle.weight = static_cast<float>(particle.weight / sum);
  return count;
}

float SelfLocator::fit(const Pose2f& pose, const Observations& o) const
{
  float total = 0.f;
  int n = 0;
  const Pose2f toRobot = pose.inverse();
  for(const Observations::Post& post : o.posts)
  {
    float best = 0.f;
    for(const FieldPost& known : field->posts)
    {
      if(post.side != PostSide::unknown && post.side != known.side)
        continue;
      const Eigen::Vector2f r = toRobot * known.position;
      const float bearingError = normalizeAngle(std::atan2(r.y(), r.x()) - post.bearing);
      const float distanceError = r.norm() - post.distance;
      best = std::max(best, std::exp(-bearingError * bearingError * post.bearingWeight -
                                     distanceError * distanceError * post.distanceWeight));
    }
    total += best;
    ++n;
  }
  for(const Observations::Point& point : o.points)
  {
    const float d = distanceMap.distance(pose * point.position);
    total += std::exp(-d * d * point.weight);
    ++n;
  }
  if(o.circle)
  {
    total += std::exp(-(toRobot * Eigen::Vector2f::Zero() - o.circleCentre).squaredNorm() * o.circleWeight);
    ++n;
  }
  return n > 0 ? total / static_cast<float>(n) : -1.f;
}

bool SelfLocator::near(const Particle& particle, const Pose2f& centre, const Eigen::Vector2f& heading) const
{
  // Within the angle: the headings' dot product at least its cosine (no normalizing).
  return (particle.pose.translation - centre.translation).squaredNorm() <= clusterRadiusSquared &&
         particle.heading.dot(heading) >= clusterCosine;
}

float SelfLocator::massNear(const Pose2f& centre) const
{
  return massNear(centre, {std::cos(centre.rotation), std::sin(centre.rotation)});
}

float SelfLocator::massNear(const Pose2f& centre, const Eigen::Vector2f& heading) const
{
  float mass = 0.f;
  for(const Particle& particle : samples)
    if(near(particle, centre, heading))
      mass += particle.weight;
  return mass;
}

Pose2f SelfLocator::meanNear(const Pose2f& centre, Eigen::Matrix3f* covariance) const
{
  const Eigen::Vector2f heading(std::cos(centre.rotation), std::sin(centre.rotation));
  float mass = 0.f;
  Eigen::Vector2f position = Eigen::Vector2f::Zero(), direction = Eigen::Vector2f::Zero();
  for(const Particle& particle : samples)
    if(near(particle, centre, heading))
    {
      mass += particle.weight;
      position += particle.weight * particle.pose.translation;
      direction += particle.weight * particle.heading;
    }
  if(!(mass > 0.f))
    return centre;
  const Pose2f mean(std::atan2(direction.y(), direction.x()), position / mass);
  if(covariance)
  {
    Eigen::Matrix3f sum = Eigen::Matrix3f::Zero();
    for(const Particle& particle : samples)
      if(near(particle, centre, heading))
      {
        const Eigen::Vector3f d(particle.pose.translation.x() - mean.translation.x(),
                                particle.pose.translation.y() - mean.translation.y(),
                                normalizeAngle(particle.pose.rotation - mean.rotation));
        sum += particle.weight * d * d.transpose();
      }
    *covariance = sum / mass;
  }
  return mean;
}

void SelfLocator::estimate(bool compass)
{
  const SelfLocatorParameters& p = *parameters;
  for(Particle& particle : samples)
    particle.heading = {std::cos(particle.pose.rotation), std::sin(particle.pose.rotation)};
  clusterRadiusSquared = p.clusterRadius * p.clusterRadius;
  clusterCosine = std::cos(p.clusterAngle);
  // The heaviest cluster: the particle with the most weight around it, among every
  // k-th (after resampling, particles stand in groups of copies anyway).
  std::size_t best = 0;
  float bestMass = -1.f;
  const std::size_t stride = std::max<std::size_t>(1, samples.size() / 64);
  for(std::size_t i = 0; i < samples.size(); i += stride)
  {
    const float mass = massNear(samples[i].pose, samples[i].heading);
    if(mass > bestMass)
    {
      bestMass = mass;
      best = i;
    }
  }
  Pose2f centre = samples[best].pose;
  // A symmetric field keeps two clusters of about equal weight; the estimate must not
  // jump between them from frame to frame.
  if(lastEstimate && massNear(*lastEstimate) * p.keepClusterRatio >= bestMass)
    centre = *lastEstimate;
  centre = meanNear(centre, nullptr);
  Eigen::Matrix3f covariance = Eigen::Matrix3f::Identity();
  Pose2f mean = meanNear(centre, &covariance);
  const std::optional<Pose2f> previous = lastEstimate;
  lastEstimate = mean;

  robotPose->pose = mean;
  robotPose->covariance = covariance + Eigen::Vector3f(1e-6f, 1e-6f, 1e-6f).asDiagonal().toDenseMatrix();
  robotPose->timestamp = frameInfo->time;

  // The playing direction. The belief that the estimate is not the mirror image of the
  // truth comes from the start (the rules place a robot on its own half) and from the
  // compass; the percepts of the symmetric field add nothing to it. It turns over with
  // the estimate when that jumps to the mirrored cluster.
  auto apart = [](const Pose2f& a, const Pose2f& b)
  { return (a.translation - b.translation).norm() + angleDistance(a.rotation, b.rotation); };
  const float jump = p.clusterRadius + p.clusterAngle;
  if(previous && apart(mean, *previous) > jump)
    // To the mirror image: the same belief about the other hypothesis. Elsewhere
    // (relocalized after being moved): the symmetric percepts cannot say on which side.
    sideOdds = apart(mean, previous->mirrored()) <= jump ? -sideOdds : 0.f;
  // Before PLAYING the rules keep every robot on its own half (placed on its side lines in
  // INITIAL, walking itself in READY, placed there in SET), so the compass may not argue:
  // a not yet learned ring turned robots at the start, and then learned the wrong side.
  // A frame's density is far sharper than the compass is reliable: its errors come in runs
  // of up to two seconds at places where the background repeats, so one frame says at most
  // what compassReliability allows.
  if(compass && gameState->phase == GamePhase::playing)
  {
    const float mostEvidence = logit(p.compassReliability);
    sideOdds +=
        p.compassSideGain *
        std::clamp(logit(1.f - tessera::mirroredProbability(orientationPDF->density, mean.rotation, p.sideWindow)),
                   -mostEvidence, mostEvidence);
  }
  const float bound = logit(p.maxSideConfidence);
  sideOdds = std::clamp(sideOdds, -bound, bound);
  if(logistic(sideOdds) < p.flipBelow)
  {
    // The compass has outweighed what was known: the truth is the mirror image.
    for(Particle& particle : samples)
    {
      particle.pose = particle.pose.mirrored();
      particle.heading = -particle.heading;
    }
    mean = mean.mirrored();
    lastEstimate = mean;
    sideOdds = -sideOdds;
    robotPose->pose = mean;
    const Eigen::Matrix3f flip = Eigen::Vector3f(-1.f, -1.f, 1.f).asDiagonal();
    robotPose->covariance = flip * robotPose->covariance * flip;
  }
  // The particles bound it too: where they keep both hypotheses, the mass at the mirror
  // image is as likely as theirs says (with half a particle of prior on each).
  const float prior = 0.5f / static_cast<float>(samples.size());
  const float here = massNear(mean), mirrored = massNear(mean.mirrored());
  sideConfidence->confidence = std::min(logistic(sideOdds), (here + prior) / (here + mirrored + 2.f * prior));
}

float SelfLocator::drawOrientation(bool compass)
{
  if(!compass)
    return uniform(-pi, pi);
  // From the compass density: a bin by its probability, then uniformly inside it.
  const OrientationBins& density = orientationPDF->density;
  float u = uniform(0.f, std::accumulate(density.begin(), density.end(), 0.f));
  int bin = 0;
  for(; bin < orientationBins - 1; ++bin)
  {
    u -= density[static_cast<std::size_t>(bin)];
    if(u <= 0.f)
      break;
  }
  return normalizeAngle(binOrientation(bin) + degToRad(uniform(-0.5f, 0.5f)));
}

bool SelfLocator::sideDecided() const
{
  const float side = logistic(sideOdds);
  return side >= parameters->knownSideConfidence || side <= 1.f - parameters->knownSideConfidence;
}

Pose2f SelfLocator::preferSide(const Pose2f& pose, bool compass)
{
  // A pose drawn from the percepts explains them as well as its mirror image. While the
  // side is believed either way, the new pose keeps the estimate's side: the playing
  // direction does not change by itself, and a single frame's compass must not turn it
  // (that is the belief's job). Undecided, the compass chooses if it can.
  const Pose2f mirror = pose.mirrored();
  float keep = 1.f, flip = 1.f;
  if(estimateKnown && lastEstimate && (sideDecided() || !compass))
  {
    keep *= 0.05f + 0.5f * (1.f + std::cos(pose.rotation - lastEstimate->rotation));
    flip *= 0.05f + 0.5f * (1.f + std::cos(mirror.rotation - lastEstimate->rotation));
  }
  else if(compass)
  {
    keep *= compassFactor(pose.rotation);
    flip *= compassFactor(mirror.rotation);
  }
  return uniform(0.f, keep + flip) < keep ? pose : mirror;
}

Pose2f SelfLocator::drawAnywhere(bool compass)
{
  return Pose2f(drawOrientation(compass), uniform(-field->carpetHalfLength, field->carpetHalfLength),
                uniform(-field->carpetHalfWidth, field->carpetHalfWidth));
}

Pose2f SelfLocator::drawFromPercepts(const Observations& o, bool compass)
{
  const SelfLocatorParameters& p = *parameters;
  // A percept drawn again with its noise, so that the new samples spread like the truth could.
  auto noisyPost = [&](const Observations::Post& post)
  {
    const float bearing = post.bearing + gaussian(p.postBearingDeviation);
    const float distance = std::max(0.05f, post.distance * (1.f + gaussian(p.postDistanceDeviation)));
    return std::pair{bearing, distance};
  };
  if(o.goal)
  {
    const auto [lb, ld] = noisyPost(o.posts[static_cast<std::size_t>((*o.goal)[0])]);
    const auto [rb, rd] = noisyPost(o.posts[static_cast<std::size_t>((*o.goal)[1])]);
    const std::array<Pose2f, 2> poses = posesFromGoal(ld * Eigen::Vector2f(std::cos(lb), std::sin(lb)),
                                                      rd * Eigen::Vector2f(std::cos(rb), std::sin(rb)), *field);
    return preferSide(poses[0], compass);
  }
  if(!o.posts.empty())
  {
    const Observations::Post& post = o.posts[std::uniform_int_distribution<std::size_t>(0, o.posts.size() - 1)(random)];
    std::vector<const FieldPost*> candidates;
    for(const FieldPost& known : field->posts)
      if(post.side == PostSide::unknown || post.side == known.side)
        candidates.push_back(&known);
    for(int attempt = 0; attempt < 10; ++attempt)
    {
      const FieldPost& known =
          *candidates[std::uniform_int_distribution<std::size_t>(0, candidates.size() - 1)(random)];
      const auto [bearing, distance] = noisyPost(post);
      // The robot stands on the field side of the goal line.
      const float towardsGoal = known.opponentGoal ? 0.f : pi;
      const Pose2f pose = poseSeeingPost(known.position, bearing, distance, towardsGoal + uniform(-pi / 2.f, pi / 2.f));
      if(field->onCarpet(pose.translation))
        return preferSide(pose, compass);
    }
  }
  if(o.circle)
  {
    // The centre seen at c puts the robot at -R(theta) c for its orientation theta.
    const float sigma = p.circleDeviation + p.lineDeviationPerMetre * o.circleCentre.norm();
    const Eigen::Vector2f seen = o.circleCentre + Eigen::Vector2f(gaussian(sigma), gaussian(sigma));
    const float rotation = drawOrientation(compass);
    return preferSide(Pose2f(rotation, -(Eigen::Rotation2Df(rotation) * seen)), compass);
  }
  return preferSide(drawAnywhere(compass), compass);
}

void SelfLocator::resample(int replaced, const Observations& o, bool compass)
{
  const std::size_t n = samples.size();
  const std::size_t kept = n - static_cast<std::size_t>(std::clamp(replaced, 0, static_cast<int>(n)));
  scratch.clear();
  // Low-variance resampling: one random offset, evenly spaced pointers into the cumulative weights.
  if(kept > 0)
  {
    const float step = 1.f / static_cast<float>(kept);
    float pointer = uniform(0.f, step), cumulative = samples[0].weight;
    std::size_t i = 0;
    for(std::size_t k = 0; k < kept; ++k)
    {
      while(pointer > cumulative && i + 1 < n)
        cumulative += samples[++i].weight;
      scratch.push_back(samples[i]);
      pointer += step;
    }
  }
  while(scratch.size() < n)
    scratch.push_back({drawFromPercepts(o, compass), 1.f});
  for(Particle& particle : scratch)
    particle.weight = 1.f / static_cast<float>(n);
  samples.swap(scratch);
}

SelfLocator::Observations SelfLocator::observe() const
{
  // This frame's percepts, prepared once for all particles.
  const SelfLocatorParameters& p = *parameters;
  Observations o;
  for(const GoalPost& post : goalPercept->posts)
  {
    const float bearingSigma = p.postBearingDeviation;
    const float distanceSigma = std::max(p.postMinDistanceDeviation, p.postDistanceDeviation * post.distance);
    o.posts.push_back({post.bearing, post.distance, 0.5f / (bearingSigma * bearingSigma),
                       0.5f / (distanceSigma * distanceSigma), post.side,
                       post.distance * Eigen::Vector2f(std::cos(post.bearing), std::sin(post.bearing)),
                       Eigen::Vector2f(std::cos(post.bearing), std::sin(post.bearing))});
  }
  // Two posts the goal's width apart are one goal; the left one (seen from the field) is at the
  // larger bearing.
  const float goalWidth = (field->posts[0].position - field->posts[1].position).norm();
  auto oneGoal = [&](const Observations::Post& a, const Observations::Post& b)
  {
    return std::abs((a.position - b.position).norm() - goalWidth) <= p.goalWidthTolerance &&
           (a.side == PostSide::unknown || b.side == PostSide::unknown || a.side != b.side);
  };
  for(std::size_t i = 0; i < o.posts.size() && !o.goal; ++i)
    for(std::size_t j = i + 1; j < o.posts.size() && !o.goal; ++j)
      if(oneGoal(o.posts[i], o.posts[j]))
      {
        const Observations::Post &a = o.posts[i], &b = o.posts[j];
        const bool aLeft = a.side == PostSide::left || b.side == PostSide::right ||
                           (a.side == PostSide::unknown && b.side == PostSide::unknown && a.bearing > b.bearing);
        const int ii = static_cast<int>(i), jj = static_cast<int>(j);
        o.goal = aLeft ? std::array<int, 2>{ii, jj} : std::array<int, 2>{jj, ii};
      }
  const std::vector<Eigen::Vector2f>& points = linePercept->points;
  const std::size_t usedPoints = std::min(points.size(), static_cast<std::size_t>(std::max(0, p.maxLinePoints)));
  for(std::size_t k = 0; k < usedPoints; ++k)
  {
    const Eigen::Vector2f& point = points[k * points.size() / usedPoints];
    const float sigma = p.lineDeviation + p.lineDeviationPerMetre * point.norm();
    o.points.push_back({point, 0.5f / (sigma * sigma)});
  }
  if(!o.points.empty())
    o.lineExponent = std::min(1.f, p.effectiveLinePoints / static_cast<float>(o.points.size()));
  if(linePercept->centreCircleSeen)
  {
    const float sigma = p.circleDeviation + p.lineDeviationPerMetre * linePercept->centreCircle.norm();
    o.circle = true;
    o.circleCentre = linePercept->centreCircle;
    o.circleWeight = 0.5f / (sigma * sigma);
  }

  return o;
}

void SelfLocator::update()
{
  const SelfLocatorParameters& p = *parameters;
  if(!field || !sameGeometry(*fieldDimensions, fieldFor))
  {
    field = std::make_unique<FieldModel>(*fieldDimensions);
    distanceMap = LineDistanceMap(*field);
    fieldFor = *fieldDimensions;
    placed = false;
  }
  if(!placed)
    place(p.initialPlacement);
  followGameState();

  if(gameState->penalized)
  {
    // Carried off the field: odometry means nothing until the robot is put back, and where
    // it stands is not known, so the pose is not valid (the BackgroundMatcher learned a
    // sideline's view into the ring at the stale pose, and turned a keeper's compass).
    lastOdometry = odometryData->odometry;
    robotPose->timestamp = frameInfo->time;
    robotPose->isValid = false;
    robotPose->validity = 0.f;
    return;
  }
  moveByOdometry();

  const Observations o = observe();
  const bool compass = compassUsable();
  const float percepts = weighByPercepts(o, compass);
  estimate(compass);
  if(percepts > 0.f)
  {
    const float f = fit(robotPose->pose, o);
    validity += p.validityRate * (f - validity);
  }
  if(!estimateKnown && validity >= p.minValidity)
    estimateKnown = true;
  robotPose->isValid = estimateKnown;
  robotPose->validity = std::clamp(validity, 0.f, 1.f);

  // Resample when the weights have become uneven, or to make room for new samples.
  int replaced = 0;
  if(percepts > 0.f && averagesStarted && slowAverage > 0.f)
  {
    const float resetProbability =
        std::clamp(1.f - fastAverage / (p.resetRatio * slowAverage), 0.f, p.maxResetFraction);
    const float expected = resetProbability * static_cast<float>(samples.size());
    replaced = static_cast<int>(expected) + (uniform(0.f, 1.f) < expected - std::floor(expected) ? 1 : 0);
  }
  // New samples from the symmetric percepts may come from either side, so what was known
  // fades with them; not while the side is decided, since preferSide() then puts every new
  // sample on the believed side (with noise, resets never stop, and a fading belief fell
  // below the BackgroundMatcher's learning threshold before its ring was learned).
  if(!sideDecided())
    sideOdds *= 1.f - static_cast<float>(replaced) / static_cast<float>(samples.size());
  double squares = 0.0;
  for(const Particle& particle : samples)
    squares += static_cast<double>(particle.weight) * particle.weight;
  const double effective = squares > 0.0 ? 1.0 / squares : 0.0;
  if(replaced > 0 || effective < p.resampleThreshold * static_cast<double>(samples.size()))
    resample(replaced, o, compass);
}

MAKE_MODULE(SelfLocator)
} // namespace tessera
