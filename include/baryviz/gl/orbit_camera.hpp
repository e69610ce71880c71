#pragma once
// The viewer's camera: an orbit around the mesh's bounding-box centre with pan and zoom. Left
// untouched it IS vis::fit_camera (the reference's `--camera auto`), so a viewer screenshot of
// the initial view is comparable with `baryviz render` of the same scene.
//
// Moved, it keeps fit_camera's 45° frustum and looks at the centre (plus the pan) from
// distance r/sin(22.5°)·zoom, rotated by yaw about the world's y axis and then by pitch about
// the camera's x axis. Both backends are handed the same vis::Camera, so the libm sin/cos used
// here decide nothing about the comparison.
#include "baryviz/mesh/mesh.hpp"
#include "baryviz/vis/camera.hpp"

namespace baryviz::gl {

class OrbitCamera {
public:
    void reset() { *this = OrbitCamera(); }
    // A drag of (dx, dy) window pixels: 0.5° per pixel; pitch stays within ±89°.
    void orbit(double dx, double dy);
    // A drag of (dx, dy) window pixels in a window `height` pixels tall: the mesh follows the cursor.
    void pan(double dx, double dy, int height);
    // Wheel steps: the distance is multiplied by 0.9 per step towards the mesh.
    void zoom(double steps);
    bool at_rest() const;

    vis::Camera camera(const Mesh& mesh, int width, int height) const;

private:
    double yaw_ = 0.0, pitch_ = 0.0;  // radians
    double zoom_ = 1.0;               // distance factor
    double pan_x_ = 0.0, pan_y_ = 0.0;  // in units of the bounding radius, along the view's x and y
};

}  // namespace baryviz::gl
