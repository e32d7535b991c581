// Specular lobes. GGX with the height-correlated Smith G2 = 1/(1+Lambda(l)+Lambda(v)), which does not
// double-count masking like G1*G1 does; Fresnel by Schlick's approximation.
#include "synth/specular.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

namespace btf::synth {

ShadingFrame MakeFrame(const glm::dvec3& normal, double rotation) {
  const glm::dvec3 t0(std::cos(rotation), std::sin(rotation), 0.0);
  glm::dvec3 t = t0 - normal * glm::dot(normal, t0);
  // A normal lying in the surface plane along t0 cannot happen for a height field (n.z > 0), but
  // stay defined: fall back to the perpendicular surface direction.
  if (glm::dot(t, t) < 1e-20) t = glm::dvec3(-std::sin(rotation), std::cos(rotation), 0.0);
  t = glm::normalize(t);
  return {t, glm::cross(normal, t), normal};
}

double GgxDistribution(const glm::dvec3& h, double ax, double ay) {
  const double e = (h.x * h.x) / (ax * ax) + (h.y * h.y) / (ay * ay) + h.z * h.z;
  return 1.0 / (std::numbers::pi * ax * ay * e * e);
}

double GgxLambda(const glm::dvec3& w, double ax, double ay) {
  const double z2 = w.z * w.z;
  if (z2 <= 0.0) return 1e30;
  const double t2 = (ax * ax * w.x * w.x + ay * ay * w.y * w.y) / z2;
  return 0.5 * (std::sqrt(1.0 + t2) - 1.0);
}

void AddSpecular(const SpecularLobe& lobe, const ShadingFrame& f, const glm::dvec3& light, const glm::dvec3& view,
                 double scale, std::span<float> out) {
  const glm::dvec3 l(glm::dot(light, f.tangent), glm::dot(light, f.bitangent), glm::dot(light, f.normal));
  const glm::dvec3 v(glm::dot(view, f.tangent), glm::dot(view, f.bitangent), glm::dot(view, f.normal));
  if (l.z <= 0.0 || v.z <= 0.0) return;
  if (lobe.model == LobeModel::kLafortune) {
    const double dot = lobe.cx * l.x * v.x + lobe.cy * l.y * v.y + lobe.cz * l.z * v.z;
    if (dot <= 0.0) return;
    const double k = scale * std::pow(dot, lobe.exponent) * l.z;
    for (std::size_t c = 0; c < out.size(); ++c) out[c] += static_cast<float>(k * static_cast<double>(lobe.color[c]));
    return;
  }
  const glm::dvec3 h = glm::normalize(l + v);
  const double d = GgxDistribution(h, lobe.alphaX, lobe.alphaY);
  const double g = 1.0 / (1.0 + GgxLambda(l, lobe.alphaX, lobe.alphaY) + GgxLambda(v, lobe.alphaX, lobe.alphaY));
  // BRDF * cos(l) = D G F / (4 cos(l) cos(v)) * cos(l).
  const double k = scale * d * g / (4.0 * v.z);
  const double schlick = std::pow(1.0 - std::max(0.0, glm::dot(v, h)), 5.0);
  for (std::size_t c = 0; c < out.size(); ++c) {
    const double f0 = lobe.color[c];
    const double fresnel = lobe.fresnel ? f0 + (1.0 - f0) * schlick : f0;
    out[c] += static_cast<float>(k * fresnel);
  }
}

}  // namespace btf::synth
