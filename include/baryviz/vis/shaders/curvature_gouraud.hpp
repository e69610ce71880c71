#pragma once
// Mode `curvature-gouraud` — Gouraud Gaussian curvature (thesis §3.5): the curvature per vertex
// (`--data gaussian|mean|k1|k2`), "instead of returning the constant color using a max-diagram
// approach, we just return the interpolation of the values obtained for each triangle".
//
// It is the interpolation of §1.4 applied to the curvature, so it runs the `interpolate`
// shaders (interpolate.hpp): by default the VALUE is interpolated and the map applied per
// fragment; `--interpolate colour` is the thesis's own route (colours per vertex from listing 5,
// then interpolated). The comparison with curvature-constant (§3.4) is the thesis's §3.5.1.
#include "baryviz/vis/shaders/interpolate.hpp"

namespace baryviz::vis {

using CurvatureGouraudVertexShader = InterpolateVertexShader;
using CurvatureGouraudFragmentShader = InterpolateFragmentShader;

}  // namespace baryviz::vis
