/* libtransmomo in Godot 3.x: a GDNative library (C, the 1.0 core and NativeScript APIs)
 * registering the NativeScript class `Transmomo` (a Reference). It links libtransmomo.a
 * through include/transmomo.h alone.
 *
 *   load_model(path: String) -> bool          a .safetensors file (the bundled demo model:
 *                                              res://bin/demo_f16.safetensors)
 *   set_target(frames: PoolRealArray, height: float) -> bool
 *                                              the target body: 30 values a frame
 *                                              (x, y per joint, pixels)
 *   start(view_clip: PoolRealArray, source_height: float, stature_m: float) -> bool
 *                                              a 3D stream with the view code of a
 *                                              calibration clip (30 values a frame, as the
 *                                              detector will push them)
 *   push(frame: PoolRealArray, min_conf: float) -> PoolRealArray (or null on an error)
 *                                              one detector frame, 45 values (x, y,
 *                                              confidence per joint); returns the frames that
 *                                              became final, 45 values each: 3D joints in
 *                                              metres (x right, y up, z toward the camera)
 *   flush() -> PoolRealArray                   the frames not yet returned
 *   latency() -> int                           frames a pushed frame waits at most
 *   last_error() -> String                     why the last call failed ("" if it did not)
 *
 * Errors also go to Godot's error log (godot_print_error), never a crash. The library keeps
 * no global state: each instance owns its model, target and stream, freed with it, so an
 * editor that never unloads plug-ins is safe. The metres: the first frames a stream returns
 * are scaled by tm_joints3d_to_metres() for a person `stature_m` tall (origin: their first
 * mid-hip and lowest ankle); every later frame takes the same scale and origin. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gdnative_api_struct.gen.h>

#include "transmomo.h"

static const godot_gdnative_core_api_struct *api = NULL;
static const godot_gdnative_ext_nativescript_api_struct *ns = NULL;

typedef struct {
  tm_model *model;
  tm_target *target;
  tm_stream *stream;
  void *stream_mem;
  size_t latency, pushed;
  double stature, scale, origin[3];
  int scaled; /* scale and origin known */
  float *out; /* room for latency + 9 frames of 45 floats */
  char error[256];
} instance;

/* ---- small helpers over the GDNative API ---- */

static void fail(instance *in, const char *what, tm_status s) {
  char msg[320];
  if (s == TM_OK)
    snprintf(in->error, sizeof in->error, "%s", what);
  else
    snprintf(in->error, sizeof in->error, "%s: %s", what, tm_status_str(s));
  snprintf(msg, sizeof msg, "%s", in->error);
  api->godot_print_error(msg, "Transmomo", __FILE__, __LINE__);
}

static godot_variant v_bool(int b) {
  godot_variant v;
  api->godot_variant_new_bool(&v, b);
  return v;
}

static godot_variant v_nil(void) {
  godot_variant v;
  api->godot_variant_new_nil(&v);
  return v;
}

/* A PoolRealArray argument copied into a malloc'd float array (*n: its length). */
static float *floats_of(const godot_variant *a, size_t *n) {
  godot_pool_real_array arr = api->godot_variant_as_pool_real_array(a);
  godot_pool_real_array_read_access *r = api->godot_pool_real_array_read(&arr);
  godot_int len = api->godot_pool_real_array_size(&arr);
  float *f = (float *)malloc(sizeof(float) * (size_t)(len > 0 ? len : 1));
  const godot_real *p = api->godot_pool_real_array_read_access_ptr(r);
  godot_int i;
  for (i = 0; i < len; i++) f[i] = (float)p[i];
  api->godot_pool_real_array_read_access_destroy(r);
  api->godot_pool_real_array_destroy(&arr);
  *n = (size_t)(len > 0 ? len : 0);
  return f;
}

static godot_variant v_floats(const float *f, size_t n) {
  godot_pool_real_array arr;
  godot_pool_real_array_write_access *w;
  godot_real *p;
  godot_variant v;
  size_t i;
  api->godot_pool_real_array_new(&arr);
  api->godot_pool_real_array_resize(&arr, (godot_int)n);
  w = api->godot_pool_real_array_write(&arr);
  p = api->godot_pool_real_array_write_access_ptr(w);
  for (i = 0; i < n; i++) p[i] = f[i];
  api->godot_pool_real_array_write_access_destroy(w);
  api->godot_variant_new_pool_real_array(&v, &arr);
  api->godot_pool_real_array_destroy(&arr);
  return v;
}

