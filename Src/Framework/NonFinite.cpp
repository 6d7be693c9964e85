#include "Framework/NonFinite.h"

#include <cmath>

namespace tessera
{
namespace
{
/** True if a non-finite number is in `value`; `path` then says where, from the outside in. */
bool findNonFinite(const nlohmann::json& value, std::string& path)
{
  if(value.is_number_float())
    return !std::isfinite(value.get<double>());
  if(value.is_object())
    for(const auto& [key, item] : value.items())
      if(findNonFinite(item, path))
      {
        path = (path.empty() || path.front() == '[') ? key + path : key + "." + path;
        return true;
      }
  if(value.is_array())
    for(std::size_t i = 0; i < value.size(); ++i)
      if(findNonFinite(value[i], path))
      {
        path = "[" + std::to_string(i) + "]" + (path.empty() || path.front() == '[' ? "" : ".") + path;
        return true;
      }
  return false;
}
} // namespace

std::string nonFinitePath(const nlohmann::json& value)
{
  std::string path;
  if(!findNonFinite(value, path))
    return "";
  return path.empty() ? "(the value itself)" : path;
}

std::string nonFiniteOnBlackboard(const Blackboard& blackboard)
{
  for(const std::string& name : blackboard.names())
  {
    std::string path;
    if(findNonFinite(blackboard.entry(name).toJson(), path))
      return path.empty() ? name : name + (path.front() == '[' ? "" : ".") + path;
  }
  return "";
}
} // namespace tessera
