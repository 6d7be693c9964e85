// The module graph of one cycle: which module provides each representation (from a
// modules.json), checked and sorted so that every module runs after the providers of
// what it REQUIRES. USES adds no edge. Every error names the modules, representations and
// file involved: a missing provider, two providers, an unknown module, a REQUIRES cycle.
#pragma once

#include "Framework/Config.h"
#include "Framework/Module.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace tessera
{
/** What a modules.json says. */
struct ModulesConfig
{
  std::vector<std::string> platform;            // representations the platform writes
  std::map<std::string, std::string> providers; // representation -> module
  std::string source = "modules configuration"; // named in errors

  /** Reads `modules.json` along the search path of `config`. */
  static ModulesConfig load(const Config& config);
  static ModulesConfig fromJson(const nlohmann::json& json, const std::string& source);
};

class ModuleGraph
{
public:
  struct Node
  {
    std::string name;
    std::unique_ptr<Module> module;
    std::vector<std::string> provides; // what modules.json selected it for
  };

  /** Creates the modules named in `modules` and sorts them; throws ConfigError. */
  static ModuleGraph build(const ModulesConfig& modules, const ModuleRegistry& registry = ModuleRegistry::instance());

  /** The modules in execution order. */
  std::vector<Node>& nodes() { return nodes_; }
  const std::vector<Node>& nodes() const { return nodes_; }
  const ModulesConfig& modules() const { return modules_; }

  /** "who provides name": a module's name, "Platform", or "" if nobody. */
  std::string providerOf(const std::string& representation) const;

  /** The execution order, a line a module with what it requires, uses and provides. */
  std::string describe() const;
  /** Graphviz DOT: modules as boxes, representations as ellipses, REQUIRES solid, USES dashed. */
  std::string toDot() const;

private:
  ModulesConfig modules_;
  std::vector<Node> nodes_;
};
} // namespace tessera