/* Frame-major (frames, 15, 2) to the library's joint-major (15, 2, frames). */
static float *joint_major(const float *f, size_t frames) {
  float *x = (float *)malloc(sizeof(float) * 30 * (frames ? frames : 1));
  size_t t, c;
  for (t = 0; t < frames; t++)
    for (c = 0; c < 30; c++) x[c * frames + t] = f[t * 30 + c];
  return x;
}

static void drop_stream(instance *in) {
  in->stream = NULL; /* it lives in stream_mem: nothing to free but that */
  free(in->stream_mem);
  in->stream_mem = NULL;
  free(in->out);
  in->out = NULL;
  in->pushed = 0;
  in->scaled = 0;
}

/* ---- the class ---- */

static void *create(godot_object *obj, void *method_data) {
  instance *in = (instance *)calloc(1, sizeof(instance));
  (void)obj;
  (void)method_data;
  return in;
}

static void destroy(godot_object *obj, void *method_data, void *user) {
  instance *in = (instance *)user;
  (void)obj;
  (void)method_data;
  drop_stream(in);
  tm_target_free(in->target);
  tm_model_free(in->model);
  free(in);
}

#define METHOD(name)                                                                                \
  static godot_variant name(godot_object *obj, void *method_data, void *user, int argc, godot_variant **argv)
#define UNUSED (void)obj, (void)method_data

METHOD(m_load_model) {
  instance *in = (instance *)user;
  godot_string s;
  godot_char_string cs;
  FILE *f;
  unsigned char *bytes = NULL;
  long len = -1;
  tm_model *m = NULL;
  tm_status st;
  char msg[160];
  UNUSED;
  in->error[0] = 0;
  if (argc != 1) return fail(in, "load_model(path) takes one argument", TM_OK), v_bool(0);
  s = api->godot_variant_as_string(argv[0]);
  cs = api->godot_string_utf8(&s);
  f = fopen(api->godot_char_string_get_data(&cs), "rb");
  if (f && fseek(f, 0, SEEK_END) == 0) len = ftell(f);
  if (f && len > 0 && fseek(f, 0, SEEK_SET) == 0) {
    bytes = (unsigned char *)malloc((size_t)len);
    if (bytes && fread(bytes, 1, (size_t)len, f) != (size_t)len) {
      free(bytes);
      bytes = NULL;
    }
  }
  if (f) fclose(f);
  if (!bytes) {
    snprintf(msg, sizeof msg, "cannot read the model file '%s'", api->godot_char_string_get_data(&cs));
    api->godot_char_string_destroy(&cs);
    api->godot_string_destroy(&s);
    return fail(in, msg, TM_OK), v_bool(0);
  }
  api->godot_char_string_destroy(&cs);
  api->godot_string_destroy(&s);
  st = tm_model_new(bytes, (size_t)len, msg, sizeof msg, &m);
  free(bytes);
  if (st != TM_OK) return fail(in, msg[0] ? msg : "the model file was refused", st), v_bool(0);
  drop_stream(in);
  tm_target_free(in->target);
  in->target = NULL;
  tm_model_free(in->model);
  in->model = m;
  return v_bool(1);
}

METHOD(m_set_target) {
  instance *in = (instance *)user;
  size_t n, frames, wsz = 0;
  float *f, *x;
  void *ws;
  tm_target *t = NULL;
  tm_status st;
  UNUSED;
  in->error[0] = 0;
  if (!in->model) return fail(in, "set_target: load a model first", TM_OK), v_bool(0);
  if (argc != 2) return fail(in, "set_target(frames, height) takes two arguments", TM_OK), v_bool(0);
  f = floats_of(argv[0], &n);
  frames = n / 30;
  if (n == 0 || n % 30 != 0) {
    free(f);
    return fail(in, "set_target: the target needs 30 values a frame", TM_OK), v_bool(0);
  }
  x = joint_major(f, frames);
  free(f);
  st = tm_target_workspace_size(in->model, frames, &wsz);
  ws = st == TM_OK ? malloc(wsz) : NULL;
  if (st == TM_OK) st = tm_target_new(in->model, x, frames, api->godot_variant_as_real(argv[1]), ws, wsz, &t);
  free(ws);
  free(x);
  if (st != TM_OK) return fail(in, "set_target", st), v_bool(0);
  drop_stream(in);
  tm_target_free(in->target);
  in->target = t;
  return v_bool(1);
}

