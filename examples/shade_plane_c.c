/* Example (C API): one query through the opaque handle, with the status/message error pattern. */
#include <btfcut/evaluator_c.h>

#include <stdio.h>

int main(int argc, char** argv) {
  btfcut_material* material = NULL;
  btfcut_info info;
  btfcut_query query = {0.5f, 0.5f, 0.3f, 0.6f, 2.0f, 0.4f};
  float value[16] = {0};
  if (argc != 2) {
    fprintf(stderr, "usage: shade_plane_c FILE.codeBTF\n");
    return 2;
  }
  if (btfcut_open(argv[1], BTFCUT_BACKEND_CPU, &material) != BTFCUT_OK) {
    fprintf(stderr, "shade_plane_c: %s\n", btfcut_last_error());
    return 1;
  }
  if (btfcut_get_info(material, &info) != BTFCUT_OK || info.channels > 16 ||
      btfcut_evaluate(material, &query, 1, BTFCUT_FULL_6D, BTFCUT_TILE, value) != BTFCUT_OK) {
    fprintf(stderr, "shade_plane_c: %s\n", btfcut_last_error());
    btfcut_close(material);
    return 1;
  }
  printf("%ux%u texels, value %.6f\n", info.width, info.height, value[0]);
  btfcut_close(material);
  return 0;
}
