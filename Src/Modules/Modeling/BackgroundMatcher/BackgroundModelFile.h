// Keeping the background model (the knowledge base) on disk, one file a location
// (Config/Locations/<location>/backgroundModel.json): written atomically, read strictly.
// A file that cannot be read as a model of the current format is reported with its path
// and must not be overwritten: it may be the only copy of a model someone wants back. Nor
// is a read-only file (no write permission for anyone: someone froze that model), and a
// symbolic link stays one: a save replaces the file it points to.
#pragma once

#include "Representations/Configuration/BackgroundWall.h"
#include "Representations/Modeling/BackgroundModel.h"

#include <filesystem>
#include <string>

namespace tessera
{
struct BackgroundModelFile
{
  enum class Status
  {
    missing,      // no file: start empty, saving may create it
    loaded,       // `model` holds the file's model
    corrupt,      // not JSON, or not a model: `message` says where
    incompatible, // another format version, or learned on another wall
  };

  Status status = Status::missing;
  bool readOnly = false; // the file exists without write permission: it may be loaded, never replaced
  std::string message;   // names the file, and for a bad or read-only file what is wrong with it
  BackgroundModel model;

  /** Whether the file may be replaced by a save: only if it is missing or a good, writable model. */
  bool mayOverwrite() const { return !readOnly && (status == Status::missing || status == Status::loaded); }

  /** Reads a model file strictly (every key present, histograms of 14 finite bins, sizes matching). */
  static BackgroundModelFile load(const std::filesystem::path& file);
};

/** An empty model (nothing learned) of the wall's shape. */
BackgroundModel emptyBackgroundModel(const BackgroundWall& wall);

/** Whether a model was learned on this wall (rows, columns, centre of tile 0 within 1 cm, the same depths). */
bool fitsWall(const BackgroundModel& model, const BackgroundWall& wall);

/**
 * Writes the model to `file` atomically: into a temporary file beside it (its name unique
 * to `writer`, so that robots sharing a process do not collide), flushed to disk, then
 * renamed over `file` (over the file it links to, if it is a symbolic link). Creates
 * missing folders. Throws std::runtime_error naming the file, and writes nothing, if the
 * file is read-only, the model holds a number that is not finite (JSON would say null,
 * which no load accepts) or a write fails.
 */
void saveBackgroundModel(const BackgroundModel& model, const std::filesystem::path& file, const void* writer = nullptr);
} // namespace tessera
