#include "Platform/Log/Logger.h"

#include "Framework/NonFinite.h"

namespace tessera
{
namespace
{
LogHeader headerFor(const std::vector<std::string>& representations, const Config& config,
                    const nlohmann::json& recordedWith, const std::string& replayScenario = "")
{
  LogHeader header;
  header.representations = representations;
  header.settings = {{"robot", config.selection().robot},
                     {"location", config.selection().location},
                     {"scenario", config.selection().scenario}};
  if(!replayScenario.empty())
    header.settings["replayScenario"] = replayScenario;
  header.recordedWith = recordedWith.is_null() ? nlohmann::json::object() : recordedWith;
  return header;
}

} // namespace

void LoggerParameters::validate() const
{
  if(compressionLevel < 0 || compressionLevel > maxImageCompressionLevel)
    throw ConfigError("compressionLevel: " + std::to_string(compressionLevel) + " is not in 0.." +
                      std::to_string(maxImageCompressionLevel) + " (0: images raw)");
  for(const std::string& name : representations)
    if(name.empty())
      throw ConfigError("representations: an empty name");
}

Logger::Logger(const Config& config, const std::filesystem::path& file, const nlohmann::json& recordedWith)
{
  LoggerParameters parameters;
  config.loadInto("logger", parameters, &source);
  try
  {
    parameters.validate();
  }
  catch(const ConfigError& e)
  {
    throw ConfigError(source + ": " + e.what());
  }
  selected = parameters.representations;
  writer_ = std::make_unique<LogWriter>(file, headerFor(selected, config, recordedWith, parameters.replayScenario),
                                        parameters.compressionLevel);
}

Logger::Logger(const std::vector<std::string>& representations, const Config& config, const std::filesystem::path& file,
               const nlohmann::json& recordedWith)
    : selected(representations),
      writer_(std::make_unique<LogWriter>(file, headerFor(representations, config, recordedWith)))
{
  if(source.empty())
    source = "the logger's selection";
}

void Logger::record(const Blackboard& blackboard, std::int64_t frame)
{
  LogFrame logFrame;
  logFrame.frame = frame;
  for(const std::string& name : selected)
  {
    if(!blackboard.contains(name))
      throw LogError(source + ": logs " + name + ", which is not on the blackboard (did you mean " +
                     closestName(name, blackboard.names()) + "?)");
    logFrame.representations[name] = blackboard.entry(name).toJson();
  }
  writer_->write(logFrame);
}

void applyLogFrame(const LogFrame& frame, const std::vector<std::string>& names, Blackboard& blackboard,
                   const std::string& logName)
{
  for(const std::string& name : names)
  {
    const auto it = frame.representations.find(name);
    if(it == frame.representations.end())
      continue;
    if(!blackboard.contains(name))
      throw LogError(logName + ": frame " + std::to_string(frame.frame) + ": unknown representation " + name +
                     " (no module of this configuration declares it)");
    // A NaN from the log would pass through every module as if it were a value.
    if(const std::string path = nonFinitePath(*it); !path.empty())
      throw LogError(logName + ": frame " + std::to_string(frame.frame) + ": " + name + " holds a NaN or infinity at " +
                     path);
    try
    {
      blackboard.entry(name).fromJson(*it);
    }
    catch(const std::exception& e)
    {
      throw LogError(logName + ": frame " + std::to_string(frame.frame) + ": representation " + name +
                     " does not fit its type: " + e.what());
    }
  }
}
} // namespace tessera
