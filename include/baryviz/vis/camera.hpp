#pragma once
// Cameras for rendering a mesh: the automatic fit, and window coordinates.
//
// `fit_camera` frames the mesh's bounding sphere (centre: the bounding box's centre; radius:
// the largest distance of a vertex from it) in a 45° perspective view looking down −Z: the
// vertical field of view is 45° when the image is at least as wide as it is tall, otherwise the
// horizontal one is. The eye sits at distance r / sin(22.5°) from the centre, so the sphere
// touches the frustum. tan and sin of 22.5° are the closed forms √2 − 1 and √(2 − √2)/2, so no
// libm transcendental (whose last bit may differ between platforms) decides a pixel.
//
// `window_camera` treats vertex x, y as window coordinates in pixels (origin bottom-left, as in
// OpenGL) and z as window depth in [0, 1]: exact for coordinates on the sub-pixel grid when the
// image sides are powers of two.
#include "baryviz/mesh/mesh.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace baryviz::vis {

struct Camera {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::mat4 view_projection{1.0f};  // projection · view, computed in double, rounded once
    glm::vec3 eye{0.0f};              // world-space eye position (for lighting)
    bool orthographic_window = false; // true for window_camera
};

// The pieces of fit_camera, for cameras that move (the OpenGL viewer's orbit camera).
struct BoundingSphere {
    glm::dvec3 centre{0.0};  // the bounding box's centre
    double radius = 1.0;     // largest distance of a vertex from it (1 for an empty mesh)
};

Camera fit_camera(const Mesh& mesh, int width, int height);
// The same from the mesh's bounding sphere computed beforehand (MeshGeometry::bounds).
Camera fit_camera(const BoundingSphere& sphere, int width, int height);
BoundingSphere bounding_sphere(const Mesh& mesh);
// Distance from the centre at which a sphere of `radius` touches the 45° frustum.
double fit_distance(double radius);
// OpenGL's perspective projection with a 45° field of view on the image's shorter side.
glm::dmat4 perspective_45(double aspect, double near, double far);
Camera window_camera(int width, int height);

}  // namespace baryviz::vis