METHOD(m_start) {
  instance *in = (instance *)user;
  size_t n, frames, vsz = 0, ssz = 0;
  float *f, *x, view[256];
  void *ws = NULL;
  tm_model_info info;
  tm_stream_options so;
  tm_status st;
  double height;
  UNUSED;
  in->error[0] = 0;
  if (!in->model || !in->target) return fail(in, "start: load a model and set a target first", TM_OK), v_bool(0);
  if (argc != 3) return fail(in, "start(view_clip, source_height, stature_m) takes three arguments", TM_OK), v_bool(0);
  f = floats_of(argv[0], &n);
  frames = n / 30;
  height = api->godot_variant_as_real(argv[1]);
  in->stature = api->godot_variant_as_real(argv[2]);
  if (n == 0 || n % 30 != 0) {
    free(f);
    return fail(in, "start: the view clip needs 30 values a frame", TM_OK), v_bool(0);
  }
  if (!(in->stature > 0)) {
    free(f);
    return fail(in, "start: the stature must be positive (metres)", TM_OK), v_bool(0);
  }
  x = joint_major(f, frames);
  free(f);
  tm_model_get_info(in->model, &info);
  st = info.view_channels <= 256 ? tm_source_view_workspace_size(in->model, frames, &vsz) : TM_INVALID_ARGUMENT;
  if (st == TM_OK) ws = malloc(vsz);
  if (st == TM_OK) st = tm_source_view_code(in->model, x, frames, height, view, info.view_channels, ws, vsz);
  free(ws);
  free(x);
  if (st != TM_OK) return fail(in, "start: the view code of the calibration clip", st), v_bool(0);
  drop_stream(in);
  tm_stream_options_default(&so);
  so.source_height = height;
  so.units = TM_UNITS_SOURCE;
  st = tm_stream_state_size(in->model, &ssz);
  if (st == TM_OK) st = tm_stream_latency(in->model, &in->latency);
  if (st != TM_OK) return fail(in, "start", st), v_bool(0);
  /* The memory must be TM_STREAM_ALIGN-aligned: over-allocate and align by hand. */
  in->stream_mem = malloc(ssz + TM_STREAM_ALIGN);
  in->out = (float *)malloc(sizeof(float) * 45 * (in->latency + 9));
  {
    unsigned char *mem = (unsigned char *)in->stream_mem;
    mem += (TM_STREAM_ALIGN - (size_t)((uintptr_t)mem % TM_STREAM_ALIGN)) % TM_STREAM_ALIGN;
    st = tm_stream_init_joints3d(in->model, in->target, view, info.view_channels, &so, mem, ssz, &in->stream);
  }
  if (st != TM_OK) {
    drop_stream(in);
    return fail(in, "start: tm_stream_init_joints3d", st), v_bool(0);
  }
  return v_bool(1);
}

/* The stream's frames `out` (n of 45) in metres, in place. */
static int to_metres(instance *in, float *out, size_t n) {
  size_t i, c;
  if (n == 0) return 1;
  if (!in->scaled) {
    /* The first frames fix the scale and origin (tm_joints3d_to_metres of them). */
    float *x = (float *)malloc(sizeof(float) * 45 * n), *m = (float *)malloc(sizeof(float) * 45 * n);
    tm_status st;
    for (i = 0; i < n; i++)
      for (c = 0; c < 45; c++) x[c * n + i] = out[i * 45 + c];
    st = tm_joints3d_to_metres(x, n, in->stature, m, 45 * n, &in->scale);
    if (st == TM_OK) {
      /* The origin tm_joints3d_to_metres() takes: the first mid-hip's x and z, the lowest
       * ankle's y. */
      in->origin[0] = x[(8 * 3 + 0) * n];
      in->origin[2] = x[(8 * 3 + 2) * n];
      in->origin[1] = x[(11 * 3 + 1) * n];
      for (i = 0; i < n; i++) {
        if (x[(11 * 3 + 1) * n + i] < in->origin[1]) in->origin[1] = x[(11 * 3 + 1) * n + i];
        if (x[(14 * 3 + 1) * n + i] < in->origin[1]) in->origin[1] = x[(14 * 3 + 1) * n + i];
      }
    }
    free(x);
    free(m);
    if (st != TM_OK) {
      fail(in, "push: tm_joints3d_to_metres", st);
      return 0;
    }
    in->scaled = 1;
  }
  for (i = 0; i < n * 15; i++)
    for (c = 0; c < 3; c++) out[i * 3 + c] = (float)((out[i * 3 + c] - in->origin[c]) * in->scale);
  return 1;
}

