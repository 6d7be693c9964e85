#include "Platform/Nao/LolaMessages.h"

namespace tessera
{
namespace
{
template <std::size_t n> void readArray(const nlohmann::json& message, const char* key, std::array<float, n>& out)
{
  const auto entry = message.find(key);
  if(entry == message.end())
    throw LolaError(std::string("LoLA sensor message: no key \"") + key + "\"");
  if(!entry->is_array() || entry->size() != n)
    throw LolaError(std::string("LoLA sensor message: \"") + key + "\" should be an array of " + std::to_string(n) +
                    " numbers, is " +
                    (entry->is_array() ? "an array of " + std::to_string(entry->size()) : entry->type_name()));
  for(std::size_t i = 0; i < n; ++i)
  {
    const nlohmann::json& value = (*entry)[i];
    // LoLA sends some arrays (Status) as integers and may send flags as booleans.
    if(value.is_number())
      out[i] = value.get<float>();
    else if(value.is_boolean())
      out[i] = value.get<bool>() ? 1.f : 0.f;
    else
      throw LolaError(std::string("LoLA sensor message: \"") + key + "\"[" + std::to_string(i) + "] is a " +
                      value.type_name() + ", not a number");
  }
}

template <typename T, std::size_t n> nlohmann::json array(const std::array<T, n>& values)
{
  nlohmann::json result = nlohmann::json::array();
  for(const T value : values)
    result.push_back(value);
  return result;
}
} // namespace

LolaSensors parseLolaSensors(const nlohmann::json& message)
{
  if(!message.is_object())
    throw LolaError(std::string("LoLA sensor message: expected a map, got a ") + message.type_name());
  LolaSensors sensors;
  readArray(message, "Position", sensors.position);
  readArray(message, "Stiffness", sensors.stiffness);
  readArray(message, "Temperature", sensors.temperature);
  readArray(message, "Current", sensors.current);
  readArray(message, "Status", sensors.status);
  readArray(message, "Accelerometer", sensors.accelerometer);
  readArray(message, "Gyroscope", sensors.gyroscope);
  readArray(message, "Angles", sensors.angles);
  readArray(message, "Battery", sensors.battery);
  readArray(message, "FSR", sensors.fsr);
  readArray(message, "Touch", sensors.touch);
  readArray(message, "Sonar", sensors.sonar);
  // Informational only: a firmware without it still drives the robot.
  if(const auto config = message.find("RobotConfig"); config != message.end() && config->is_array())
    for(const nlohmann::json& item : *config)
      if(item.is_string())
        sensors.robotConfig.push_back(item.get<std::string>());
  return sensors;
}

std::vector<std::uint8_t> encodeLolaActuators(const LolaActuators& actuators)
{
  // nlohmann-json writes a float32 wherever that loses nothing, which is every value here.
  const nlohmann::json message = {{"Position", array(actuators.position)}, {"Stiffness", array(actuators.stiffness)},
                                  {"Chest", array(actuators.chest)},       {"LEar", array(actuators.lEar)},
                                  {"REar", array(actuators.rEar)},         {"LEye", array(actuators.lEye)},
                                  {"REye", array(actuators.rEye)},         {"LFoot", array(actuators.lFoot)},
                                  {"RFoot", array(actuators.rFoot)},       {"Skull", array(actuators.skull)},
                                  {"Sonar", array(actuators.sonar)}};
  return nlohmann::json::to_msgpack(message);
}
} // namespace tessera
