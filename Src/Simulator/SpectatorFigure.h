// The cut-out figures the spectators are drawn with: people rendered (not photographed) as
// shaded shapes — head with hair, torso in a shirt, arms, legs in trousers — each part lit as
// a vertical cylinder by a light from the upper left, with a fabric grain on the clothes, on
// a transparent ground. Drawn from a seed, so every venue has its own people and a test can
// make exactly the figure the renderer shows.
#pragma once

#include <cstdint>
#include <vector>

namespace tessera
{
constexpr int spectatorFigureCount = 8;

/** RGBA, rows from the top of the head down to the feet; alpha is 0 or 255 (a cut-out). */
struct SpectatorFigure
{
  static constexpr int width = 48, height = 128; // texels; the figure is 0.375 of its height wide
  std::vector<std::uint8_t> rgba;                // width * height * 4

  /** The figure's width over its height (the quad's aspect). */
  static constexpr float aspect() { return static_cast<float>(width) / static_cast<float>(height); }
  bool opaque(int column, int row) const
  {
    return rgba[(static_cast<std::size_t>(row) * width + column) * 4 + 3] > 127;
  }
};

/** Figure `index` (0 .. spectatorFigureCount - 1) of the set drawn from `seed`. */
SpectatorFigure makeSpectatorFigure(std::uint32_t seed, int index);
} // namespace tessera
