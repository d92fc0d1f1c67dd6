// transmomo.hpp — a header-only C++17 RAII wrapper over transmomo.h.
//
// Handles own their C objects (freed in destructors, movable, not copyable); errors become
// transmomo::Error exceptions carrying the tm_status. A Workspace grows on demand outside
// the library's runs; the runs themselves never allocate.
#ifndef TRANSMOMO_HPP
#define TRANSMOMO_HPP

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "transmomo.h"

namespace transmomo {

/// A failed call: what() is the library's text, status() the code.
class Error : public std::runtime_error {
 public:
  Error(tm_status s, const std::string &detail = std::string())
      : std::runtime_error(detail.empty() ? std::string(tm_status_str(s))
                                          : std::string(tm_status_str(s)) + ": " + detail),
        status_(s) {}
  tm_status status() const noexcept { return status_; }

 private:
  tm_status status_;
};

inline void check(tm_status s) {
  if (s != TM_OK) throw Error(s);
}

/// Caller-owned scratch memory, reusable across calls (one call at a time).
class Workspace {
 public:
  void *get(std::size_t bytes) {
    if (buf_.size() * sizeof(float) < bytes) buf_.resize((bytes + sizeof(float) - 1) / sizeof(float));
    return buf_.data();
  }
  std::size_t size() const noexcept { return buf_.size() * sizeof(float); }

 private:
  std::vector<float> buf_;
};

/// Pipeline options with the library's defaults.
inline tm_options default_options() {
  tm_options o;
  check(tm_options_default(&o));
  return o;
}

/// A loaded model; immutable, share it between threads.
class Model {
 public:
  Model(const void *bytes, std::size_t len) {
    char msg[256] = {0};
    tm_model *m = nullptr;
    tm_status s = tm_model_new(static_cast<const std::uint8_t *>(bytes), len, msg, sizeof msg, &m);
    if (s != TM_OK) throw Error(s, msg);
    p_.reset(m);
  }
  explicit Model(const std::vector<std::uint8_t> &bytes) : Model(bytes.data(), bytes.size()) {}

  const tm_model *get() const noexcept { return p_.get(); }

  tm_model_info info() const {
    tm_model_info i;
    check(tm_model_get_info(get(), &i));
    return i;
  }

  /// The kernels this model runs: "avx512", "avx2" or "generic".
  const char *isa() const {
    const char *name = nullptr;
    check(tm_model_isa(get(), &name));
    return name;
  }

  /// Pixels to pixels; `src`/`tgt` are (15, 2, T) arrays. Returns (15, 2, frames).
  std::vector<float> retarget_pixels(const std::vector<float> &src, const std::vector<float> &tgt,
                                     const tm_options &o, Workspace &ws) const {
    std::size_t ts = src.size() / 30, tt = tgt.size() / 30, frames = 0, bytes = 0;
    if (src.size() != ts * 30 || tgt.size() != tt * 30) throw Error(TM_INVALID_SHAPE, "(15, 2, T) expected");
    check(tm_pipeline_output_frames(get(), ts, tt, &o, &frames));
    check(tm_pipeline_workspace_size(get(), ts, tt, &o, &bytes));
    std::vector<float> out(30 * frames);
    check(tm_retarget_pixels(get(), src.data(), ts, tgt.data(), tt, &o, out.data(), out.size(), ws.get(bytes),
                             bytes, nullptr));
    return out;
  }

  /// The decoder's 3D joints (tm_retarget_joints3d()); `src`/`tgt` are (15, 2, T). Returns
  /// (15, 3, frames), right-handed, y up.
  std::vector<float> retarget_joints3d(const std::vector<float> &src, const std::vector<float> &tgt,
                                       const tm_options &o, Workspace &ws) const {
    std::size_t ts = src.size() / 30, tt = tgt.size() / 30, frames = 0, bytes = 0;
    if (src.size() != ts * 30 || tgt.size() != tt * 30) throw Error(TM_INVALID_SHAPE, "(15, 2, T) expected");
    check(tm_pipeline_output_frames(get(), ts, tt, &o, &frames));
    check(tm_joints3d_workspace_size(get(), ts, tt, &o, &bytes));
    std::vector<float> out(45 * frames);
    check(tm_retarget_joints3d(get(), src.data(), ts, tgt.data(), tt, &o, out.data(), out.size(), ws.get(bytes),
                               bytes, nullptr));
    return out;
  }

 private:
  struct Free {
    void operator()(tm_model *m) const noexcept { tm_model_free(m); }
  };
  std::unique_ptr<tm_model, Free> p_;
};

/// A target performer encoded once; reuse it for any number of sources.
class Target {
 public:
  Target(const Model &m, const std::vector<float> &target, double height, Workspace &ws) : model_(&m) {
    std::size_t tt = target.size() / 30, bytes = 0;
    if (target.size() != tt * 30) throw Error(TM_INVALID_SHAPE, "(15, 2, T) expected");
    check(tm_target_workspace_size(m.get(), tt, &bytes));
    tm_target *t = nullptr;
    check(tm_target_new(m.get(), target.data(), tt, height, ws.get(bytes), bytes, &t));
    p_.reset(t);
  }

  std::vector<float> retarget(const std::vector<float> &src, const tm_options &o, Workspace &ws) const {
    std::size_t ts = src.size() / 30, bytes = 0;
    if (src.size() != ts * 30) throw Error(TM_INVALID_SHAPE, "(15, 2, T) expected");
    check(tm_source_workspace_size(model_->get(), ts, &o, &bytes));
    std::vector<float> out(30 * ts);
    check(tm_target_retarget(model_->get(), p_.get(), src.data(), ts, &o, out.data(), out.size(), ws.get(bytes),
                             bytes, nullptr));
    return out;
  }

  /// 3D joints (15, 3, T) onto this target (tm_target_retarget_joints3d()).
  std::vector<float> retarget_joints3d(const std::vector<float> &src, const tm_options &o, Workspace &ws) const {
    std::size_t ts = src.size() / 30, bytes = 0;
    if (src.size() != ts * 30) throw Error(TM_INVALID_SHAPE, "(15, 2, T) expected");
    check(tm_source_joints3d_workspace_size(model_->get(), ts, &o, &bytes));
    std::vector<float> out(45 * ts);
    check(tm_target_retarget_joints3d(model_->get(), p_.get(), src.data(), ts, &o, out.data(), out.size(),
                                      ws.get(bytes), bytes, nullptr));
    return out;
  }

 private:
  struct Free {
    void operator()(tm_target *t) const noexcept { tm_target_free(t); }
  };
  const Model *model_;
  std::unique_ptr<tm_target, Free> p_;
};

}  // namespace transmomo

#endif  // TRANSMOMO_HPP
