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
} // namespace tessera
