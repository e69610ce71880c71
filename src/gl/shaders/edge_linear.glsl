// Mode `edge-linear`: the Crouzeix-Raviart interpolant of include/baryviz/vis/shaders/edge_linear.hpp,
// f = sum_i f_i * (1 - 2*lambda_i), f_i the value of the edge opposite corner i.
#include "regions.glsl"

float crouzeix_raviart(vec3 side_values, vec3 coords) {
    return side_values[0] * (1.0 - 2.0 * coords[0]) + side_values[1] * (1.0 - 2.0 * coords[1]) +
           side_values[2] * (1.0 - 2.0 * coords[2]);
}
