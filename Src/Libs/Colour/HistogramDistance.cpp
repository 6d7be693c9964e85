#include "Libs/Colour/HistogramDistance.h"

#include <algorithm>
#include <cmath>

namespace tessera
{
float chiSquareDistance(const ColourHistogram& a, const ColourHistogram& b)
{
  float sum = 0.f;
  for(std::size_t i = 0; i < ColourHistogram::numberOfBins; ++i)
  {
    const float total = a[i] + b[i];
    if(total > 0.f)
      sum += (a[i] - b[i]) * (a[i] - b[i]) / total;
  }
  return sum;
}

float bhattacharyyaDistance(const ColourHistogram& a, const ColourHistogram& b)
{
  float coefficient = 0.f;
  float massA = 0.f, massB = 0.f;
  for(std::size_t i = 0; i < ColourHistogram::numberOfBins; ++i)
  {
    coefficient += std::sqrt(a[i] * b[i]);
    massA += a[i];
    massB += b[i];
  }
  if(massA == 0.f && massB == 0.f)
    return 0.f;
  return std::sqrt(std::max(0.f, 1.f - coefficient));
}

float intersectionDistance(const ColourHistogram& a, const ColourHistogram& b)
{
  float common = 0.f;
  float massA = 0.f, massB = 0.f;
  for(std::size_t i = 0; i < ColourHistogram::numberOfBins; ++i)
  {
    common += std::min(a[i], b[i]);
    massA += a[i];
    massB += b[i];
  }
  if(massA == 0.f && massB == 0.f)
    return 0.f;
  return std::max(0.f, 1.f - common);
}

float l1Distance(const ColourHistogram& a, const ColourHistogram& b)
{
  float sum = 0.f;
  for(std::size_t i = 0; i < ColourHistogram::numberOfBins; ++i)
    sum += std::abs(a[i] - b[i]);
  return sum;
}

float histogramDistance(HistogramDistance kind, const ColourHistogram& a, const ColourHistogram& b)
{
  switch(kind)
  {
  case HistogramDistance::chiSquare:
    return chiSquareDistance(a, b);
  case HistogramDistance::bhattacharyya:
    return bhattacharyyaDistance(a, b);
  case HistogramDistance::intersection:
    return intersectionDistance(a, b);
  case HistogramDistance::l1:
    return l1Distance(a, b);
  }
  return l1Distance(a, b);
}

std::vector<float> binMajor(std::span<const ColourHistogram> histograms)
{
  const std::size_t count = histograms.size();
  std::vector<float> bins(ColourHistogram::numberOfBins * count);
  for(std::size_t c = 0; c < count; ++c)
    for(std::size_t i = 0; i < ColourHistogram::numberOfBins; ++i)
      bins[i * count + c] = histograms[c][i];
  return bins;
}

void histogramDistances(HistogramDistance kind, const ColourHistogram& a, const float* bins, std::size_t count,
                        float* distances)
{
  // Each loop over c does for histogram c what the single distance above does, bin by
  // bin in the same order; branches became selects, so that the loops vectorize.
  constexpr std::size_t n = ColourHistogram::numberOfBins;
  float massA = 0.f;
  for(std::size_t i = 0; i < n; ++i)
    massA += a[i];
  // The masses only tell two empty histograms apart; with any mass in a, no c needs its own.
  const bool needMassB =
      massA == 0.f && (kind == HistogramDistance::bhattacharyya || kind == HistogramDistance::intersection);
  std::vector<float> massB(needMassB ? count : 0, 0.f);
  std::fill(distances, distances + count, 0.f);
  for(std::size_t i = 0; i < n; ++i)
  {
    const float ai = a[i];
    const float* const b = bins + i * count;
    if(needMassB)
      for(std::size_t c = 0; c < count; ++c)
        massB[c] += b[c];
    // An empty bin of a adds sqrt(0 * b) = +0 or min(0, b) = 0 to every sum: nothing, for b's
    // bins finite and >= 0. A tile's histogram leaves about half of its bins empty.
    if(ai == 0.f && (kind == HistogramDistance::bhattacharyya || kind == HistogramDistance::intersection))
      continue;
    switch(kind)
    {
    case HistogramDistance::chiSquare:
      for(std::size_t c = 0; c < count; ++c)
      {
        const float total = ai + b[c];
        const float term = (ai - b[c]) * (ai - b[c]) / total;
        distances[c] = total > 0.f ? distances[c] + term : distances[c];
      }
      break;
    case HistogramDistance::bhattacharyya:
      for(std::size_t c = 0; c < count; ++c)
        distances[c] += std::sqrt(ai * b[c]); // the coefficient, for now
      break;
    case HistogramDistance::intersection:
      for(std::size_t c = 0; c < count; ++c)
        distances[c] += std::min(ai, b[c]); // what the two have in common, for now
      break;
    case HistogramDistance::l1:
      for(std::size_t c = 0; c < count; ++c)
        distances[c] += std::abs(ai - b[c]);
      break;
    }
  }
  const auto bothEmpty = [&](std::size_t c) { return needMassB && massB[c] == 0.f; };
  if(kind == HistogramDistance::bhattacharyya)
    for(std::size_t c = 0; c < count; ++c)
      distances[c] = bothEmpty(c) ? 0.f : std::sqrt(std::max(0.f, 1.f - distances[c]));
  else if(kind == HistogramDistance::intersection)
    for(std::size_t c = 0; c < count; ++c)
      distances[c] = bothEmpty(c) ? 0.f : std::max(0.f, 1.f - distances[c]);
}
} // namespace tessera
