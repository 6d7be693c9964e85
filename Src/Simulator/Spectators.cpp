#include "Simulator/Spectators.h"

#include "Framework/ConfigError.h"
#include "Libs/Math/Random.h"
#include "Simulator/SpectatorFigure.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace tessera
{
namespace
{
void fail(const std::string& origin, const std::string& key, const std::string& message)
{
  throw ConfigError(origin + ": key 'people." + key + "': " + message);
}

int figure(std::mt19937& random)
{
  return std::uniform_int_distribution<int>(0, spectatorFigureCount - 1)(random);
}
} // namespace

void PeopleSpec::validate(const std::string& origin) const
{
  if(walkers < 0 || walkers > 200)
    fail(origin, "walkers", "expected 0..200, got " + std::to_string(walkers));
  if(standing < 0 || standing > 200)
    fail(origin, "standing", "expected 0..200, got " + std::to_string(standing));
  if(!(distance >= 0.2f && distance <= 10.f))
    fail(origin, "distance", "expected 0.2..10 m beyond the carpet, got " + std::to_string(distance));
  if(!(walkSpeed > 0.f && walkSpeed <= 3.f))
    fail(origin, "walkSpeed", "expected (0, 3] m/s, got " + std::to_string(walkSpeed));
  if(!(minHeight >= 0.5f && maxHeight >= minHeight && maxHeight <= 2.5f))
    fail(origin, "maxHeight", "expected 0.5 <= minHeight <= maxHeight <= 2.5 m");
  for(std::size_t i = 0; i < crowds.size(); ++i)
  {
    const CrowdSpec& c = crowds[i];
    const std::string key = "crowds[" + std::to_string(i) + "]";
    if(c.count < 1 || c.count > 200)
      fail(origin, key + ".count", "expected 1..200, got " + std::to_string(c.count));
    if(c.behind != 1.f && c.behind != -1.f)
      fail(origin, key + ".behind", "expected 1 (the goal at +x) or -1 (at -x)");
    if(!(c.arrive >= 0.f))
      fail(origin, key + ".arrive", "must not be negative");
    if(c.leave >= 0.f && !(c.leave > c.arrive))
      fail(origin, key + ".leave", "must be later than 'arrive' (or negative: the crowd stays)");
    if(!(c.depth >= 0.f && c.depth <= 10.f))
      fail(origin, key + ".depth", "expected 0..10 m");
    if(!(c.width > 0.f && c.width <= 20.f))
      fail(origin, key + ".width", "expected (0, 20] m");
  }
}

Spectators::Spectators(const PeopleSpec& spec, const FieldDimensions& field, std::uint32_t seed)
    : path(field.carpetHalfLength() + spec.distance, field.carpetHalfWidth() + spec.distance)
{
  // A generator of their own: people never change what the robots' noise draws.
  std::mt19937 random(seed ^ 0x5be0cd19u);
  const float perimeter = 4.f * (path.x() + path.y());
  auto height = [&] { return uniform(random, spec.minHeight, spec.maxHeight + 1e-6f); };
  for(int i = 0; i < spec.walkers; ++i)
  {
    const float start = uniform(random, 0.f, perimeter);
    const float direction = random() % 2 ? 1.f : -1.f;
    const float speed = direction * spec.walkSpeed * uniform(random, 0.8f, 1.2f);
    walkers.push_back({start, speed, height(), figure(random)});
  }
  for(int i = 0; i < spec.standing; ++i)
  {
    const float h = height();
    standing.push_back({pointOnPath(uniform(random, 0.f, perimeter)), h, figure(random)});
  }
  for(const CrowdSpec& crowd : spec.crowds)
  {
    // They trickle in over a few seconds and trickle out again, not all in one frame.
    const float span = crowd.leave < 0.f ? 10.f : std::min(10.f, 0.25f * (crowd.leave - crowd.arrive));
    for(int i = 0; i < crowd.count; ++i)
    {
      Member m;
      m.spot = {crowd.behind * (path.x() + uniform(random, 0.f, crowd.depth)),
                uniform(random, -0.5f * crowd.width, 0.5f * crowd.width)};
      m.entry = {m.spot.x(), (random() % 2 ? 1.f : -1.f) * path.y()};
      m.arrive = crowd.arrive + uniform(random, 0.f, span);
      m.leave = crowd.leave < 0.f ? -1.f : crowd.leave - uniform(random, 0.f, span);
      m.speed = spec.walkSpeed * uniform(random, 0.8f, 1.2f);
      m.height = height();
      m.figure = figure(random);
      members.push_back(m);
    }
  }
}

Eigen::Vector2f Spectators::pointOnPath(float arc) const
{
  // Counter-clockwise from the corner at (+x, -y): along +y, then -x, then -y, then +x.
  const float length = 2.f * path.x(), width = 2.f * path.y();
  const float perimeter = 2.f * (length + width);
  float s = std::fmod(arc, perimeter);
  if(s < 0.f)
    s += perimeter;
  if(s < width)
    return {path.x(), -path.y() + s};
  if((s -= width) < length)
    return {path.x() - s, path.y()};
  if((s -= length) < width)
    return {-path.x(), path.y() - s};
  s -= width;
  return {-path.x() + s, -path.y()};
}

std::vector<PersonPose> Spectators::at(double time) const
{
  std::vector<PersonPose> people = standing;
  const float t = static_cast<float>(time);
  for(const Walker& w : walkers)
    people.push_back({pointOnPath(w.start + w.speed * t), w.height, w.figure});
  for(const Member& m : members)
  {
    const float walk = (m.spot - m.entry).norm() / m.speed;
    if(t < m.arrive - walk || (m.leave >= 0.f && t > m.leave + walk))
      continue;
    // Walking in, standing, walking out: the fraction of the way from the entry to the spot.
    float along = 1.f;
    if(t < m.arrive)
      along = 1.f - (m.arrive - t) / walk;
    else if(m.leave >= 0.f && t > m.leave)
      along = 1.f - (t - m.leave) / walk;
    people.push_back({m.entry + along * (m.spot - m.entry), m.height, m.figure});
  }
  return people;
}
} // namespace tessera
