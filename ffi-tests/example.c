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
  for (int i = 0; i < 30; i++)
    for (int t = 0; t < T; t++) {
      int j = i / 2, c = i % 2;
      float wave = (j == 3 || j == 4) && c == 1 ? -0.4f * (float)(j - 2) * sinf(0.3f * (float)t) : 0;
      x[i * T + t] = (c == 0 ? cx : 400.0f) + size * (pose[j][c] + wave);
    }
}

int main(void) {
  static float src[30 * T], tgt[30 * T], out[30 * T];
  static unsigned char bytes[1 << 22]; /* the official widths in f16: 3 MB */
  FILE *f = fopen("fixtures/official_f16.safetensors", "rb");
  if (!f) return 1;
  size_t len = fread(bytes, 1, sizeof bytes, f);
  fclose(f);
  tm_model *model = NULL;
  tm_status s = tm_model_new(bytes, len, NULL, 0, &model); /* the model keeps its own copy */
  if (s != TM_OK) {
    fprintf(stderr, "load: %s\n", tm_status_str(s));
    return 1;
  }
  performer(src, 150.0f, 300.0f);
  performer(tgt, 220.0f, 500.0f);
  tm_options opt;
  tm_options_default(&opt);
  opt.source_height = 720;
  opt.target_height = 720;
  opt.units = TM_UNITS_TARGET;
  size_t ws_size = 0;
  s = tm_pipeline_workspace_size(model, T, T, &opt, &ws_size);
  void *ws = s == TM_OK ? malloc(ws_size) : NULL;
  if (ws) s = tm_retarget_pixels(model, src, T, tgt, T, &opt, out, 30 * T, ws, ws_size, NULL);
  printf("%s: hip at frame 0 = (%.1f, %.1f) px\n", tm_status_str(s), out[16 * T], out[17 * T]);
  free(ws);
  tm_model_free(model);
  return s == TM_OK && ws ? 0 : 1;
}
