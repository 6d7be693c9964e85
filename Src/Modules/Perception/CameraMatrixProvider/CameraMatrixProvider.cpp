#include "Modules/Perception/CameraMatrixProvider/CameraMatrixProvider.h"

#include "Tools/Geometry/CameraChain.h"

namespace tessera
{
void CameraMatrixProvider::update()
{
  cameraMatrix->camera = cameraInfo->camera;
  cameraMatrix->pose = cameraPoseInRobot(torsoMatrix->pose, jointAngles->headYaw, jointAngles->headPitch,
                                         *robotDimensions, *cameraCalibration, cameraInfo->camera);
  cameraMatrix->isValid = torsoMatrix->isValid;
}

MAKE_MODULE(CameraMatrixProvider)
} // namespace tessera
