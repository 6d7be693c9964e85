#include "Framework/Module.h"

#include <stdexcept>

namespace tessera
{
ModuleRegistry& ModuleRegistry::instance()
{
  static ModuleRegistry registry;
  return registry;
}

bool ModuleRegistry::add(const std::string& name, Factory factory)
{
  if(!factories.emplace(name, factory).second)
    throw std::logic_error("MAKE_MODULE: two modules are called " + name);
  return true;
}

std::unique_ptr<Module> ModuleRegistry::create(const std::string& name) const
{
  const auto it = factories.find(name);
  if(it == factories.end())
    throw std::out_of_range("ModuleRegistry: no module " + name);
  return it->second();
}

std::vector<std::string> ModuleRegistry::names() const
{
  std::vector<std::string> result;
  for(const auto& [name, factory] : factories)
    result.push_back(name);
  return result;
}
} // namespace tessera
