#include "Framework/Blackboard.h"

#include <stdexcept>

namespace tessera
{
AnyRepresentation& Blackboard::add(const RepresentationType& type)
{
  auto it = entries.find(type.name);
  if(it == entries.end())
    it = entries.emplace(type.name, type.make()).first;
  checkType(type.name, *it->second, type.type);
  return *it->second;
}

AnyRepresentation& Blackboard::entry(const std::string& name)
{
  return const_cast<AnyRepresentation&>(static_cast<const Blackboard&>(*this).entry(name));
}

const AnyRepresentation& Blackboard::entry(const std::string& name) const
{
  const auto it = entries.find(name);
  if(it == entries.end())
    throw std::out_of_range("Blackboard: no representation '" + name +
                            "' (no module requires it and the platform "
                            "has not provided it)");
  return *it->second;
}

std::vector<std::string> Blackboard::names() const
{
  std::vector<std::string> result;
  for(const auto& [name, entry] : entries)
    result.push_back(name);
  return result;
}

void Blackboard::checkType(const std::string& name, const AnyRepresentation& entry, std::type_index wanted)
{
  if(entry.type() != wanted)
    throw std::logic_error("Blackboard: representation '" + name + "' is used with two different types (" +
                           entry.type().name() + " and " + wanted.name() + ")");
}
} // namespace tessera
