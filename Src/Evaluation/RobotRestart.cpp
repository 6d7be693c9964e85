#include "Evaluation/RobotRestart.h"

#include "Modules/Modeling/BackgroundMatcher/BackgroundModelFile.h"
#include "Representations/Modeling/BackgroundModel.h"

namespace tessera
{
namespace
{
/** What `<baseName>.json` says along `config`'s search path (an empty object if nothing), with `changes` merged over
 * it. */
nlohmann::json withChanges(const Config& config, const std::string& baseName, const nlohmann::json& changes)
{
  const auto file = config.find(baseName + ".json");
  nlohmann::json values = file ? readJsonFile(*file) : nlohmann::json::object();
  values.update(changes);
  return values;
}
} // namespace

std::unique_ptr<Cycle> restartedCycle(const Cycle& old, const ModulesConfig& modules,
                                      const std::filesystem::path& ringFile)
{
  Config config = old.config();
  config.setOverride("selfLocator", withChanges(config, "selfLocator", {{"initialPlacement", "uniform"}}));
  const std::string ring = representationName<BackgroundModel>();
  const bool hasRing = old.blackboard().contains(ring);
  if(hasRing)
  {
    saveBackgroundModel(old.blackboard().get<BackgroundModel>(), ringFile);
    config.setOverride("backgroundMatcher",
                       withChanges(config, "backgroundMatcher",
                                   {{"modelFile", ringFile.string()}, {"loadModel", true}, {"saveModel", false}}));
  }
  auto cycle = std::make_unique<Cycle>(config, modules);
  if(hasRing)
    std::filesystem::remove(ringFile);
  return cycle;
}
} // namespace tessera
