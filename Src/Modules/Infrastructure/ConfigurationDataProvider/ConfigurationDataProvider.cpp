#include "Modules/Infrastructure/ConfigurationDataProvider/ConfigurationDataProvider.h"

namespace tessera
{
namespace
{
template <typename T> void loadRepresentation(const Config& config, T& value)
{
  config.loadInto(lowerCamel(representationName<T>()), value);
}
} // namespace

void ConfigurationDataProvider::initialize()
{
  loadRepresentation(config(), *fieldDimensions);
  loadRepresentation(config(), *robotDimensions);
  loadRepresentation(config(), *cameraCalibration);
  loadRepresentation(config(), *cameraIntrinsics);
}

MAKE_MODULE(ConfigurationDataProvider)
} // namespace tessera
