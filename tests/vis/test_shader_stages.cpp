// Every mode's stages, as its draw() call combines them, satisfy the stage concepts of
// pipeline/shader.hpp (tests/pipeline/test_stage_concepts.cpp checks what they reject).
#include "baryviz/pipeline/shader.hpp"
#include "baryviz/vis/shaders/curvature_constant.hpp"
#include "baryviz/vis/shaders/curvature_gouraud.hpp"
#include "baryviz/vis/shaders/debug.hpp"
#include "baryviz/vis/shaders/edge_linear.hpp"
#include "baryviz/vis/shaders/edge_regions.hpp"
#include "baryviz/vis/shaders/face_flat.hpp"
#include "baryviz/vis/shaders/flat.hpp"
#include "baryviz/vis/shaders/gouraud.hpp"
#include "baryviz/vis/shaders/interpolate.hpp"
#include "baryviz/vis/shaders/max_diagram.hpp"
#include "baryviz/vis/shaders/phong.hpp"
#include "baryviz/vis/shaders/vertex_flat.hpp"

namespace {

using namespace baryviz;
using namespace baryviz::vis;

template <class VS, class FS>
constexpr bool stages_fit = VertexStage<VS> && FragmentStage<FS, typename VS::Output>;
template <class VS, class GS, class FS>
constexpr bool stages_with_geometry_fit =
    VertexStage<VS> && GeometryStage<GS, typename VS::Output> && FragmentStage<FS, typename GS::Output>;

static_assert(stages_fit<PositionVertexShader, BarycentricFragmentShader>);
static_assert(stages_fit<PositionVertexShader, PrimitiveIdFragmentShader>);
static_assert(stages_fit<PositionVertexShader, DepthFragmentShader>);
static_assert(stages_fit<InterpolateVertexShader, InterpolateFragmentShader>);
static_assert(stages_fit<CurvatureGouraudVertexShader, CurvatureGouraudFragmentShader>);
static_assert(stages_fit<GouraudVertexShader, GouraudFragmentShader>);
static_assert(stages_fit<PhongVertexShader, PhongFragmentShader>);
static_assert(stages_with_geometry_fit<FlatVertexShader, FlatGeometryShader, FlatFragmentShader>);
static_assert(stages_with_geometry_fit<RegionVertexShader, WedgeGeometryShader, MaxDiagramFragmentShader>);
static_assert(stages_with_geometry_fit<RegionVertexShader, WedgeGeometryShader, EdgeRegionsFragmentShader>);
static_assert(stages_with_geometry_fit<RegionVertexShader, WedgeGeometryShader, EdgeLinearFragmentShader>);
static_assert(stages_with_geometry_fit<RegionVertexShader, WedgeGeometryShader, FaceFlatFragmentShader>);
static_assert(stages_with_geometry_fit<VertexFlatVertexShader, WedgeGeometryShader, VertexFlatFragmentShader>);
static_assert(stages_with_geometry_fit<CurvatureVertexShader, WedgeGeometryShader, CurvatureConstantFragmentShader>);

}  // namespace
