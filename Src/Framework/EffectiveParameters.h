// The parameters a configuration gives its modules where they differ from the defaults in the
// modules' headers: what a report records so that it says which parameters made it (the files
// along the search path and any --set changes together).
#pragma once

#include "Framework/Config.h"
#include "Framework/Module.h"

#include <nlohmann/json.hpp>

namespace tessera
{
/**
 * {"Module": {"key": value, ...}} for every module of `config`'s modules.json whose loaded
 * parameters differ from its defaults: only the keys that differ (nested objects key by key,
 * arrays whole). Numbers that agree to a float's precision count as equal, since the defaults
 * are floats and files say decimals. Modules without differences are left out.
 */
nlohmann::json effectiveParameters(const Config& config, const ModuleRegistry& registry = ModuleRegistry::instance());

/** The keys of `values` that differ from `defaults`, as above; an empty object if none. */
nlohmann::json differences(const nlohmann::json& defaults, const nlohmann::json& values);
} // namespace tessera
