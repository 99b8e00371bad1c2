// Back-face culling: a polygon whose front side faces away from the eye cannot be seen (in a
// closed solid a nearer front face always hides it), so it is dropped before any other work.
//
// Front faces are counter-clockwise as seen from the eye (OpenGL's default). The test is the
// sign of the polygon's area on screen, after projection. A world-space test of the normal
// against the camera's view DIRECTION is wrong under perspective: the eye sees a polygon off to
// the side along the ray from the eye to it, not along the view direction (docs/visibility.md
// shows a polygon the direction test wrongly culls; tests/backface_cull_test.cpp pins it).
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/screen_scene.h"

namespace cgw {

// What the `cull` option of every algorithm asks for: "none", or stages joined by '+' in this
// order: back (back faces), frustum (whole objects outside the view frustum, accel/frustum.h),
// and at most one potentially visible set: region-pvs (the camera's cell's precomputed set,
// accel/region_pvs.h) or point-pvs (computed for this viewpoint, accel/point_pvs.h).
struct CullMode {
  bool back = false;
  bool frustum = false;
  bool region_pvs = false;
  bool point_pvs = false;
};

std::string to_string(CullMode mode);
std::optional<CullMode> cull_mode_from_string(std::string_view name);
std::vector<std::string> all_cull_mode_names();  // every valid value, "none" first

// The "cull" key of a visibility choice's options ("zbuffer:cull=back", `--cull back`: the cull
// stage written as an option), taken out and checked (UsageError naming the valid values);
// "none" when there is none.
std::string take_cull_stage(std::map<std::string, std::string>& options);
// `text` checked and written the one way to_string() writes it (UsageError otherwise).
std::string checked_cull_stage(const std::string& text);

// Counter-clockwise on screen as the viewer sees it. Window y points down, which flips the sign
// of the shoelace area: a front face has a negative twice_signed_area.
inline bool is_front_facing(const ScreenPolygon& p) { return p.twice_signed_area < 0; }

// Removes the back-facing polygons from `scene`; returns how many.
std::size_t cull_back_faces(ScreenScene& scene);

}  // namespace cgw
