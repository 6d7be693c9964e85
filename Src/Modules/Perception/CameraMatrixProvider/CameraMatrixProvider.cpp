#include "Modules/Perception/CameraMatrixProvider/CameraMatrixProvider.h"

#include "Tools/Geometry/CameraChain.h"

namespace tessera
{
void CameraMatrixProvider::update()
{
  cameraMatrix->camera = cameraInfo->camera;
  cameraMatrix->pose = cameraPoseInRobot(torsoMatrix->pose, jointAngles->headYaw, jointAngles->headPitch,
                                         *robotDimensions, *cameraCalibration, cameraInfo->camera);
  // Joint angles or a torso matrix that are not numbers (a broken sensor, a corrupt log)
  // give a matrix of NaN, which every projection downstream would take for a pose.
  cameraMatrix->isValid = torsoMatrix->isValid && cameraMatrix->pose.matrix().allFinite();
}

MAKE_MODULE(CameraMatrixProvider)
} // namespace tessera
