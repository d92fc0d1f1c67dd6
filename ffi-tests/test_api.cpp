// The C++17 RAII wrapper against the PyTorch fixtures: pipeline cases, an encoded target
// reused, exceptions for bad input, and std::threads sharing one model.
// Usage: test_api_cpp FIXTURES_DIR
#include "transmomo.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "common.h"

namespace {

std::string dir;

std::vector<std::uint8_t> read(const std::string &path) {
  std::size_t len = 0;
  unsigned char *b = tt_read_file(path.c_str(), &len);
  if (!b) {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    std::exit(2);
  }
  std::vector<std::uint8_t> v(b, b + len);
  std::free(b);
  return v;
}

struct Cases {
  tt_cases c;
  explicit Cases(const std::string &name) {
    if (!tt_cases_open(&c, (dir + "/" + name + "_cases.safetensors").c_str())) std::exit(2);
  }
  ~Cases() { tt_cases_close(&c); }
  bool has(const std::string &k) const {
    std::size_t n = 0;
    float *v = tt_get(&c, k.c_str(), &n);
    std::free(v);
    return v != nullptr;
  }
  std::vector<float> get(const std::string &k) const {
    std::size_t n = 0;
    float *v = tt_get(&c, k.c_str(), &n);
    if (!v) {
      std::fprintf(stderr, "missing %s\n", k.c_str());
      std::exit(2);
    }
    std::vector<float> out(v, v + n);
    std::free(v);
    return out;
  }
};

tm_options options_from(const std::vector<float> &o) {
  tm_options opt = transmomo::default_options();
  opt.source_height = o[0];
  opt.target_height = o[1];
  opt.units = static_cast<std::uint32_t>(o[2]);
  opt.official_length = o[3] != 0.0f;
  opt.use_angles = o[4] != 0.0f;
  for (int i = 0; i < 3; i++) opt.angles[i] = o[5 + i];
  return opt;
}

void test_pipeline(const std::string &name) {
  transmomo::Model m(read(dir + "/" + name + ".safetensors"));
  Cases c(name);
  transmomo::Workspace ws;
  const char *keys[] = {"eq64", "eq24", "eq120", "neq_official", "neq", "short", "one", "long",
                        "units_source", "units_target", "view", "view_neq_target"};
  for (const char *k : keys) {
    std::string p = std::string("p_") + k;
    if (!c.has(p + "_src")) continue;
    std::vector<float> out = m.retarget_pixels(c.get(p + "_src"), c.get(p + "_tgt"), options_from(c.get(p + "_opts")), ws);
    std::vector<float> want = c.get(p + "_out");
    tt_check(out.size() == want.size(), "output size");
    tt_close((name + " pipeline " + k).c_str(), out.data(), want.data(), want.size(), 1e-2);
    if (c.has(p + "_out3d")) {
      std::vector<float> j3 =
          m.retarget_joints3d(c.get(p + "_src"), c.get(p + "_tgt"), options_from(c.get(p + "_opts")), ws);
      std::vector<float> want3 = c.get(p + "_out3d");
      tt_check(j3.size() == want3.size(), "joints3d size");
      tt_close((name + " joints3d " + k).c_str(), j3.data(), want3.data(), want3.size(), 1e-2);
    }
  }
}

void test_target_and_errors() {
  transmomo::Model m(read(dir + "/official_f16.safetensors"));
  Cases c("official_f16");
  transmomo::Workspace ws;
  tm_options o = transmomo::default_options();
  o.source_height = 720;
  o.target_height = 1080;
  transmomo::Target t(m, c.get("p_eq64_tgt"), 1080, ws);
  std::vector<float> a = t.retarget(c.get("p_eq64_src"), o, ws);
  std::vector<float> want = c.get("p_eq64_out");
  tt_close("target reuse vs PyTorch", a.data(), want.data(), want.size(), 1e-2);
  std::vector<float> b = m.retarget_pixels(c.get("p_eq64_src"), c.get("p_eq64_tgt"), o, ws);
  tt_check(a == b, "target reuse identical to the one-shot call");
  tt_check(t.retarget_joints3d(c.get("p_eq64_src"), o, ws) ==
               m.retarget_joints3d(c.get("p_eq64_src"), c.get("p_eq64_tgt"), o, ws),
           "3D joints: target reuse identical to the one-shot call");
  tt_check(m.info().body_channels == 256, "info");
  tt_check(std::string(m.isa()).size() > 0, "isa");

  std::vector<float> bad = c.get("p_eq64_src");
  bad[3] = std::nanf("");
  bool threw = false;
  try {
    m.retarget_pixels(bad, c.get("p_eq64_tgt"), o, ws);
  } catch (const transmomo::Error &e) {
    threw = e.status() == TM_NON_FINITE;
  }
  tt_check(threw, "NaN throws TM_NON_FINITE");
  threw = false;
  try {
    std::vector<std::uint8_t> junk(100, 7);
    transmomo::Model broken(junk);
  } catch (const transmomo::Error &e) {
    threw = e.status() == TM_INVALID_FILE && std::strstr(e.what(), "safetensors") != nullptr;
  }
  tt_check(threw, "corrupt file throws with a message");
}

void test_threads() {
  transmomo::Model m(read(dir + "/official_f16.safetensors"));
  Cases c("official_f16");
  std::vector<float> src = c.get("p_long_src"), tgt = c.get("p_long_tgt");
  tm_options o = transmomo::default_options();
  transmomo::Workspace ws0;
  const std::vector<float> expect = m.retarget_pixels(src, tgt, o, ws0);
  std::vector<int> ok(4, 0);
  std::vector<std::thread> th;
  for (int i = 0; i < 4; i++) {
    th.emplace_back([&, i] {
      transmomo::Workspace ws;
      int good = 1;
      for (int r = 0; r < (std::getenv("TT_QUICK") ? 2 : 10); r++) good &= m.retarget_pixels(src, tgt, o, ws) == expect;
      ok[i] = good;
    });
  }
  for (auto &t : th) t.join();
  for (int v : ok) tt_check(v == 1, "thread result identical");
}

}  // namespace

int main(int argc, char **argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FIXTURES_DIR\n", argv[0]);
    return 2;
  }
  dir = argv[1];
  test_pipeline("official_f16");
  test_pipeline("small_f32");
  test_pipeline("small_bf16");
  test_target_and_errors();
  test_threads();
  return tt_summary(argv[0]);
}
