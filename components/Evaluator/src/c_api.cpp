// The C API over btf::eval::Material: no exception crosses it; every failure becomes a status
// and a per-thread message (btfcut_last_error).
#include "btfcut/evaluator_c.h"

#include "btfcut/evaluator.h"

#include <algorithm>
#include <new>
#include <string>
#include <vector>

struct btfcut_material {
  btf::eval::Material material;
};

namespace {

thread_local std::string lastError;

btfcut_status Fail(btfcut_status status, const std::string& message) {
  lastError = message;
  return status;
}

template <typename F>
btfcut_status Guard(F&& body) {
  try {
    lastError.clear();
    body();
    return BTFCUT_OK;
  } catch (const btf::eval::Error& e) {
    return Fail(static_cast<btfcut_status>(e.Code()), e.what());
  } catch (const std::bad_alloc&) {
    return Fail(BTFCUT_ERROR_INTERNAL, "out of memory");
  } catch (const std::exception& e) {
    return Fail(BTFCUT_ERROR_INTERNAL, e.what());
  } catch (...) {
    return Fail(BTFCUT_ERROR_INTERNAL, "unknown error");
  }
}

// Queries per Evaluate call of btfcut_evaluate_arrays: bounds the staging records (2 MiB) while
// keeping each OpenCL launch large.
constexpr std::size_t kArrayChunk = 65536;

bool HasView(const btfcut_query_arrays* q) { return q && q->x && q->y && q->view[0] && q->view[1] && q->view[2]; }

bool HasLight(const btfcut_query_arrays* q) { return q->light[0] && q->light[1] && q->light[2]; }

// Queries [begin, begin + n) of the arrays as CartesianQuery records (light zero when absent).
void FillRecords(const btfcut_query_arrays& q, std::size_t begin, std::size_t n,
                 std::vector<btf::eval::CartesianQuery>& records) {
  records.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = begin + k;
    btf::eval::CartesianQuery& r = records[k];
    r.x = q.x[i];
    r.y = q.y[i];
    for (int c = 0; c < 3; ++c) {
      r.view[c] = q.view[c][i];
      r.light[c] = q.light[c] ? q.light[c][i] : 0.0f;
    }
  }
}

// Runs body(begin, n, records) over the arrays in chunks of kArrayChunk records.
template <typename F>
void ForEachChunk(const btfcut_query_arrays& q, std::size_t count, F&& body) {
  std::vector<btf::eval::CartesianQuery> records;
  for (std::size_t begin = 0; begin < count; begin += kArrayChunk) {
    const std::size_t n = std::min(kArrayChunk, count - begin);
    FillRecords(q, begin, n, records);
    body(begin, n, std::span<const btf::eval::CartesianQuery>(records));
  }
}

}  // namespace

