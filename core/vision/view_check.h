#pragma once
//! Whether a camera sees the platform's markers at a pose: where to send the robot when it
//! has to be measured (calibration poses).

#include "camera_setup.h"
#include "kinematics/types.h"
#include "projection.h"

namespace rrr::vision {

//! Every corner of every platform marker at platform pose `pose` projects at least
//! `marginPx` inside the image, in front of the camera.
bool platformInView(const CameraSetup& setup, const CameraPose& camera, const Pose& pose, double marginPx);

}  // namespace rrr::vision
