/* Live retargeting from C: push the frames of a source clip one at a time and print each
 * retargeted frame's hip as soon as it is final (run from the repository root). */
#include <stdio.h>
#include <stdlib.h>
#include "transmomo.h"

static unsigned char *read_file(const char *path, size_t *len) {
  FILE *f = fopen(path, "rb");
  unsigned char *b = NULL;
  long n;
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  n = ftell(f);
  rewind(f);
  b = malloc((size_t)n);
  if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
    free(b);
    b = NULL;
  }
  fclose(f);
  *len = (size_t)n;
  return b;
}

/* A walking stick figure, frame t: 30 floats [x0, y0, ..., x14, y14] in pixels. */
static void walker(float *frame, int t, float size) {
  static const float pose[15][2] = {{0, -1.6f}, {0, -1.3f}, {-.3f, -1.3f}, {-.45f, -1.f}, {-.5f, -.7f},
                                    {.3f, -1.3f}, {.45f, -1.f}, {.5f, -.7f}, {0, -.4f}, {-.15f, -.4f},
                                    {-.17f, .2f}, {-.18f, .8f}, {.15f, -.4f}, {.17f, .2f}, {.18f, .8f}};
  int j;
  for (j = 0; j < 15; j++) {
    float swing = (j == 10 || j == 11) ? 0.2f * (float)(j - 9) : (j == 13 || j == 14) ? -0.2f * (float)(j - 12) : 0;
    frame[2 * j] = 300.0f + 2.0f * (float)t + size * (pose[j][0] + swing * (float)((t / 8) % 2 ? 1 : -1));
    frame[2 * j + 1] = 400.0f + size * pose[j][1];
  }
}

int main(void) {
  size_t len, info_tsz, ssz, vsz, lat, n, i, done = 0;
  unsigned char *bytes = read_file("models/demo_f16.safetensors", &len);
  tm_model *model = NULL;
  tm_target *target = NULL;
  tm_stream *stream = NULL;
  tm_model_info info;
  tm_stream_options opt;
  float frame[30], calib[30 * 64], tgt[30 * 64], *view, *out;
  void *ws, *mem;
  int t;
  if (!bytes || tm_model_new(bytes, len, NULL, 0, &model) != TM_OK) return 1;
  free(bytes);
  tm_model_get_info(model, &info);
  /* The target performer (taller) and a calibration clip of the source for the fixed view. */
  for (t = 0; t < 64; t++) {
    walker(frame, t, 220.0f);
    for (i = 0; i < 30; i++) tgt[i * 64 + t] = frame[i];
    walker(frame, t, 150.0f);
    for (i = 0; i < 30; i++) calib[i * 64 + t] = frame[i];
  }
  tm_target_workspace_size(model, 64, &info_tsz);
  tm_source_view_workspace_size(model, 64, &vsz);
  ws = malloc(info_tsz > vsz ? info_tsz : vsz);
  view = malloc(sizeof(float) * info.view_channels);
  if (tm_target_new(model, tgt, 64, 720, ws, info_tsz, &target) != TM_OK ||
      tm_source_view_code(model, calib, 64, 720, view, info.view_channels, ws, vsz) != TM_OK)
    return 1;
  tm_stream_options_default(&opt);
  opt.source_height = 720;
  opt.units = TM_UNITS_SOURCE;
  tm_stream_state_size(model, &ssz);
  tm_stream_latency(model, &lat);
  mem = malloc(ssz); /* malloc's alignment (16 on x86_64) is what TM_STREAM_ALIGN asks */
  out = malloc(sizeof(float) * 30 * (lat + 16));
  if (tm_stream_init(model, target, view, info.view_channels, &opt, mem, ssz, &stream) != TM_OK) return 1;
  printf("latency: %zu frames (%.2f s at 30 fps)\n", lat, (double)lat / 30.0);
  for (t = 0; t < 120; t++) {
    walker(frame, t, 150.0f);
    if (tm_stream_push(stream, frame, out, 30 * (lat + 1), &n) != TM_OK) return 1;
    for (i = 0; i < n; i++, done++)
      if (done % 30 == 0) printf("frame %3zu final after push %3d: hip (%.1f, %.1f)\n", done, t, out[30 * i + 16], out[30 * i + 17]);
  }
  if (tm_stream_flush(stream, out, 30 * (lat + 16), &n) != TM_OK) return 1;
  done += n;
  printf("flushed %zu more: %zu frames in all\n", n, done);
  free(out);
  free(mem);
  free(view);
  free(ws);
  tm_target_free(target);
  tm_model_free(model);
  return done == 120 ? 0 : 1;
}