extern "C" {

const char* btfcut_last_error(void) { return lastError.c_str(); }

btfcut_status btfcut_open_material(const char* path, int backend, const char* name, uint32_t index,
                                   btfcut_material** material) {
  if (material) *material = nullptr;
  if (!path || !material) return Fail(BTFCUT_ERROR_INVALID_ARGUMENT, "btfcut_open: null argument");
  if (backend < BTFCUT_BACKEND_AUTO || backend > BTFCUT_BACKEND_CPU) {
    return Fail(BTFCUT_ERROR_INVALID_ARGUMENT, "btfcut_open: unknown backend");
  }
  return Guard([&] {
    btf::eval::Options options;
    options.backend = static_cast<btf::eval::Backend>(backend);
    if (name) options.materialName = name;
    options.materialIndex = index;
    if (name && options.materialName.empty()) {
      throw btf::eval::Error(btf::eval::ErrorCode::kInvalidArgument, "btfcut_open_material: empty name");
    }
    *material = new btfcut_material{btf::eval::Material::Load(path, options)};
  });
}

btfcut_status btfcut_open(const char* path, int backend, btfcut_material** material) {
  return btfcut_open_material(path, backend, nullptr, 0, material);
}

void btfcut_close(btfcut_material* material) { delete material; }

btfcut_status btfcut_get_material_count(const btfcut_material* material, uint32_t* count) {
  if (!material || !count) return Fail(BTFCUT_ERROR_INVALID_ARGUMENT, "btfcut_get_material_count: null argument");
  return Guard([&] { *count = static_cast<uint32_t>(material->material.Info().materials.size()); });
}

btfcut_status btfcut_get_material_name(const btfcut_material* material, uint32_t index, const char** name) {
  if (!material || !name) return Fail(BTFCUT_ERROR_INVALID_ARGUMENT, "btfcut_get_material_name: null argument");
  const auto& names = material->material.Info().materials;
  if (index >= names.size()) return Fail(BTFCUT_ERROR_INVALID_ARGUMENT, "btfcut_get_material_name: index out of range");
  *name = names[index].c_str();
  lastError.clear();
  return BTFCUT_OK;
}

btfcut_status btfcut_get_material_index(const btfcut_material* material, uint32_t* index) {
  if (!material || !index) return Fail(BTFCUT_ERROR_INVALID_ARGUMENT, "btfcut_get_material_index: null argument");
  return Guard([&] { *index = material->material.Info().materialIndex; });
}

btfcut_status btfcut_get_info(const btfcut_material* material, btfcut_info* info) {
  if (!material || !info) return Fail(BTFCUT_ERROR_INVALID_ARGUMENT, "btfcut_get_info: null argument");
  return Guard([&] {
    const auto& i = material->material.Info();
    info->width = i.width;
    info->height = i.height;
    info->channels = material->material.Channels();
    info->hdr = i.hdr ? 1 : 0;
    for (int k = 0; k < 4; ++k) info->counts[k] = i.counts[k];
  });
}

btfcut_status btfcut_evaluate(btfcut_material* material, const btfcut_query* queries, size_t count, int interpolation,
                              int wrap, float* out) {
  if (!material || (count > 0 && (!queries || !out))) {
    return Fail(BTFCUT_ERROR_INVALID_ARGUMENT, "btfcut_evaluate: null argument");
  }
  static_assert(sizeof(btfcut_query) == sizeof(btf::eval::Query));
  return Guard([&] {
    btf::eval::EvalSettings s;
    s.interpolation = static_cast<btf::eval::Interpolation>(interpolation);
    s.wrap = static_cast<btf::eval::Wrap>(wrap);
    const std::size_t channels = material->material.Channels();
    material->material.Evaluate(
        std::span<const btf::eval::Query>(reinterpret_cast<const btf::eval::Query*>(queries), count),
        std::span<float>(out, count * channels), s);
  });
}

btfcut_status btfcut_sample_light(const btfcut_material* material, float x, float y, float view_azimuth,
                                  float view_elevation, float u1, float u2, int wrap, float* direction, float* pdf) {
  if (!material || !direction || !pdf) {
    return Fail(BTFCUT_ERROR_INVALID_ARGUMENT, "btfcut_sample_light: null argument");
  }
  return Guard([&] {
    const auto d =
        material->material.LightDistributionAt(x, y, view_azimuth, view_elevation, static_cast<btf::eval::Wrap>(wrap));
    const btf::eval::LightSample s = d.Sample(u1, u2);
    for (int k = 0; k < 3; ++k) direction[k] = s.direction[k];
    *pdf = s.pdf;
  });
}

btfcut_status btfcut_evaluate_arrays(btfcut_material* material, const btfcut_query_arrays* queries, size_t count,
                                     int interpolation, int wrap, float* out) {
  if (!material || (count > 0 && (!HasView(queries) || !HasLight(queries) || !out))) {
    return Fail(BTFCUT_ERROR_INVALID_ARGUMENT, "btfcut_evaluate_arrays: null argument");
  }
  return Guard([&] {
    btf::eval::EvalSettings s;
    s.interpolation = static_cast<btf::eval::Interpolation>(interpolation);
    s.wrap = static_cast<btf::eval::Wrap>(wrap);
    const std::size_t channels = material->material.Channels();
    ForEachChunk(*queries, count, [&](std::size_t begin, std::size_t n, auto records) {
      material->material.Evaluate(records, std::span<float>(out + begin * channels, n * channels), s);
    });
  });
}

btfcut_status btfcut_sample_light_arrays(const btfcut_material* material, const btfcut_query_arrays* queries,
                                         const float* u1, const float* u2, size_t count, int wrap,
                                         float* const light_out[3], float* pdf) {
  if (!material || (count > 0 && (!HasView(queries) || !u1 || !u2 || !light_out || !light_out[0] || !light_out[1] ||
                                  !light_out[2] || !pdf))) {
    return Fail(BTFCUT_ERROR_INVALID_ARGUMENT, "btfcut_sample_light_arrays: null argument");
  }
  return Guard([&] {
    std::vector<btf::eval::LightSample> samples;
    ForEachChunk(*queries, count, [&](std::size_t begin, std::size_t n, auto records) {
      samples.resize(n);
      material->material.SampleLights(records, std::span(u1 + begin, n), std::span(u2 + begin, n), samples,
                                      static_cast<btf::eval::Wrap>(wrap));
      for (std::size_t k = 0; k < n; ++k) {
        for (int c = 0; c < 3; ++c) light_out[c][begin + k] = samples[k].direction[c];
        pdf[begin + k] = samples[k].pdf;
      }
    });
  });
}

btfcut_status btfcut_light_pdf_arrays(const btfcut_material* material, const btfcut_query_arrays* queries, size_t count,
                                      int wrap, float* pdf) {
  if (!material || (count > 0 && (!HasView(queries) || !HasLight(queries) || !pdf))) {
    return Fail(BTFCUT_ERROR_INVALID_ARGUMENT, "btfcut_light_pdf_arrays: null argument");
  }
  return Guard([&] {
    ForEachChunk(*queries, count, [&](std::size_t begin, std::size_t n, auto records) {
      material->material.LightPdfs(records, std::span(pdf + begin, n), static_cast<btf::eval::Wrap>(wrap));
    });
  });
}

}  // extern "C"
