// Draws from a generator of the caller's, which keeps the sequence (and with it a seeded
// run) reproducible.
#pragma once

#include <random>

namespace tessera
{
/** Normally distributed around 0 with deviation `sigma`; 0 for a sigma of 0 or less. */
inline float gaussian(std::mt19937& random, float sigma)
{
  return sigma > 0.f ? std::normal_distribution<float>(0.f, sigma)(random) : 0.f;
}

/** Uniformly distributed in [-most, most); 0 (and no draw) for a most of 0 or less. */
inline float uniformWithin(std::mt19937& random, float most)
{
  return most > 0.f ? std::uniform_real_distribution<float>(-most, most)(random) : 0.f;
}

/** Uniformly distributed in [from, to). */
inline float uniform(std::mt19937& random, float from, float to)
{
  return std::uniform_real_distribution<float>(from, to)(random);
}
} // namespace tessera
