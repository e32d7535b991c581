/* The Evaluator's C API: an opaque material handle, status codes and a per-thread message.
   Safe for untrusted codeBTF files: every failure returns a status, never crashes. */
#ifndef BTFCUT_EVALUATOR_C_H
#define BTFCUT_EVALUATOR_C_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#define BTFCUT_C_API __declspec(dllexport)
#else
#define BTFCUT_C_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

typedef struct btfcut_material btfcut_material;

typedef enum btfcut_status {
  BTFCUT_OK = 0,
  BTFCUT_ERROR_INVALID_ARGUMENT = 1,
  BTFCUT_ERROR_IO = 2,
  BTFCUT_ERROR_DATA = 3,
  BTFCUT_ERROR_OPENCL = 4,
  BTFCUT_ERROR_INTERNAL = 5
} btfcut_status;

typedef enum btfcut_interpolation {
  BTFCUT_NEAREST = 0,
  BTFCUT_ANGULAR_4D = 1,
  BTFCUT_FULL_6D = 2
} btfcut_interpolation;

typedef enum btfcut_wrap { BTFCUT_TILE = 0, BTFCUT_CLAMP = 1 } btfcut_wrap;

typedef enum btfcut_backend {
  BTFCUT_BACKEND_AUTO = 0,
  BTFCUT_BACKEND_OPENCL = 1,
  BTFCUT_BACKEND_CPU = 2
} btfcut_backend;

/* Same order and conventions as btf::eval::Query (docs/evaluator.md). */
typedef struct btfcut_query {
  float x, y;
  float view_azimuth, view_elevation;
  float light_azimuth, light_elevation;
} btfcut_query;

typedef struct btfcut_info {
  uint32_t width, height, channels;
  int hdr;
  uint32_t counts[4];
} btfcut_info;

/* The message of the last failure on this thread ("" if none); valid until the next call. */
BTFCUT_C_API const char* btfcut_last_error(void);

/* backend: btfcut_backend. On failure *material is NULL. */
BTFCUT_C_API btfcut_status btfcut_open(const char* path, int backend, btfcut_material** material);
/* A material of a set (codeBTF version 3): by name when `name` is not NULL, else by 0-based
   `index`. btfcut_open opens the first. A material the file does not hold is
   BTFCUT_ERROR_INVALID_ARGUMENT. */
BTFCUT_C_API btfcut_status btfcut_open_material(const char* path, int backend, const char* name, uint32_t index,
                                                btfcut_material** material);
BTFCUT_C_API void btfcut_close(btfcut_material* material);
/* The materials of the material's file: their count, and the name of one (valid while the
   handle is open). btfcut_get_material_index: which of them the handle evaluates. */
BTFCUT_C_API btfcut_status btfcut_get_material_count(const btfcut_material* material, uint32_t* count);
BTFCUT_C_API btfcut_status btfcut_get_material_name(const btfcut_material* material, uint32_t index, const char** name);
BTFCUT_C_API btfcut_status btfcut_get_material_index(const btfcut_material* material, uint32_t* index);
BTFCUT_C_API btfcut_status btfcut_get_info(const btfcut_material* material, btfcut_info* info);

/* out: count x channels floats. interpolation: btfcut_interpolation; wrap: btfcut_wrap. */
BTFCUT_C_API btfcut_status btfcut_evaluate(btfcut_material* material, const btfcut_query* queries, size_t count,
                                           int interpolation, int wrap, float* out);

/* Draws a light direction in proportion to the BTF's luminance at (x, y, view); u1, u2 in [0, 1).
   direction: 3 floats (unit, surface frame); pdf with respect to solid angle. */
BTFCUT_C_API btfcut_status btfcut_sample_light(const btfcut_material* material, float x, float y, float view_azimuth,
                                               float view_elevation, float u1, float u2, int wrap, float* direction,
                                               float* pdf);

/* Structure of arrays, for renderers and bindings that hold their lanes that way (the Python
   package, the Mitsuba 3 plugin): element i of every array is query i. x, y: texture coordinates
   as in btfcut_query; view, light: directions in the surface frame (z = normal), any non-zero
   length, as btf::eval::CartesianQuery. Functions that do not need the light ignore it (NULL). */
typedef struct btfcut_query_arrays {
  const float* x;
  const float* y;
  const float* view[3];
  const float* light[3];
} btfcut_query_arrays;

/* out: count x channels floats (query-major), the values btf::eval::Material::Evaluate gives for
   the same CartesianQuery records, bit for bit. */
BTFCUT_C_API btfcut_status btfcut_evaluate_arrays(btfcut_material* material, const btfcut_query_arrays* queries,
                                                  size_t count, int interpolation, int wrap, float* out);
/* btfcut_sample_light for every query (the light arrays are ignored): u1, u2 count floats each in
   [0, 1); light_out: three arrays of count floats (unit directions); pdf: count floats (solid
   angle). A view at or below the horizon samples as the last view elevation, as the Evaluator
   clamps it. */
BTFCUT_C_API btfcut_status btfcut_sample_light_arrays(const btfcut_material* material,
                                                      const btfcut_query_arrays* queries, const float* u1,
                                                      const float* u2, size_t count, int wrap,
                                                      float* const light_out[3], float* pdf);
/* The density (solid angle) with which btfcut_sample_light_arrays draws each query's light: count
   floats; 0 for a light at or below the horizon. */
BTFCUT_C_API btfcut_status btfcut_light_pdf_arrays(const btfcut_material* material, const btfcut_query_arrays* queries,
                                                   size_t count, int wrap, float* pdf);

#ifdef __cplusplus
}
#endif

#endif /* BTFCUT_EVALUATOR_C_H */
