#include "Modules/Modeling/BackgroundMatcher/BackgroundModelFile.h"

#include "Framework/Config.h"
#include "Framework/FileAccess.h"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <unistd.h>

namespace tessera
{
namespace
{
struct BadModel : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

const nlohmann::json& member(const nlohmann::json& object, const char* key, const std::string& where)
{
  if(!object.is_object() || !object.contains(key))
    throw BadModel((where.empty() ? "" : where + ": ") + "missing \"" + key + "\"");
  return object.at(key);
}

void checkHistogram(const nlohmann::json& histogram, const std::string& where)
{
  const nlohmann::json& bins = member(histogram, "bins", where);
  if(!bins.is_array() || bins.size() != ColourHistogram::numberOfBins)
    throw BadModel(where + ".bins: expected an array of " + std::to_string(ColourHistogram::numberOfBins) + " numbers");
  for(std::size_t i = 0; i < bins.size(); ++i)
    if(!bins[i].is_number() || !std::isfinite(bins[i].get<double>()) || bins[i].get<double>() < 0.0)
      throw BadModel(where + ".bins[" + std::to_string(i) + "]: expected a finite number >= 0");
  const nlohmann::json& pixels = member(histogram, "pixelCount", where);
  if(!pixels.is_number() || !(pixels.get<double>() >= 0.0))
    throw BadModel(where + ".pixelCount: expected a number >= 0");
}

void checkModel(const nlohmann::json& j)
{
  const nlohmann::json& rowsValue = member(j, "rows", "");
  const nlohmann::json& columnsValue = member(j, "columns", "");
  if(!rowsValue.is_number_integer() || !columnsValue.is_number_integer())
    throw BadModel("rows and columns: expected integers");
  const int rows = rowsValue.get<int>();
  const int columns = columnsValue.get<int>();
  if(rows <= 0 || columns <= 0)
    throw BadModel("rows and columns must be positive, are " + std::to_string(rows) + " and " +
                   std::to_string(columns));
  member(j, "tile0Centre", "");
  const nlohmann::json& tiles = member(j, "tiles", "");
  if(!tiles.is_array() || tiles.size() != static_cast<std::size_t>(rows) * static_cast<std::size_t>(columns))
    throw BadModel("tiles: expected an array of rows * columns = " + std::to_string(rows * columns) + " tiles");
  for(std::size_t i = 0; i < tiles.size(); ++i)
  {
    const std::string where = "tiles[" + std::to_string(i) + "]";
    checkHistogram(member(tiles[i], "histogram", where), where + ".histogram");
    if(!member(tiles[i], "timesSeen", where).is_number_integer() || tiles[i]["timesSeen"].get<int>() < 0)
      throw BadModel(where + ".timesSeen: expected an integer >= 0");
    if(!member(tiles[i], "lastSeen", where).is_number())
      throw BadModel(where + ".lastSeen: expected a number");
    if(!member(tiles[i], "learned", where).is_boolean())
      throw BadModel(where + ".learned: expected true or false");
  }
  // Format 1 knew no depths: its wall stood where it was set up.
  if(member(j, "formatVersion", "").get<int>() < 2)
    return;
  const nlohmann::json& scales = member(j, "depthScales", "");
  if(!scales.is_array() || scales.empty())
    throw BadModel("depthScales: expected an array of at least one number");
  for(std::size_t k = 0; k < scales.size(); ++k)
    if(!scales[k].is_number() || !(scales[k].get<double>() >= 1.0))
      throw BadModel("depthScales[" + std::to_string(k) + "]: expected a number >= 1");
  const nlohmann::json& depths = member(j, "columnDepth", "");
  if(!depths.is_array() || depths.size() != static_cast<std::size_t>(columns))
    throw BadModel("columnDepth: expected an array of columns = " + std::to_string(columns) + " depths");
  for(std::size_t c = 0; c < depths.size(); ++c)
    if(!depths[c].is_number_integer() || depths[c].get<int>() < 0 || depths[c].get<std::size_t>() >= scales.size())
      throw BadModel("columnDepth[" + std::to_string(c) + "]: expected an index into depthScales");
  const nlohmann::json& depthTiles = member(j, "depthTiles", "");
  const std::size_t expected = scales.size() > 1 ? scales.size() * tiles.size() : 0;
  if(!depthTiles.is_array() || depthTiles.size() != expected)
    throw BadModel("depthTiles: expected an array of " + std::to_string(expected) + " tiles (depths * rows * columns)");
  for(std::size_t i = 0; i < depthTiles.size(); ++i)
  {
    const std::string where = "depthTiles[" + std::to_string(i) + "]";
    checkHistogram(member(depthTiles[i], "histogram", where), where + ".histogram");
    if(!member(depthTiles[i], "timesSeen", where).is_number_integer() || depthTiles[i]["timesSeen"].get<int>() < 0)
      throw BadModel(where + ".timesSeen: expected an integer >= 0");
    for(const char* key : {"error", "weight"})
      if(!member(depthTiles[i], key, where).is_number() || !(depthTiles[i][key].get<double>() >= 0.0))
        throw BadModel(where + "." + key + ": expected a number >= 0");
    member(depthTiles[i], "taughtFrom", where);
  }
}

/** The first number of a histogram that is not finite, as "<where>.histogram...", or "". */
std::string nonFinite(const ColourHistogram& histogram, const std::string& where)
{
  for(std::size_t b = 0; b < histogram.bins.size(); ++b)
    if(!std::isfinite(histogram.bins[b]))
      return where + ".histogram.bins[" + std::to_string(b) + "]";
  return std::isfinite(histogram.pixelCount) ? "" : where + ".histogram.pixelCount";
}

/** The first number of the model that is not finite, as "tiles[i].histogram...", or "". */
std::string nonFinite(const BackgroundModel& model)
{
  for(std::size_t i = 0; i < model.tiles.size(); ++i)
  {
    const LearnedTile& t = model.tiles[i];
    const std::string where = "tiles[" + std::to_string(i) + "]";
    if(const std::string bad = nonFinite(t.histogram, where); !bad.empty())
      return bad;
    if(!std::isfinite(t.lastSeen))
      return where + ".lastSeen";
  }
  for(std::size_t i = 0; i < model.depthTiles.size(); ++i)
  {
    const DepthTile& t = model.depthTiles[i];
    const std::string where = "depthTiles[" + std::to_string(i) + "]";
    if(const std::string bad = nonFinite(t.histogram, where); !bad.empty())
      return bad;
    if(!t.taughtFrom.allFinite() || !std::isfinite(t.error) || !std::isfinite(t.weight))
      return where;
  }
  return model.tile0Centre.allFinite() ? "" : "tile0Centre";
}

void writeAll(int fd, const std::string& text, const std::string& file)
{
  std::size_t written = 0;
  while(written < text.size())
  {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if(n < 0 && errno == EINTR)
      continue;
    if(n <= 0)
      throw std::runtime_error(file + ": cannot be written (" + std::strerror(errno) + ")");
    written += static_cast<std::size_t>(n);
  }
}
} // namespace

BackgroundModelFile BackgroundModelFile::load(const std::filesystem::path& file)
{
  BackgroundModelFile result;
  if(!std::filesystem::exists(file))
  {
    result.message = file.string() + ": no background model yet";
    return result;
  }
  result.readOnly = isReadOnly(file);
  nlohmann::json j;
  try
  {
    j = readJsonFile(file);
  }
  catch(const std::exception& e)
  {
    result.status = Status::corrupt;
    result.message = std::string(e.what()) + " (a corrupt background model: left as it is and not overwritten; move it "
                                             "away to let the robot learn a new one)";
    return result;
  }
  try
  {
    const nlohmann::json& version = member(j, "formatVersion", "");
    if(!version.is_number_integer() || version.get<int>() < 1 ||
       version.get<int>() > BackgroundModel::currentFormatVersion)
    {
      result.status = Status::incompatible;
      result.message = file.string() + ": background model format version " + version.dump() + ", this code reads " +
                       std::to_string(BackgroundModel::currentFormatVersion) +
                       " (left as it is and not overwritten; move it away to let the robot learn a new one)";
      return result;
    }
    checkModel(j);
    result.model = j.get<BackgroundModel>();
    if(result.model.columnDepth.empty())
      result.model.columnDepth.assign(static_cast<std::size_t>(result.model.columns), 0);
    result.model.formatVersion = BackgroundModel::currentFormatVersion;
    result.status = Status::loaded;
    result.message = file.string() + ": background model loaded (" + std::to_string(result.model.learnedCount()) +
                     " of " + std::to_string(result.model.size()) + " tiles learned)";
    if(result.readOnly)
      result.message = file.string() + ": read-only, so what is learned will not be saved there (make it writable "
                                       "to let the robot keep it)";
  }
  catch(const std::exception& e)
  {
    result.status = Status::corrupt;
    result.message = file.string() + ": not a background model: " + e.what() +
                     " (left as it is and not overwritten; move it away to let the robot learn a new one)";
  }
  return result;
}

BackgroundModel emptyBackgroundModel(const BackgroundWall& wall)
{
  BackgroundModel model;
  model.rows = wall.rows;
  model.columns = wall.columns;
  model.tile0Centre = wall.tiles.empty() ? Eigen::Vector3f::Zero() : wall.tiles.front().centre;
  model.tiles.resize(wall.tiles.size());
  model.depthScales = wall.depthScales;
  model.columnDepth.assign(static_cast<std::size_t>(wall.columns), 0);
  if(wall.depths() > 1)
    model.depthTiles.resize(static_cast<std::size_t>(wall.depths()) * wall.tiles.size());
  return model;
}

bool fitsWall(const BackgroundModel& model, const BackgroundWall& wall)
{
  return model.rows == wall.rows && model.columns == wall.columns && model.size() == wall.size() &&
         !wall.tiles.empty() && (model.tile0Centre - wall.tiles.front().centre).norm() < 0.01f &&
         model.depthScales == wall.depthScales &&
         (model.columnDepth.empty() || model.columnDepth.size() == static_cast<std::size_t>(wall.columns)) &&
         model.depthTiles.size() ==
             (wall.depths() > 1 ? static_cast<std::size_t>(wall.depths()) * wall.tiles.size() : 0);
}

void saveBackgroundModel(const BackgroundModel& model, const std::filesystem::path& link, const void* writer)
{
  // Through a symbolic link to the file it names, so that the link stays a link.
  const std::filesystem::path file = std::filesystem::is_symlink(link) ? std::filesystem::weakly_canonical(link) : link;
  if(isReadOnly(file))
    throw std::runtime_error(file.string() + ": read-only, not overwritten");
  if(const std::string where = nonFinite(model); !where.empty())
    throw std::runtime_error(file.string() + ": not saved, the model's " + where +
                             " is not a finite number (the old file is kept)");
  if(file.has_parent_path())
    std::filesystem::create_directories(file.parent_path());
  const std::string text = nlohmann::json(model).dump(1) + "\n";
  const std::filesystem::path temporary = file.string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                                          std::to_string(reinterpret_cast<std::uintptr_t>(writer));
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if(fd < 0)
    throw std::runtime_error(temporary.string() + ": cannot be created (" + std::strerror(errno) + ")");
  try
  {
    writeAll(fd, text, temporary.string());
    // On disk before the rename, so that a power cut leaves the old model or the new one.
    if(::fsync(fd) != 0)
      throw std::runtime_error(temporary.string() + ": cannot be flushed (" + std::strerror(errno) + ")");
  }
  catch(...)
  {
    ::close(fd);
    std::filesystem::remove(temporary);
    throw;
  }
  ::close(fd);
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
  if(error)
  {
    std::filesystem::remove(temporary);
    throw std::runtime_error(file.string() + ": cannot be replaced (" + error.message() + ")");
  }
}
} // namespace tessera