/* The library's (x, y, z per joint) frames are already 45 values a frame, joint-major
 * within a frame: the layout Godot gets. */
METHOD(m_push) {
  instance *in = (instance *)user;
  size_t n, got = 0, j;
  float *f, frame[30], conf[15];
  tm_status st;
  UNUSED;
  in->error[0] = 0;
  if (!in->stream) return fail(in, "push: start a stream first", TM_OK), v_nil();
  if (argc != 2) return fail(in, "push(frame, min_conf) takes two arguments", TM_OK), v_nil();
  f = floats_of(argv[0], &n);
  if (n != 45) {
    free(f);
    return fail(in, "push: a frame is 45 values (x, y, confidence per joint)", TM_OK), v_nil();
  }
  for (j = 0; j < 15; j++) {
    frame[2 * j] = f[3 * j];
    frame[2 * j + 1] = f[3 * j + 1];
    conf[j] = f[3 * j + 2];
  }
  free(f);
  st = tm_stream_push_confidence(in->stream, frame, conf, (float)api->godot_variant_as_real(argv[1]), in->out,
                                 45 * (in->latency + 9), &got);
  if (st != TM_OK) return fail(in, "push", st), v_nil();
  in->pushed++;
  if (!to_metres(in, in->out, got)) return v_nil();
  return v_floats(in->out, 45 * got);
}

METHOD(m_flush) {
  instance *in = (instance *)user;
  size_t got = 0;
  tm_status st;
  UNUSED;
  (void)argc;
  (void)argv;
  in->error[0] = 0;
  if (!in->stream) return fail(in, "flush: start a stream first", TM_OK), v_nil();
  st = tm_stream_flush(in->stream, in->out, 45 * (in->latency + 9), &got);
  if (st != TM_OK) return fail(in, "flush", st), v_nil();
  if (!to_metres(in, in->out, got)) return v_nil();
  return v_floats(in->out, 45 * got);
}

METHOD(m_latency) {
  instance *in = (instance *)user;
  godot_variant v;
  size_t lat = 0;
  UNUSED;
  (void)argc;
  (void)argv;
  /* Known once a stream started (the query costs a dry run of the schedule). */
  lat = in->stream ? in->latency : 0;
  if (!lat && (!in->model || tm_stream_latency(in->model, &lat) != TM_OK)) lat = 0;
  api->godot_variant_new_int(&v, (int64_t)lat);
  return v;
}

METHOD(m_last_error) {
  instance *in = (instance *)user;
  godot_string s = api->godot_string_chars_to_utf8(in->error);
  godot_variant v;
  UNUSED;
  (void)argc;
  (void)argv;
  api->godot_variant_new_string(&v, &s);
  api->godot_string_destroy(&s);
  return v;
}

/* ---- GDNative entry points ---- */

void GDN_EXPORT godot_gdnative_init(godot_gdnative_init_options *o) {
  unsigned i;
  api = o->api_struct;
  for (i = 0; i < api->num_extensions; i++)
    if (api->extensions[i]->type == GDNATIVE_EXT_NATIVESCRIPT)
      ns = (const godot_gdnative_ext_nativescript_api_struct *)api->extensions[i];
}

void GDN_EXPORT godot_gdnative_terminate(godot_gdnative_terminate_options *o) {
  (void)o;
  api = NULL;
  ns = NULL;
}

void GDN_EXPORT godot_nativescript_init(void *handle) {
  godot_instance_create_func c = {NULL, NULL, NULL};
  godot_instance_destroy_func d = {NULL, NULL, NULL};
  godot_method_attributes attr = {GODOT_METHOD_RPC_MODE_DISABLED};
  struct {
    const char *name;
    godot_variant (*fn)(godot_object *, void *, void *, int, godot_variant **);
  } methods[] = {{"load_model", m_load_model}, {"set_target", m_set_target}, {"start", m_start},
                 {"push", m_push},             {"flush", m_flush},           {"latency", m_latency},
                 {"last_error", m_last_error}};
  size_t i;
  if (!ns) return;
  c.create_func = create;
  d.destroy_func = destroy;
  ns->godot_nativescript_register_class(handle, "Transmomo", "Reference", c, d);
  for (i = 0; i < sizeof methods / sizeof methods[0]; i++) {
    godot_instance_method m = {NULL, NULL, NULL};
    m.method = methods[i].fn;
    ns->godot_nativescript_register_method(handle, "Transmomo", methods[i].name, attr, m);
  }
}
