/* Retarget a waving stick figure onto a taller one (run from the repository root). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "transmomo.h"

enum { T = 64 };

/* A (15, 2, T) performer in pixels: a standing pose scaled by `size`, right arm waving. */
static void performer(float *x, float size, float cx) {
  static const float pose[15][2] = {{0, -1.6f}, {0, -1.3f}, {-.3f, -1.3f}, {-.5f, -1.f}, {-.6f, -.7f},
                                    {.3f, -1.3f}, {.5f, -1.f}, {.6f, -.7f}, {0, -.4f}, {-.15f, -.4f},
                                    {-.17f, .2f}, {-.18f, .8f}, {.15f, -.4f}, {.17f, .2f}, {.18f, .8f}};
  int j, c, t;
  for (j = 0; j < 15; j++)
    for (c = 0; c < 2; c++)
      for (t = 0; t < T; t++) {
        float wave = (j == 3 || j == 4) && c == 1 ? -0.4f * (float)(j - 2) * sinf(0.3f * (float)t) : 0;
        x[(j * 2 + c) * T + t] = (c == 0 ? cx : 400.0f) + size * (pose[j][c] + wave);
      }
}

int main(void) {
  static float src[30 * T], tgt[30 * T], out[30 * T];
  FILE *f = fopen("fixtures/official_f16.safetensors", "rb");
  unsigned char *bytes;
  long len;
  size_t ws_size;
  void *ws;
  tm_model *model = NULL;
  tm_options opt;
  tm_status s;
  if (!f) return 1;
  fseek(f, 0, SEEK_END);
  len = ftell(f);
  rewind(f);
  bytes = malloc((size_t)len);
  if (!bytes || fread(bytes, 1, (size_t)len, f) != (size_t)len) return 1;
  fclose(f);
  s = tm_model_new(bytes, (size_t)len, NULL, 0, &model);
  free(bytes); /* the model keeps its own copy */
  if (s != TM_OK) {
    fprintf(stderr, "load: %s\n", tm_status_str(s));
    return 1;
  }
  performer(src, 150.0f, 300.0f);
  performer(tgt, 220.0f, 500.0f);
  tm_options_default(&opt);
  opt.source_height = 720;
  opt.target_height = 720;
  opt.units = TM_UNITS_TARGET;
  s = tm_pipeline_workspace_size(model, T, T, &opt, &ws_size);
  ws = malloc(ws_size);
  if (s == TM_OK && ws)
    s = tm_retarget_pixels(model, src, T, tgt, T, &opt, out, 30 * T, ws, ws_size, NULL);
  printf("%s: hip at frame 0 = (%.1f, %.1f) px\n", tm_status_str(s), out[16 * T], out[17 * T]);
  free(ws);
  tm_model_free(model);
  return s == TM_OK ? 0 : 1;
}
