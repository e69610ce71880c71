// Angle defect (thesis §1.7, §3.3; Meyer et al. 2003, §5, eq. for K_G with A_Mixed).
#include "baryviz/geometry/gaussian_curvature.hpp"

#include "baryviz/geometry/vertex_areas.hpp"

#include <numbers>

namespace baryviz {

std::vector<double> compute_angle_defect(const Mesh& mesh, const MeshTopology& topology, const FaceGeometry& faces,
                                         int threads) {
    const std::vector<double> angle_sum = gather_corner_values(mesh, topology, faces.corner_angle, threads);
    std::vector<double> defect(angle_sum.size(), 0.0);
    constexpr double pi = std::numbers::pi;
    for (std::size_t v = 0; v < defect.size(); ++v) {
        if (topology.vertex_is_isolated[v]) continue;
        defect[v] = (topology.vertex_is_boundary[v] ? pi : 2.0 * pi) - angle_sum[v];
    }
    return defect;
}

}  // namespace baryviz
