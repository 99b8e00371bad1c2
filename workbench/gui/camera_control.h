// Moving the scene's camera with the mouse: orbit around the target, pan the target in the view
// plane, dolly towards it. Pure functions on cgw::Camera, so the window and the tests share them.
#pragma once

#include "scene/scene.h"

namespace cgw::gui {

// Turns the eye around the target: `yaw` about the camera's up axis, `pitch` about its right axis
// (radians). The distance to the target is kept; the pitch stops short of the poles so that the
// view direction never becomes parallel to `up`.
Camera orbit(const Camera& camera, double yaw, double pitch);
// Moves eye and target together by (dx, dy) times the view's height at the target.
Camera pan(const Camera& camera, double dx, double dy);
// Moves the eye towards the target by `factor` of the distance (0.1: 10% closer; negative: away).
// Orthographic views shrink their height instead, which is what dolly looks like there.
Camera dolly(const Camera& camera, double factor);

bool same_camera(const Camera& a, const Camera& b);

}  // namespace cgw::gui
