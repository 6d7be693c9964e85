// Keeping the background model (the knowledge base) on disk, one file a location
// (Config/Locations/<location>/backgroundModel.json): written atomically, read strictly.
// A file that cannot be read as a model of the current format is reported with its path
// and must not be overwritten: it may be the only copy of a model someone wants back.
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
  std::string message; // names the file, and for a bad file what is wrong with it
  BackgroundModel model;

  /** Whether the file may be replaced by a save: only if it is missing or was a good model. */
  bool mayOverwrite() const { return status == Status::missing || status == Status::loaded; }

  /** Reads a model file strictly (every key present, histograms of 14 finite bins, sizes matching). */
  static BackgroundModelFile load(const std::filesystem::path& file);
};

/** An empty model (nothing learned) of the wall's shape. */
BackgroundModel emptyBackgroundModel(const BackgroundWall& wall);

/** Whether a model was learned on this wall (rows, columns, centre of tile 0 within 1 cm). */
bool fitsWall(const BackgroundModel& model, const BackgroundWall& wall);

/**
 * Writes the model to `file` atomically: into a temporary file beside it (its name unique
 * to `writer`, so that robots sharing a process do not collide), flushed to disk, then
 * renamed over `file`. Creates missing folders. Throws std::runtime_error naming the file.
 */
void saveBackgroundModel(const BackgroundModel& model, const std::filesystem::path& file, const void* writer = nullptr);
} // namespace tessera
