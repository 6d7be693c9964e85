#include "Libs/Network/TeamMessage.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace tessera::team
{
namespace
{
long quantize(float value, float unit, long lowest, long highest)
{
  const float steps = std::round(value / unit);
  if(!(steps == steps)) // NaN: the middle of the range would be a lie, the lowest is as much one; 0
    return 0;
  return std::clamp(static_cast<long>(std::clamp(steps, -1e9f, 1e9f)), lowest, highest);
}

void put16(std::vector<std::uint8_t>& bytes, long value)
{
  const auto bits = static_cast<std::uint16_t>(value);
  bytes.push_back(static_cast<std::uint8_t>(bits & 0xffu));
  bytes.push_back(static_cast<std::uint8_t>(bits >> 8));
}

unsigned get16(const std::uint8_t* bytes)
{
  return bytes[0] | (static_cast<unsigned>(bytes[1]) << 8);
}

float signed16(const std::uint8_t* bytes)
{
  return static_cast<float>(static_cast<std::int16_t>(static_cast<std::uint16_t>(get16(bytes))));
}

constexpr long maxRotation = 31416; // pi in 1e-4 rad, rounded up
constexpr unsigned ageNever = 65535;

gc::Decoded<TeamMessage> reject(const std::string& why)
{
  return {std::nullopt, why};
}
} // namespace

std::vector<std::uint8_t> encode(const TeamMessage& m)
{
  std::vector<std::uint8_t> bytes = {'T', 'S', static_cast<std::uint8_t>(version)};
  bytes.push_back(static_cast<std::uint8_t>(std::clamp(m.playerNumber, 1, gc::maxPlayers)));
  bytes.push_back(static_cast<std::uint8_t>((m.poseValid ? 1 : 0) | (m.ballSeen ? 2 : 0) | (m.fallen ? 4 : 0) |
                                            (m.background ? 8 : 0)));
  bytes.push_back(static_cast<std::uint8_t>(std::clamp(m.role, 0, maxRole)));
  put16(bytes, quantize(m.x, 0.001f, -32767, 32767));
  put16(bytes, quantize(m.y, 0.001f, -32767, 32767));
  put16(bytes, quantize(m.rotation, 1e-4f, -maxRotation, maxRotation));
  bytes.push_back(static_cast<std::uint8_t>(quantize(m.deviationX, 0.01f, 0, 255)));
  bytes.push_back(static_cast<std::uint8_t>(quantize(m.deviationY, 0.01f, 0, 255)));
  bytes.push_back(static_cast<std::uint8_t>(quantize(m.deviationRotation, 0.01f, 0, 255)));
  bytes.push_back(static_cast<std::uint8_t>(quantize(m.sideConfidence, 1.f / 255.f, 0, 255)));
  put16(bytes, quantize(m.ballX, 0.001f, -32767, 32767));
  put16(bytes, quantize(m.ballY, 0.001f, -32767, 32767));
  put16(bytes, m.ballAge < 0.f ? ageNever : quantize(m.ballAge, 0.01f, 0, ageNever));
  put16(bytes, m.sequence);
  if(m.background)
    encodeTiles(*m.background, bytes);
  return bytes;
}

gc::Decoded<TeamMessage> decode(const std::uint8_t* bytes, std::size_t length)
{
  if(length < size || length > gc::teamMessageMaxSize)
    return reject("size " + std::to_string(length) + " bytes, not " + std::to_string(size) + ".." +
                  std::to_string(gc::teamMessageMaxSize));
  if(bytes[0] != 'T' || bytes[1] != 'S')
    return reject("magic is not TS");
  if(bytes[2] != version && bytes[2] != 1)
    return reject("version " + std::to_string(bytes[2]) + ", not 1 or " + std::to_string(version));
  const bool block = bytes[2] == version && (bytes[4] & 8);
  if(!block && length != size)
    return reject("size " + std::to_string(length) + " bytes without a background block, not " + std::to_string(size));
  TeamMessage m;
  m.playerNumber = bytes[3];
  if(m.playerNumber < 1 || m.playerNumber > gc::maxPlayers)
    return reject("player number " + std::to_string(m.playerNumber) + " outside 1..20");
  if(bytes[4] & ~(block ? 15u : 7u))
    return reject("unknown flags " + std::to_string(bytes[4]));
  m.poseValid = bytes[4] & 1;
  m.ballSeen = bytes[4] & 2;
  m.fallen = bytes[4] & 4;
  m.role = bytes[5];
  if(m.role > maxRole)
    return reject("role " + std::to_string(m.role) + " unknown");
  m.x = 0.001f * signed16(bytes + 6);
  m.y = 0.001f * signed16(bytes + 8);
  const float rotation = signed16(bytes + 10);
  if(std::abs(rotation) > static_cast<float>(maxRotation))
    return reject("rotation " + std::to_string(rotation * 1e-4f) + " rad beyond pi");
  m.rotation = 1e-4f * rotation;
  m.deviationX = 0.01f * static_cast<float>(bytes[12]);
  m.deviationY = 0.01f * static_cast<float>(bytes[13]);
  m.deviationRotation = 0.01f * static_cast<float>(bytes[14]);
  m.sideConfidence = static_cast<float>(bytes[15]) / 255.f;
  m.ballX = 0.001f * signed16(bytes + 16);
  m.ballY = 0.001f * signed16(bytes + 18);
  const unsigned age = get16(bytes + 20);
  m.ballAge = age == ageNever ? neverSeen : 0.01f * static_cast<float>(age);
  m.sequence = static_cast<std::uint16_t>(get16(bytes + 22));
  if(block)
  {
    std::string why;
    m.background = decodeTiles(bytes + size, length - size, why);
    if(!m.background)
      return reject(why);
  }
  return {m, ""};
}
} // namespace tessera::team
