// Embedding of (view, light) direction pairs into the 6D sample space used by kNN and the RBFs.
// Unit vectors come from geometry/ so that conventions match every other tool.
#include "resample/sample_space.h"

namespace btf::resample {

Feature Embed(const SampleSpace& space, const geometry::Spherical& view, const geometry::Spherical& light) {
  const glm::dvec3 v = geometry::SphericalToCartesian(view);
  const glm::dvec3 l = geometry::SphericalToCartesian(light);
  return {space.viewWeight * v.x,  space.viewWeight * v.y,  space.viewWeight * v.z,
          space.lightWeight * l.x, space.lightWeight * l.y, space.lightWeight * l.z};
}

}  // namespace btf::resample
