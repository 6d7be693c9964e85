// The two messages of LoLA, the NAO V6's low-level interface, as plain structs with their
// MessagePack encoding: the sensor map the robot sends at 83 Hz and the actuator map the
// client answers with. Key names, array sizes and the joint order are those of the public
// descriptions of LoLA (SoftBank's "LoLA RoboCupper documentation" as the SPL teams and
// the open nao_lola packages describe it).
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace tessera
{
class LolaError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/** LoLA's joint order, shared by every per-joint array in both directions. */
enum class LolaJoint
{
  headYaw,
  headPitch,
  lShoulderPitch,
  lShoulderRoll,
  lElbowYaw,
  lElbowRoll,
  lWristYaw,
  lHipYawPitch,
  lHipRoll,
  lHipPitch,
  lKneePitch,
  lAnklePitch,
  lAnkleRoll,
  rHipRoll,
  rHipPitch,
  rKneePitch,
  rAnklePitch,
  rAnkleRoll,
  rShoulderPitch,
  rShoulderRoll,
  rElbowYaw,
  rElbowRoll,
  rWristYaw,
  lHand,
  rHand
};
constexpr std::size_t lolaJointCount = 25; // LoLA has no RHipYawPitch: it is coupled to LHipYawPitch

using LolaJointArray = std::array<float, lolaJointCount>;

/** What the robot sends every 12 ms. */
struct LolaSensors
{
  LolaJointArray position{};            // rad
  LolaJointArray stiffness{};           // 0..1
  LolaJointArray temperature{};         // deg C
  LolaJointArray current{};             // A
  LolaJointArray status{};              // temperature status 0..3 (LoLA sends integers)
  std::array<float, 3> accelerometer{}; // m/s^2 in the torso frame; +9.81 on z standing upright
  std::array<float, 3> gyroscope{};     // rad/s about the torso's x, y, z
  std::array<float, 2> angles{};        // rad: torso roll (x) and pitch (y, positive leaning forward); 0 upright
  std::array<float, 4> battery{};       // charge 0..1, current (A), status bits, temperature (deg C)
  std::array<float, 8> fsr{};           // kg: left foot FL, FR, RL, RR, then the right foot
  std::array<float, 14> touch{};        // chest button, head front/middle/rear, bumpers, hands
  std::array<float, 2> sonar{};         // m, left and right
  std::vector<std::string> robotConfig; // body id, body version, head id, head version

  float operator[](LolaJoint joint) const { return position[static_cast<std::size_t>(joint)]; }
};

/** What the client answers each sensor message with. LED values are 0..1. */
struct LolaActuators
{
  LolaJointArray position{};    // rad
  LolaJointArray stiffness{};   // 0..1; 0 leaves the joint limp
  std::array<float, 3> chest{}; // r, g, b
  std::array<float, 10> lEar{}; // blue, one an LED
  std::array<float, 10> rEar{};
  std::array<float, 24> lEye{}; // 8 reds, 8 greens, 8 blues
  std::array<float, 24> rEye{};
  std::array<float, 3> lFoot{}; // r, g, b
  std::array<float, 3> rFoot{};
  std::array<float, 12> skull{};
  std::array<bool, 2> sonar{true, true}; // left and right sonar on
};

/**
 * The sensor map of one message (already decoded from MessagePack). A missing key, a
 * value that is not an array of numbers or an array of the wrong size is a LolaError
 * naming the key.
 */
LolaSensors parseLolaSensors(const nlohmann::json& message);

/** The actuator map as LoLA expects it, MessagePack-encoded (floats as float32). */
std::vector<std::uint8_t> encodeLolaActuators(const LolaActuators& actuators);
} // namespace tessera
