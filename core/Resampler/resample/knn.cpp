// FLANN behind a small function: the library's float matrices stay here. The tree is exact, so the
// result does not depend on FLANN's randomisation and CPU and OpenCL interpolators share it.
#include "resample/knn.h"

#include "btfcut/errors.h"
#include "btfcut/log.h"

#include <flann/flann.hpp>

#include <algorithm>
#include <limits>

namespace btf::resample {

Neighbours FindNeighbours(std::span<const Feature> references, std::span<const Feature> queries, std::size_t k,
                          unsigned threads) {
  if (references.empty()) throw Error("kNN: there are no measured samples");
  if (k == 0) throw Error("kNN: k must be at least 1");
  if (references.size() > std::numeric_limits<std::uint32_t>::max()) throw Error("kNN: too many samples");
  Neighbours result;
  result.k = std::min(k, references.size());
  if (result.k < k && log::FirstTime("resample.knn.k-reduced"))
    log::Warn("kNN: k = {} is more than the {} measured samples; using k = {}", k, references.size(), result.k);
  result.indices.resize(queries.size() * result.k);
  if (queries.empty()) return result;

  std::vector<float> data(references.size() * kFeatureDim);
  for (std::size_t i = 0; i < references.size(); ++i)
    std::copy(references[i].begin(), references[i].end(), data.begin() + i * kFeatureDim);
  std::vector<float> query(queries.size() * kFeatureDim);
  for (std::size_t i = 0; i < queries.size(); ++i)
    std::copy(queries[i].begin(), queries[i].end(), query.begin() + i * kFeatureDim);

  flann::Matrix<float> dataset(data.data(), references.size(), kFeatureDim);
  flann::Index<flann::L2<float>> index(dataset, flann::KDTreeSingleIndexParams(12));
  index.buildIndex();
  std::vector<std::size_t> found(queries.size() * result.k);
  std::vector<float> distances(queries.size() * result.k);
  flann::Matrix<float> queryMatrix(query.data(), queries.size(), kFeatureDim);
  flann::Matrix<std::size_t> indexMatrix(found.data(), queries.size(), result.k);
  flann::Matrix<float> distanceMatrix(distances.data(), queries.size(), result.k);
  flann::SearchParams params(flann::FLANN_CHECKS_UNLIMITED, 0.0f, true);
  params.cores = 1;  // FLANN parallelises with OpenMP only; the search is milliseconds anyway
  (void)threads;
  index.knnSearch(queryMatrix, indexMatrix, distanceMatrix, result.k, params);
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (found[i] >= references.size()) throw InternalError("kNN: FLANN returned an invalid index");
    result.indices[i] = static_cast<std::uint32_t>(found[i]);
  }
  return result;
}

}  // namespace btf::resample
