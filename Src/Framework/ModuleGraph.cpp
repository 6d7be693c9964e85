#include "Framework/ModuleGraph.h"

#include <algorithm>
#include <set>
#include <sstream>

namespace tessera
{
namespace
{
std::string join(const std::vector<std::string>& items, const std::string& separator)
{
  std::string result;
  for(const std::string& item : items)
    result += (result.empty() ? "" : separator) + item;
  return result;
}

std::vector<std::string> namesOf(const Module& module, DependencyKind kind)
{
  std::vector<std::string> names;
  for(const Dependency& dependency : module.dependencies())
    if(dependency.kind == kind)
      names.push_back(dependency.type.name);
  return names;
}
} // namespace

ModulesConfig ModulesConfig::fromJson(const nlohmann::json& json, const std::string& source)
{
  // Not mergeStrict: the keys of "providers" are representation names, not known in advance.
  if(!json.is_object())
    throw ConfigError(source + ": must be an object with 'platform' and 'providers'");
  for(const auto& [key, value] : json.items())
    if(key != "platform" && key != "providers")
      throw ConfigError(source + ": unknown key '" + key + "' (did you mean '" +
                        closestName(key, {"platform", "providers"}) + "'?)");
  ModulesConfig config;
  config.source = source;
  const nlohmann::json platform = json.value("platform", nlohmann::json::array());
  if(!platform.is_array())
    throw ConfigError(source + ": key 'platform' must be an array of representation names");
  std::set<std::string> seen;
  for(const auto& entry : platform)
  {
    if(!entry.is_string())
      throw ConfigError(source + ": key 'platform' must list representation names (strings)");
    if(!seen.insert(entry.get<std::string>()).second)
      throw ConfigError(source + ": 'platform' lists " + entry.get<std::string>() + " twice");
    config.platform.push_back(entry);
  }
  const nlohmann::json providers = json.value("providers", nlohmann::json::object());
  if(!providers.is_object())
    throw ConfigError(source + ": key 'providers' must be an object (representation -> module)");
  for(const auto& [representation, module] : providers.items())
  {
    if(!module.is_string())
      throw ConfigError(source + ": key 'providers." + representation + "' must name a module (a string)");
    config.providers[representation] = module;
  }
  return config;
}

ModulesConfig ModulesConfig::load(const Config& config)
{
  const auto file = config.find("modules.json");
  if(!file)
  {
    std::string path;
    for(const auto& dir : config.searchPath())
      path += "\n  " + dir.string();
    throw ConfigError("modules.json: not found along the search path:" + path);
  }
  return fromJson(readJsonFile(*file), file->string());
}

ModuleGraph ModuleGraph::build(const ModulesConfig& modules, const ModuleRegistry& registry)
{
  ModuleGraph graph;
  graph.modules_ = modules;
  std::vector<std::string> errors;

  // Two providers: the platform and a module claim the same representation.
  for(const std::string& representation : modules.platform)
    if(const auto it = modules.providers.find(representation); it != modules.providers.end())
      errors.push_back(representation + " has two providers: the platform and " + it->second);

  // One node a selected module, created so that its declarations can be read.
  std::map<std::string, std::size_t> indexOf;
  for(const auto& [representation, moduleName] : modules.providers)
  {
    if(!registry.contains(moduleName))
    {
      const std::string guess = closestName(moduleName, registry.names());
      errors.push_back("unknown module " + moduleName + " (named as provider of " + representation + ")" +
                       (guess.empty() ? std::string() : "; did you mean " + guess + "?"));
      continue;
    }
    auto [it, isNew] = indexOf.emplace(moduleName, graph.nodes_.size());
    if(isNew)
      graph.nodes_.push_back({moduleName, registry.create(moduleName), {}});
    Node& node = graph.nodes_[it->second];
    const std::vector<std::string> provided = namesOf(*node.module, DependencyKind::provides);
    if(std::find(provided.begin(), provided.end(), representation) == provided.end())
      errors.push_back(moduleName + " is named as provider of " + representation +
                       " but does not provide it (it provides " +
                       (provided.empty() ? std::string("nothing") : join(provided, ", ")) + ")");
    else
      node.provides.push_back(representation);
  }

  // Everything read must have a provider.
  for(const Node& node : graph.nodes_)
    for(const Dependency& dependency : node.module->dependencies())
      if(dependency.kind != DependencyKind::provides && graph.providerOf(dependency.type.name).empty())
        errors.push_back(node.name + (dependency.kind == DependencyKind::uses ? " uses " : " requires ") +
                         dependency.type.name + ", which nothing provides");

  if(!errors.empty())
    throw ConfigError(modules.source + ":\n  " + join(errors, "\n  "));

  // Kahn's algorithm on REQUIRES edges; ties broken by name so that the order is stable.
  const std::size_t n = graph.nodes_.size();
  std::vector<std::set<std::size_t>> successors(n);
  std::vector<std::size_t> missingInputs(n, 0);
  for(std::size_t i = 0; i < n; ++i)
    for(const Dependency& dependency : graph.nodes_[i].module->dependencies())
      if(dependency.kind == DependencyKind::requires_)
        if(const auto it = indexOf.find(graph.providerOf(dependency.type.name)); it != indexOf.end())
        {
          if(it->second == i)
            throw ConfigError(modules.source + ": REQUIRES cycle: " + graph.nodes_[i].name + " requires " +
                              dependency.type.name + ", which it provides itself");
          if(successors[it->second].insert(i).second)
            ++missingInputs[i];
        }
  auto byName = [&](std::size_t a, std::size_t b) { return graph.nodes_[a].name < graph.nodes_[b].name; };
  std::set<std::size_t, decltype(byName)> ready(byName);
  for(std::size_t i = 0; i < n; ++i)
    if(missingInputs[i] == 0)
      ready.insert(i);
  std::vector<std::size_t> order;
  while(!ready.empty())
  {
    const std::size_t next = *ready.begin();
    ready.erase(ready.begin());
    order.push_back(next);
    for(const std::size_t successor : successors[next])
      if(--missingInputs[successor] == 0)
        ready.insert(successor);
  }

  if(order.size() < n)
  {
    // Some modules wait on each other. Walk back along unsatisfied REQUIRES edges from one
    // of them until a module repeats: that stretch is a cycle.
    std::size_t current = 0;
    while(missingInputs[current] == 0)
      ++current;
    std::vector<std::size_t> path;
    std::vector<std::string> via;
    std::map<std::size_t, std::size_t> positionInPath;
    while(!positionInPath.count(current))
    {
      positionInPath[current] = path.size();
      path.push_back(current);
      for(const Dependency& dependency : graph.nodes_[current].module->dependencies())
      {
        if(dependency.kind != DependencyKind::requires_)
          continue;
        const auto it = indexOf.find(graph.providerOf(dependency.type.name));
        if(it != indexOf.end() && missingInputs[it->second] > 0)
        {
          via.push_back(dependency.type.name);
          current = it->second;
          break;
        }
      }
    }
    // path[k] requires via[k] from path[k + 1]; the cycle starts where `current` was first met.
    std::string description;
    for(std::size_t k = positionInPath[current]; k < path.size(); ++k)
      description += graph.nodes_[path[k]].name + " requires " + via[k] + " from ";
    description += graph.nodes_[current].name;
    throw ConfigError(modules.source + ": REQUIRES cycle: " + description);
  }

  std::vector<Node> sorted;
  for(const std::size_t i : order)
    sorted.push_back(std::move(graph.nodes_[i]));
  graph.nodes_ = std::move(sorted);
  return graph;
}

std::string ModuleGraph::providerOf(const std::string& representation) const
{
  if(std::find(modules_.platform.begin(), modules_.platform.end(), representation) != modules_.platform.end())
    return "Platform";
  const auto it = modules_.providers.find(representation);
  return it == modules_.providers.end() ? std::string() : it->second;
}

std::string ModuleGraph::describe() const
{
  std::ostringstream out;
  out << "Platform provides " << (modules_.platform.empty() ? std::string("nothing") : join(modules_.platform, ", "))
      << "\n";
  int step = 1;
  for(const Node& node : nodes_)
  {
    out << step++ << ". " << node.name << "\n";
    const std::vector<std::string> requires_ = namesOf(*node.module, DependencyKind::requires_);
    const std::vector<std::string> uses = namesOf(*node.module, DependencyKind::uses);
    if(!requires_.empty())
      out << "     requires " << join(requires_, ", ") << "\n";
    if(!uses.empty())
      out << "     uses     " << join(uses, ", ") << "\n";
    out << "     provides " << join(node.provides, ", ") << "\n";
  }
  return out.str();
}

std::string ModuleGraph::toDot() const
{
  std::ostringstream out;
  out << "digraph ModuleGraph {\n  rankdir=LR;\n  node [fontname=\"Helvetica\"];\n";
  out << "  \"Platform\" [shape=box, style=filled, fillcolor=\"#dddddd\"];\n";
  std::set<std::string> representations(modules_.platform.begin(), modules_.platform.end());
  for(const Node& node : nodes_)
  {
    out << "  \"" << node.name << "\" [shape=box, style=filled, fillcolor=\"#cfe2f3\"];\n";
    for(const std::string& provided : node.provides)
      representations.insert(provided);
  }
  for(const std::string& representation : representations)
    out << "  \"rep:" << representation << "\" [label=\"" << representation << "\", shape=ellipse];\n";
  for(const std::string& representation : modules_.platform)
    out << "  \"Platform\" -> \"rep:" << representation << "\";\n";
  for(const Node& node : nodes_)
  {
    for(const std::string& provided : node.provides)
      out << "  \"" << node.name << "\" -> \"rep:" << provided << "\";\n";
    for(const Dependency& dependency : node.module->dependencies())
      if(dependency.kind == DependencyKind::requires_)
        out << "  \"rep:" << dependency.type.name << "\" -> \"" << node.name << "\";\n";
      else if(dependency.kind == DependencyKind::uses)
        out << "  \"rep:" << dependency.type.name << "\" -> \"" << node.name << "\" [style=dashed];\n";
  }
  out << "}\n";
  return out.str();
}
} // namespace tessera
