// Specular lobes of the model: anisotropic GGX microfacets (Smith masking, Schlick Fresnel) and
// Lafortune lobes, evaluated in a tangent frame around the shading normal.
#pragma once

#include "synth/material.h"

#include <glm/vec3.hpp>

#include <span>

namespace btf::synth {

// Orthonormal frame: tangent (the lobe's x, alphaX), bitangent, normal.
struct ShadingFrame {
  glm::dvec3 tangent, bitangent, normal;
};
// Tangent = the surface direction at azimuth `rotation`, projected onto the plane of `normal`.
ShadingFrame MakeFrame(const glm::dvec3& normal, double rotation);

// GGX normal distribution D(h) for a half vector in frame coordinates (z = normal).
double GgxDistribution(const glm::dvec3& h, double alphaX, double alphaY);
// Smith's Lambda for a direction in frame coordinates; G1 = 1 / (1 + Lambda).
double GgxLambda(const glm::dvec3& w, double alphaX, double alphaY);

// Adds scale * BRDF(light, view) * cos(light, normal) per channel to `out` (world directions,
// unit length, pointing away from the surface). Nothing is added below either horizon.
void AddSpecular(const SpecularLobe& lobe, const ShadingFrame& frame, const glm::dvec3& light, const glm::dvec3& view,
                 double scale, std::span<float> out);

}  // namespace btf::synth
