#include "Modules/Modeling/SelfLocator/SelfLocator.h"

#include "Libs/Math/Angle.h"
#include "Libs/Math/Random.h"
#include "Tools/Field/FieldModel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tessera
{
void to_json(nlohmann::json& json, const SelfLocatorParameters& parameters)
{
  json = parameters.filter;
  json.update(nlohmann::json(parameters.percepts));
  json.update(nlohmann::json(parameters.compass));
  json.update(nlohmann::json(parameters.side));
  json.update(nlohmann::json(parameters.clusters));
}

void from_json(const nlohmann::json& json, SelfLocatorParameters& parameters)
{
  // Each group takes its own keys from the flat object.
  json.get_to(parameters.filter);
  json.get_to(parameters.percepts);
  json.get_to(parameters.compass);
  json.get_to(parameters.side);
  json.get_to(parameters.clusters);
}

void ParticleFilterParameters::validate() const
{
  checkCount("particles", particles, 1, maxParticles);
  checkNonNegative("startDeviation", startDeviation);
  checkNonNegative("startRotationDeviation", startRotationDeviation);
  checkNonNegative("translationNoise", translationNoise);
  checkNonNegative("rotationNoise", rotationNoise);
  checkNonNegative("rotationPerMetre", rotationPerMetre);
  checkNonNegative("translationDiffusion", translationDiffusion);
  checkNonNegative("rotationDiffusion", rotationDiffusion);
  checkRange("alphaSlow", alphaSlow, 0.0, 1.0);
  checkRange("alphaFast", alphaFast, 0.0, 1.0);
  checkNonNegative("resetRatio", resetRatio);
  checkRange("expectedLikelihood", expectedLikelihood, 0.0, 1.0);
  checkRange("maxResetFraction", maxResetFraction, 0.0, 1.0);
  checkRange("resampleThreshold", resampleThreshold, 0.0, 1.0);
  checkRange("validityRate", validityRate, 0.0, 1.0);
  checkRange("minValidity", minValidity, 0.0, 1.0);
}

void SelfLocatorParameters::validate() const
{
  filter.validate();
  percepts.validate();
  compass.validate();
  side.validate();
  clusters.validate();
}

void SelfLocator::initialize()
{
  const SelfLocatorParameters& p = *parameters;
  random.seed(static_cast<std::mt19937::result_type>(p.filter.seed));
  compassModel = CompassModel(p.compass);
  clusters = ParticleClusters(p.clusters);
  side = SideBelief(p.side);
}

void SelfLocator::update()
{
  const ParticleFilterParameters& p = parameters->filter;
  if(!perceptModel || !sameGeometry(*fieldDimensions, fieldFor))
  {
    perceptModel.emplace(*fieldDimensions, parameters->percepts);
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
  predict();

  const Observations o = perceptModel->observe(*goalPercept, *linePercept);
  const bool compass = compassModel.usable(*orientationPDF, knownEstimate());
  const float percepts = weigh(o, compass);
  const std::optional<Pose2f> previous = lastEstimate;
  believeSide(previous, estimate(), compass);
  judgeValidity(o, percepts);

  // Resample when the weights have become uneven, or to make room for new samples. New
  // samples from the symmetric percepts may come from either side, so the side belief fades
  // with them (unless it is decided: preferSide() then puts them on the believed side).
  const int replaced = replacements(percepts);
  side.fade(static_cast<float>(replaced) / static_cast<float>(samples.size()));
  if(replaced > 0 || weightsUneven())
    resample(replaced, o, compass);
}

std::optional<Pose2f> SelfLocator::knownEstimate() const
{
  return estimateKnown ? lastEstimate : std::nullopt;
}

void SelfLocator::place(InitialPlacement placement)
{
  const ParticleFilterParameters& p = parameters->filter;
  samples.assign(static_cast<std::size_t>(p.particles), Particle{});
  const FieldDimensions& f = *fieldDimensions;
  const FieldModel& carpet = field();
  switch(placement)
  {
  case InitialPlacement::sidelines:
    placeOnSidelines(-f.halfLength(), 0.f);
    break;
  case InitialPlacement::startPose:
    for(Particle& particle : samples)
      particle.pose = Pose2f(normalizeAngle(p.startPose.rotation + gaussian(random, p.startRotationDeviation)),
                             p.startPose.translation + Eigen::Vector2f(gaussian(random, p.startDeviation),
                                                                       gaussian(random, p.startDeviation)));
    break;
  case InitialPlacement::ownHalf:
    for(Particle& particle : samples)
      particle.pose = Pose2f(uniform(random, -pi, pi), uniform(random, -carpet.carpetHalfLength, 0.f),
                             uniform(random, -carpet.carpetHalfWidth, carpet.carpetHalfWidth));
    break;
  case InitialPlacement::uniform:
    for(Particle& particle : samples)
      particle.pose =
          Pose2f(uniform(random, -pi, pi), uniform(random, -carpet.carpetHalfLength, carpet.carpetHalfLength),
                 uniform(random, -carpet.carpetHalfWidth, carpet.carpetHalfWidth));
    break;
  }
  for(Particle& particle : samples)
    particle.weight = 1.f / static_cast<float>(samples.size());
  averagesStarted = false;
  lastEstimate.reset();
  estimateKnown = placement != InitialPlacement::uniform;
  side.reset(estimateKnown);
  validity = 0.f;
  placed = true;
}

void SelfLocator::placeOnSidelines(float minX, float maxX)
{
  // Either side line, facing into the field.
  const ParticleFilterParameters& p = parameters->filter;
  const float y = fieldDimensions->halfWidth();
  for(std::size_t i = 0; i < samples.size(); ++i)
  {
    const float sign = i % 2 == 0 ? 1.f : -1.f;
    samples[i].pose = Pose2f(normalizeAngle(-sign * pi / 2.f + gaussian(random, p.startRotationDeviation)),
                             minX == maxX ? minX + gaussian(random, p.startDeviation) : uniform(random, minX, maxX),
                             sign * y + gaussian(random, p.startDeviation));
  }
}

void SelfLocator::followGameState()
{
  const GameState& state = *gameState;
  if(parameters->filter.resetOnGameState && lastPhase)
  {
    if(state.phase == GamePhase::initial && *lastPhase != GamePhase::initial)
    {
      place(InitialPlacement::sidelines);
      played = false;
    }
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

void SelfLocator::predict()
{
  const ParticleFilterParameters& p = parameters->filter;
  const Pose2f& odometry = odometryData->odometry;
  const Pose2f offset = lastOdometry ? lastOdometry->inverse() * odometry : Pose2f();
  lastOdometry = odometry;
  const float walked = offset.translation.norm();
  const float translationSigma = p.translationNoise * walked + p.translationDiffusion;
  const float rotationSigma =
      p.rotationNoise * std::abs(offset.rotation) + p.rotationPerMetre * walked + p.rotationDiffusion;
  for(Particle& particle : samples)
  {
    const Pose2f noisy(offset.rotation + gaussian(random, rotationSigma),
                       offset.translation +
                           Eigen::Vector2f(gaussian(random, translationSigma), gaussian(random, translationSigma)));
    particle.pose = particle.pose * noisy;
  }
}

float SelfLocator::weigh(const Observations& o, bool compass)
{
  const ParticleFilterParameters& p = parameters->filter;
  if(compass)
    compassModel.prepare(orientationPDF->density);

  std::vector<double> logLikelihoods(samples.size(), 0.0);
  double maxLog = -std::numeric_limits<double>::infinity();
  for(std::size_t i = 0; i < samples.size(); ++i)
  {
    logLikelihoods[i] = perceptModel->logLikelihood(samples[i].pose, o);
    maxLog = std::max(maxLog, logLikelihoods[i]);
  }

  // How well the particles explained the percepts, per percept: what augmented MCL averages.
  const float count = o.count();
  double expected = 0.0;
  for(std::size_t i = 0; i < samples.size(); ++i)
    expected += samples[i].weight * std::exp(logLikelihoods[i] - maxLog);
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
    double factor = std::exp(logLikelihoods[i] - maxLog);
    if(compass)
      factor *= compassModel.factor(samples[i].pose.rotation);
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

Pose2f SelfLocator::estimate()
{
  const PoseEstimate estimate = clusters.estimate(samples, lastEstimate, frameInfo->time);
  lastEstimate = estimate.mean;
  robotPose->pose = estimate.mean;
  robotPose->covariance = estimate.covariance + Eigen::Vector3f(1e-6f, 1e-6f, 1e-6f).asDiagonal().toDenseMatrix();
  robotPose->timestamp = frameInfo->time;
  return estimate.mean;
}

void SelfLocator::believeSide(const std::optional<Pose2f>& previous, Pose2f mean, bool compass)
{
  if(previous)
    side.followEstimate(*previous, mean, clusters.jump());
  // From the placement on the side lines in INITIAL to the first PLAYING the rules decide
  // the side, so the compass may not argue then, not even for an undecided belief: a not yet
  // learned ring turned robots at the start, and then learned the wrong side. Later (READY
  // after a goal, when a robot walks to its half by its own belief) it is the only evidence
  // there is.
  if(gameState->phase == GamePhase::playing)
    played = true;
  if(compass && played)
    side.observeCompass(orientationPDF->density, mean.rotation);
  // The teammates' word (TeamSideEvidenceProvider: already weighted, and only in PLAYING).
  if(teamSideEvidence->mirroredLogOdds != 0.f)
    side.addEvidence(-teamSideEvidence->mirroredLogOdds);
  if(side.estimateMirrored())
  {
    // The compass (or the team) has outweighed what was known: the truth is the mirror image.
    for(Particle& particle : samples)
    {
      particle.pose = particle.pose.mirrored();
      particle.heading = -particle.heading;
    }
    mean = mean.mirrored();
    lastEstimate = mean;
    side.turnOver();
    robotPose->pose = mean;
    const Eigen::Matrix3f flip = Eigen::Vector3f(-1.f, -1.f, 1.f).asDiagonal();
    robotPose->covariance = flip * robotPose->covariance * flip;
  }
  sideConfidence->confidence =
      side.confidence(clusters.massNear(samples, mean), clusters.massNear(samples, mean.mirrored()), samples.size());
}

void SelfLocator::judgeValidity(const Observations& o, float percepts)
{
  const ParticleFilterParameters& p = parameters->filter;
  if(percepts > 0.f)
  {
    const float f = perceptModel->fit(robotPose->pose, o);
    validity += p.validityRate * (f - validity);
  }
  if(!estimateKnown && validity >= p.minValidity)
    estimateKnown = true;
  robotPose->isValid = estimateKnown;
  robotPose->validity = std::clamp(validity, 0.f, 1.f);
}

int SelfLocator::replacements(float percepts)
{
  const ParticleFilterParameters& p = parameters->filter;
  if(!(percepts > 0.f && averagesStarted && slowAverage > 0.f))
    return 0;
  const float resetProbability = std::clamp(1.f - fastAverage / (p.resetRatio * slowAverage), 0.f, p.maxResetFraction);
  const float expected = resetProbability * static_cast<float>(samples.size());
  return static_cast<int>(expected) + (uniform(random, 0.f, 1.f) < expected - std::floor(expected) ? 1 : 0);
}

bool SelfLocator::weightsUneven() const
{
  double squares = 0.0;
  for(const Particle& particle : samples)
    squares += static_cast<double>(particle.weight) * particle.weight;
  const double effective = squares > 0.0 ? 1.0 / squares : 0.0;
  return effective < parameters->filter.resampleThreshold * static_cast<double>(samples.size());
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
    float pointer = uniform(random, 0.f, step), cumulative = samples[0].weight;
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
  {
    const Pose2f pose =
        drawFromPercepts(o, field(), parameters->percepts, compass ? &orientationPDF->density : nullptr, random);
    scratch.push_back({preferSide(pose, compass), 1.f});
  }
  for(Particle& particle : scratch)
    particle.weight = 1.f / static_cast<float>(n);
  samples.swap(scratch);
}

Pose2f SelfLocator::preferSide(const Pose2f& pose, bool compass)
{
  // A pose drawn from the percepts explains them as well as its mirror image. While the
  // side is believed either way, the new pose keeps the estimate's side: the playing
  // direction does not change by itself, and a single frame's compass must not turn it
  // (that is the belief's job). Undecided, the compass chooses if it can.
  const Pose2f mirror = pose.mirrored();
  float keep = 1.f, flip = 1.f;
  if(estimateKnown && lastEstimate && (side.decided() || !compass))
  {
    keep *= 0.05f + 0.5f * (1.f + std::cos(pose.rotation - lastEstimate->rotation));
    flip *= 0.05f + 0.5f * (1.f + std::cos(mirror.rotation - lastEstimate->rotation));
  }
  else if(compass)
  {
    keep *= compassModel.factor(pose.rotation);
    flip *= compassModel.factor(mirror.rotation);
  }
  return uniform(random, 0.f, keep + flip) < keep ? pose : mirror;
}

MAKE_MODULE(SelfLocator)
} // namespace tessera
