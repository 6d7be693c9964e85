#include "Simulator/SpectatorFigure.h"

#include "Libs/Math/Random.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace tessera
{
namespace
{
using Colour = std::array<float, 3>; // linear-ish 0..1 before shading

Colour pick(std::mt19937& random, const std::vector<Colour>& palette)
{
  Colour c = palette[std::uniform_int_distribution<std::size_t>(0, palette.size() - 1)(random)];
  const float vary = uniform(random, 0.85f, 1.15f);
  for(float& v : c)
    v = std::clamp(v * vary, 0.f, 1.f);
  return c;
}

/** A part lit as a vertical cylinder of half-width `half` around `centre`: 0 outside it. */
float cylinderShade(float u, float centre, float half)
{
  const float n = (u - centre) / half;
  if(std::abs(n) >= 1.f)
    return 0.f;
  // Surface normal (n, sqrt(1 - n^2)) towards the viewer; the light comes from the upper left.
  return 0.45f + 0.55f * std::max(0.f, -0.45f * n + 0.89f * std::sqrt(1.f - n * n));
}

/** Cheap grain for cloth: a hash of the texel, +-8 %. */
float grain(int column, int row, std::uint32_t salt)
{
  std::uint32_t h = static_cast<std::uint32_t>(column) * 73856093u ^ static_cast<std::uint32_t>(row) * 19349663u ^ salt;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return 0.92f + 0.16f * static_cast<float>(h & 0xffu) / 255.f;
}
} // namespace

SpectatorFigure makeSpectatorFigure(std::uint32_t seed, int index)
{
  std::mt19937 random(seed * 2654435761u + static_cast<std::uint32_t>(index) * 40503u + 17u);
  const Colour skin =
      pick(random, {{0.92f, 0.76f, 0.64f}, {0.78f, 0.57f, 0.42f}, {0.55f, 0.38f, 0.26f}, {0.36f, 0.24f, 0.16f}});
  const Colour hair = pick(random, {{0.12f, 0.08f, 0.05f},
                                    {0.30f, 0.19f, 0.10f},
                                    {0.75f, 0.62f, 0.38f},
                                    {0.55f, 0.55f, 0.55f},
                                    {0.05f, 0.05f, 0.05f}});
  const Colour shirt = pick(random, {{0.80f, 0.12f, 0.12f},
                                     {0.15f, 0.30f, 0.70f},
                                     {0.92f, 0.92f, 0.90f},
                                     {0.15f, 0.15f, 0.17f},
                                     {0.20f, 0.55f, 0.30f},
                                     {0.95f, 0.75f, 0.20f},
                                     {0.55f, 0.35f, 0.60f},
                                     {0.60f, 0.60f, 0.62f}});
  const Colour trousers =
      pick(random, {{0.18f, 0.25f, 0.45f}, {0.10f, 0.10f, 0.12f}, {0.70f, 0.62f, 0.48f}, {0.40f, 0.40f, 0.42f}});
  const Colour shoes = pick(random, {{0.08f, 0.08f, 0.08f}, {0.85f, 0.85f, 0.85f}, {0.35f, 0.22f, 0.12f}});
  // Build: shoulders and hips a little wider or narrower, arms a little away from the body.
  const float build = uniform(random, 0.9f, 1.1f), armOut = uniform(random, 0.0f, 0.012f);
  const std::uint32_t salt = random();

  SpectatorFigure figure;
  const int w = SpectatorFigure::width, h = SpectatorFigure::height;
  figure.rgba.assign(static_cast<std::size_t>(w) * h * 4, 0);
  for(int row = 0; row < h; ++row)
    for(int column = 0; column < w; ++column)
    {
      // In heights: v from the feet (0) to the top of the head (1), u across, 0 in the middle.
      const float v = 1.f - (static_cast<float>(row) + 0.5f) / h;
      const float u = ((static_cast<float>(column) + 0.5f) / w - 0.5f) * SpectatorFigure::aspect();
      const float au = std::abs(u);
      float shade = 0.f;
      Colour c{};
      bool cloth = false;
      if(v > 0.87f)
      { // head: an ellipse, hair on its top third and at the back
        const float dv = (v - 0.935f) / 0.065f, du = u / 0.055f;
        if(du * du + dv * dv < 1.f)
          shade = cylinderShade(u, 0.f, 0.055f), c = dv > 0.35f || std::abs(du) > 0.85f ? hair : skin;
      }
      else if(v > 0.84f)
      { // neck
        if(au < 0.022f)
          shade = cylinderShade(u, 0.f, 0.022f), c = skin;
      }
      else if(v > 0.48f)
      { // torso, narrowing from the shoulders to the hips, arms beside it
        const float half = build * (0.12f - 0.05f * (0.84f - v) / 0.36f);
        const float armCentre = build * 0.12f + 0.028f + armOut, armHalf = 0.026f;
        if(au < half)
          shade = cylinderShade(u, 0.f, half), c = v > 0.53f ? shirt : trousers, cloth = true;
        else if(v > 0.45f && std::abs(au - armCentre) < armHalf)
          shade = cylinderShade(au, armCentre, armHalf), c = v > 0.6f ? shirt : skin, cloth = v > 0.6f;
      }
      else if(v > 0.42f)
      { // hands below the torso's end
        const float armCentre = build * 0.12f + 0.028f + armOut;
        if(std::abs(au - armCentre) < 0.022f)
          shade = cylinderShade(au, armCentre, 0.022f), c = skin;
        else if(au < build * 0.07f)
          shade = cylinderShade(u, 0.f, build * 0.07f), c = trousers, cloth = true;
      }
      else
      { // legs, a gap between them, shoes at the bottom
        const float legCentre = build * 0.042f, legHalf = 0.036f;
        if(std::abs(au - legCentre) < legHalf && !(v > 0.06f && au < 0.008f))
          shade = cylinderShade(au, legCentre, legHalf), c = v < 0.03f ? shoes : trousers, cloth = v >= 0.03f;
      }
      if(shade <= 0.f)
        continue;
      const float fabric = cloth ? grain(column, row, salt) : 1.f;
      std::uint8_t* p = figure.rgba.data() + (static_cast<std::size_t>(row) * w + column) * 4;
      for(int k = 0; k < 3; ++k)
        p[k] = static_cast<std::uint8_t>(std::lround(255.f * std::clamp(c[k] * shade * fabric, 0.f, 1.f)));
      p[3] = 255;
    }
  return figure;
}
} // namespace tessera
