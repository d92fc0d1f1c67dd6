// retarget_anim: a C++ motion tool over libtransmomo (include/transmomo.hpp) and assimp.
// Reads a source animation (BVH, FBX, glTF, Collada: whatever assimp reads) and a target
// character's bind pose, maps both skeletons to the 15 joints (by name, or a mapping file),
// projects the source at a chosen view, retargets it onto the target's body, and writes the
// result as BVH in the target's proportions and units. `--check` reads the BVH back with
// assimp and checks it: joints, frames, constant bone lengths, and its 2D projection against
// the library's 2D output.
//
//   retarget_anim --source ANIM --target RIG --out OUT.bvh [--model M.safetensors]
//                 [--source-map MAP] [--target-map MAP] [--yaw DEG] [--fps 30]
//                 [--max-frames 300] [--check]
//
// A mapping file has one `JOINT = NODE` line per joint to override (JOINT one of the 15
// names below, NODE the rig's node name); `#` starts a comment.
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "transmomo.hpp"

namespace {

const char *const JOINTS[15] = {"Nose",  "Neck",   "RShoulder", "RElbow", "RWrist", "LShoulder", "LElbow", "LWrist",
                                "MidHip", "RHip",  "RKnee",     "RAnkle", "LHip",   "LKnee",     "LAnkle"};
// The BVH's hierarchy over the 15 joints: the mid-hip is the root.
const int PARENT[15] = {1, 8, 1, 2, 3, 1, 5, 6, -1, 8, 9, 10, 8, 12, 13};
// Node names tried for each joint, in order (common rigs: CMU and other BVH, Mixamo once its
// "mixamorig:" prefix is dropped).
const std::vector<std::vector<std::string>> CANDIDATES = {
    {"Nose", "Head", "head"},
    {"Neck", "neck", "Neck1"},
    {"RightArm", "RightShoulder", "RightUpperArm", "R_UpperArm"},
    {"RightForeArm", "RightElbow", "RightLowerArm", "R_Forearm"},
    {"RightHand", "RightWrist", "R_Hand"},
    {"LeftArm", "LeftShoulder", "LeftUpperArm", "L_UpperArm"},
    {"LeftForeArm", "LeftElbow", "LeftLowerArm", "L_Forearm"},
    {"LeftHand", "LeftWrist", "L_Hand"},
    {"Hips", "Pelvis", "Hip", "hip", "Root"},
    {"RightUpLeg", "RightHip", "RightThigh", "R_Thigh"},
    {"RightLeg", "RightKnee", "RightShin", "R_Calf"},
    {"RightFoot", "RightAnkle", "R_Foot"},
    {"LeftUpLeg", "LeftHip", "LeftThigh", "L_Thigh"},
    {"LeftLeg", "LeftKnee", "LeftShin", "L_Calf"},
    {"LeftFoot", "LeftAnkle", "L_Foot"},
};

struct V3 {
  double x = 0, y = 0, z = 0;
};
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(double k, V3 a) { return {k * a.x, k * a.y, k * a.z}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double norm(V3 a) { return std::sqrt(dot(a, a)); }
V3 unit(V3 a) {
  double n = norm(a);
  return n > 0 ? (1.0 / n) * a : V3{1, 0, 0};
}

// A rotation matrix, rows.
struct M3 {
  double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
};
V3 mul(const M3 &r, V3 v) {
  return {r.m[0][0] * v.x + r.m[0][1] * v.y + r.m[0][2] * v.z, r.m[1][0] * v.x + r.m[1][1] * v.y + r.m[1][2] * v.z,
          r.m[2][0] * v.x + r.m[2][1] * v.y + r.m[2][2] * v.z};
}
M3 mul(const M3 &a, const M3 &b) {
  M3 r;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
  return r;
}
M3 transpose(const M3 &a) {
  M3 r;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) r.m[i][j] = a.m[j][i];
  return r;
}
// The orthonormal frame of two directions (columns: a, then b made orthogonal to it, then
// their cross product).
M3 frame(V3 a, V3 b) {
  V3 u = unit(a), w = unit(cross(a, b)), v = cross(w, u);
  M3 r;
  V3 c[3] = {u, v, w};
  for (int j = 0; j < 3; j++) {
    r.m[0][j] = c[j].x;
    r.m[1][j] = c[j].y;
    r.m[2][j] = c[j].z;
  }
  return r;
}
// The shortest rotation taking direction a onto direction b.
M3 arc(V3 a, V3 b) {
  a = unit(a);
  b = unit(b);
  V3 k = cross(a, b);
  double s = norm(k), c = dot(a, b);
  M3 r;
  if (s < 1e-12) {
    if (c > 0) return r;
    // Opposite: half a turn about any axis perpendicular to a.
    k = unit(cross(a, std::fabs(a.x) < 0.9 ? V3{1, 0, 0} : V3{0, 1, 0}));
    s = 0;
    c = -1;
  } else {
    k = (1.0 / s) * k;
  }
  double t = 1 - c;
  r.m[0][0] = c + k.x * k.x * t;
  r.m[0][1] = k.x * k.y * t - k.z * s;
  r.m[0][2] = k.x * k.z * t + k.y * s;
  r.m[1][0] = k.y * k.x * t + k.z * s;
  r.m[1][1] = c + k.y * k.y * t;
  r.m[1][2] = k.y * k.z * t - k.x * s;
  r.m[2][0] = k.z * k.x * t - k.y * s;
  r.m[2][1] = k.z * k.y * t + k.x * s;
  r.m[2][2] = c + k.z * k.z * t;
  return r;
}
// BVH "Zrotation Xrotation Yrotation": M = Rz(a) Rx(b) Ry(c), in degrees.
std::array<double, 3> euler_zxy(const M3 &r) {
  const double d = 180.0 / M_PI;
  double b = std::asin(std::max(-1.0, std::min(1.0, r.m[2][1])));
  double a = std::atan2(-r.m[0][1], r.m[1][1]);
  double c = std::atan2(-r.m[2][0], r.m[2][2]);
  return {a * d, b * d, c * d};
}

std::string strip(const std::string &s) {
  size_t a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// A rig: its nodes' names, parents and local transforms, and which node each joint is.
struct Rig {
  std::vector<const aiNode *> nodes;
  std::map<std::string, int> index;
  std::vector<int> parent;
  std::array<int, 15> joint{};
};

void walk(const aiNode *n, int parent, Rig &r) {
  int i = (int)r.nodes.size();
  r.nodes.push_back(n);
  r.parent.push_back(parent);
  std::string name = n->mName.C_Str();
  size_t colon = name.rfind(':');
  if (colon != std::string::npos) name = name.substr(colon + 1);  // "mixamorig:Hips"
  if (!r.index.count(name)) r.index[name] = i;                     // the first of duplicates
  for (unsigned c = 0; c < n->mNumChildren; c++) walk(n->mChildren[c], i, r);
}

Rig rig_of(const aiScene *s, const std::string &map_file) {
  Rig r;
  walk(s->mRootNode, -1, r);
  std::map<std::string, std::string> over;
  if (!map_file.empty()) {
    std::ifstream f(map_file);
    if (!f) throw std::runtime_error("cannot read the mapping file " + map_file);
    std::string line;
    while (std::getline(f, line)) {
      line = line.substr(0, line.find('#'));
      size_t eq = line.find('=');
      if (eq == std::string::npos) continue;
      std::string j = strip(line.substr(0, eq)), n = strip(line.substr(eq + 1));
      if (std::find_if(std::begin(JOINTS), std::end(JOINTS), [&](const char *x) { return j == x; }) ==
          std::end(JOINTS))
        throw std::runtime_error("mapping file " + map_file + ": unknown joint '" + j + "'");
      over[j] = n;
    }
  }
  for (int j = 0; j < 15; j++) {
    // The joint's own name first (this tool's BVH), then the common rigs' names.
    std::vector<std::string> names = {JOINTS[j]};
    names.insert(names.end(), CANDIDATES[j].begin(), CANDIDATES[j].end());
    if (over.count(JOINTS[j])) names = {over[JOINTS[j]]};
    r.joint[j] = -1;
    for (const auto &n : names)
      if (r.index.count(n)) {
        r.joint[j] = r.index[n];
        break;
      }
    if (r.joint[j] < 0)
      throw std::runtime_error(std::string("no node for joint ") + JOINTS[j] + " (tried " + names[0] +
                               ", ...): give a mapping file");
  }
  return r;
}

// A node's local transform at time t (ticks) from its channel, or its own.
aiMatrix4x4 local_at(const aiNode *n, const aiNodeAnim *ch, double t) {
  if (!ch) return n->mTransformation;
  auto key = [t](auto *keys, unsigned count) {
    unsigned i = 0;
    while (i + 1 < count && keys[i + 1].mTime <= t) i++;
    return i;
  };
  aiVector3D p;
  aiQuaternion q;
  aiVector3D sc(1, 1, 1);
  aiVector3D tp;
  aiQuaternion tq;
  n->mTransformation.Decompose(sc, tq, tp);
  p = tp;
  q = tq;
  if (ch->mNumPositionKeys) {
    unsigned i = key(ch->mPositionKeys, ch->mNumPositionKeys);
    p = ch->mPositionKeys[i].mValue;
    if (i + 1 < ch->mNumPositionKeys && ch->mPositionKeys[i + 1].mTime > ch->mPositionKeys[i].mTime &&
        t > ch->mPositionKeys[i].mTime) {
      double u = (t - ch->mPositionKeys[i].mTime) / (ch->mPositionKeys[i + 1].mTime - ch->mPositionKeys[i].mTime);
      p = p + (ch->mPositionKeys[i + 1].mValue - p) * (float)u;
    }
  }
  if (ch->mNumRotationKeys) {
    unsigned i = key(ch->mRotationKeys, ch->mNumRotationKeys);
    q = ch->mRotationKeys[i].mValue;
    if (i + 1 < ch->mNumRotationKeys && ch->mRotationKeys[i + 1].mTime > ch->mRotationKeys[i].mTime &&
        t > ch->mRotationKeys[i].mTime) {
      double u = (t - ch->mRotationKeys[i].mTime) / (ch->mRotationKeys[i + 1].mTime - ch->mRotationKeys[i].mTime);
      aiQuaternion out;
      aiQuaternion::Interpolate(out, q, ch->mRotationKeys[i + 1].mValue, (float)u);
      q = out;
    }
  }
  if (ch->mNumScalingKeys) sc = ch->mScalingKeys[key(ch->mScalingKeys, ch->mNumScalingKeys)].mValue;
  return aiMatrix4x4(sc, q, p);
}

// The 15 joints' world positions at time t (no animation: the bind pose).
std::array<V3, 15> pose_at(const aiScene *s, const Rig &r, const aiAnimation *anim, double t) {
  std::vector<aiMatrix4x4> g(r.nodes.size());
  std::map<std::string, const aiNodeAnim *> chans;
  if (anim)
    for (unsigned c = 0; c < anim->mNumChannels; c++) chans[anim->mChannels[c]->mNodeName.C_Str()] = anim->mChannels[c];
  for (size_t i = 0; i < r.nodes.size(); i++) {
    auto it = chans.find(r.nodes[i]->mName.C_Str());
    aiMatrix4x4 l = local_at(r.nodes[i], it == chans.end() ? nullptr : it->second, t);
    g[i] = r.parent[i] < 0 ? l : g[r.parent[i]] * l;
  }
  (void)s;
  std::array<V3, 15> p;
  for (int j = 0; j < 15; j++) {
    const aiMatrix4x4 &m = g[r.joint[j]];
    p[j] = {m.a4, m.b4, m.c4};
  }
  return p;
}

// Joints (y up) seen from `yaw` degrees about the vertical, orthographic, into a virtual
// camera `height` pixels high: returns the (15, 2, T) clip and the pixels per unit.
std::vector<float> project(const std::vector<std::array<V3, 15>> &clip, double yaw_deg, double height, double &scale) {
  double c = std::cos(yaw_deg * M_PI / 180), s = std::sin(yaw_deg * M_PI / 180);
  size_t T = clip.size();
  std::vector<float> out(30 * T);
  double lo = 1e300, hi = -1e300, xmid = 0;
  for (auto &f : clip)
    for (auto &p : f) {
      lo = std::min(lo, p.y);
      hi = std::max(hi, p.y);
    }
  for (auto &p : clip[0]) xmid += (c * p.x + s * p.z) / 15;
  scale = 0.6 * height / std::max(hi - lo, 1e-9);  // the body about 60 % of the frame
  for (size_t t = 0; t < T; t++)
    for (int j = 0; j < 15; j++) {
      const V3 &p = clip[t][j];
      double u = c * p.x + s * p.z;
      out[(2 * j) * T + t] = (float)(height * 0.5 + (u - xmid) * scale);
      out[(2 * j + 1) * T + t] = (float)(height * 0.8 - (p.y - lo) * scale);
    }
  return out;
}

struct Args {
  std::string source, target, out, model = "models/demo_f16.safetensors", smap, tmap;
  double yaw = 0, fps = 30;
  size_t max_frames = 300;
  bool check = false;
};

Args parse(int argc, char **argv) {
  Args a;
  for (int i = 1; i < argc; i++) {
    std::string k = argv[i];
    auto val = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(k + " needs a value");
      return argv[++i];
    };
    if (k == "--source") a.source = val();
    else if (k == "--target") a.target = val();
    else if (k == "--out") a.out = val();
    else if (k == "--model") a.model = val();
    else if (k == "--source-map") a.smap = val();
    else if (k == "--target-map") a.tmap = val();
    else if (k == "--yaw") a.yaw = std::stod(val());
    else if (k == "--fps") a.fps = std::stod(val());
    else if (k == "--max-frames") a.max_frames = std::stoul(val());
    else if (k == "--check") a.check = true;
    else throw std::runtime_error("unknown argument " + k);
  }
  if (a.source.empty() || a.target.empty() || a.out.empty())
    throw std::runtime_error(
        "usage: retarget_anim --source ANIM --target RIG --out OUT.bvh [--model M] [--source-map MAP] "
        "[--target-map MAP] [--yaw DEG] [--fps 30] [--max-frames 300] [--check]");
  return a;
}

std::vector<std::uint8_t> read_file(const std::string &p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + p);
  return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// Writes the BVH: the 15-joint hierarchy with the target's bind-pose offsets (its units),
// and per frame the root position and every joint's rotation taking the rest pose onto the
// retargeted joints' directions (the bone lengths stay the target's).
void write_bvh(const std::string &path, const std::array<V3, 15> &rest, const std::vector<std::array<V3, 15>> &frames,
               double fps) {
  std::vector<std::vector<int>> kids(15);
  for (int j = 0; j < 15; j++)
    if (PARENT[j] >= 0) kids[PARENT[j]].push_back(j);
  std::ostringstream o;
  o.precision(6);
  o << std::fixed;
  std::vector<int> order;  // the joints in the order their channels are written
  std::function<void(int, int)> node = [&](int j, int depth) {
    std::string ind(2 * depth, ' ');
    V3 off = PARENT[j] < 0 ? V3{} : rest[j] - rest[PARENT[j]];
    o << ind << (PARENT[j] < 0 ? "ROOT " : "JOINT ") << JOINTS[j] << "\n" << ind << "{\n";
    o << ind << "  OFFSET " << off.x << " " << off.y << " " << off.z << "\n";
    o << ind << "  CHANNELS " << (PARENT[j] < 0 ? "6 Xposition Yposition Zposition " : "3 ")
      << "Zrotation Xrotation Yrotation\n";
    order.push_back(j);
    if (kids[j].empty()) {
      V3 e = 0.1 * (rest[j] - rest[PARENT[j]]);
      o << ind << "  End Site\n" << ind << "  {\n" << ind << "    OFFSET " << e.x << " " << e.y << " " << e.z << "\n"
        << ind << "  }\n";
    }
    for (int c : kids[j]) node(c, depth + 1);
    o << ind << "}\n";
  };
  o << "HIERARCHY\n";
  node(8, 0);
  o << "MOTION\nFrames: " << frames.size() << "\nFrame Time: " << 1.0 / fps << "\n";
  // Each joint's world rotation: from two child directions where it has several children
  // (the hips: spine and hip line; the neck: head and shoulder line), else the shortest
  // turn of its one bone after its parent's rotation.
  auto dirs = [&](const std::array<V3, 15> &p, int j) -> std::pair<V3, V3> {
    if (j == 8) return {p[1] - p[8], p[12] - p[9]};
    return {p[0] - p[1], p[5] - p[2]};
  };
  for (const auto &p : frames) {
    std::array<M3, 15> g;
    for (int j : order) {
      M3 parent = PARENT[j] < 0 ? M3{} : g[PARENT[j]];
      if (kids[j].size() >= 2) {
        auto [a, b] = dirs(p, j);
        auto [ra, rb] = dirs(rest, j);
        g[j] = mul(frame(a, b), transpose(frame(ra, rb)));
      } else if (kids[j].size() == 1) {
        int c = kids[j][0];
        g[j] = mul(arc(mul(parent, rest[c] - rest[j]), p[c] - p[j]), parent);
      } else {
        g[j] = parent;  // a leaf has nothing to aim
      }
    }
    for (int j : order) {
      M3 local = PARENT[j] < 0 ? g[j] : mul(transpose(g[PARENT[j]]), g[j]);
      auto e = euler_zxy(local);
      if (PARENT[j] < 0) o << p[8].x << " " << p[8].y << " " << p[8].z << " ";
      o << e[0] << " " << e[1] << " " << e[2] << " ";
    }
    o << "\n";
  }
  std::ofstream f(path);
  f << o.str();
  if (!f) throw std::runtime_error("cannot write " + path);
}

}  // namespace

int main(int argc, char **argv) {
  try {
    Args a = parse(argc, argv);
    Assimp::Importer si, ti;
    const aiScene *src = si.ReadFile(a.source, 0);
    if (!src || !src->mRootNode) throw std::runtime_error("assimp cannot read " + a.source + ": " + si.GetErrorString());
    if (src->mNumAnimations == 0) throw std::runtime_error(a.source + " has no animation");
    const aiScene *tgt = ti.ReadFile(a.target, 0);
    if (!tgt || !tgt->mRootNode) throw std::runtime_error("assimp cannot read " + a.target + ": " + ti.GetErrorString());
    Rig sr = rig_of(src, a.smap), tr = rig_of(tgt, a.tmap);
    // The source sampled at --fps (ticks per second from the file; assimp's BVH keys are
    // one tick a frame).
    const aiAnimation *anim = src->mAnimations[0];
    double tps = anim->mTicksPerSecond > 0 ? anim->mTicksPerSecond : 25.0;
    std::vector<std::array<V3, 15>> clip;
    for (double t = 0; t <= anim->mDuration && clip.size() < a.max_frames; t += tps / a.fps)
      clip.push_back(pose_at(src, sr, anim, t));
    if (clip.size() < 8) throw std::runtime_error(a.source + ": fewer than 8 frames at this rate");
    size_t T = clip.size();
    // The target: its bind pose (no animation), seen from the front, held for 64 frames.
    std::array<V3, 15> bind = pose_at(tgt, tr, nullptr, 0);
    const double H = 1000;
    double ss, ts;
    std::vector<float> s2d = project(clip, a.yaw, H, ss);
    std::vector<std::array<V3, 15>> held(64, bind);
    std::vector<float> t2d = project(held, 0, H, ts);

    transmomo::Model model(read_file(a.model));
    transmomo::Workspace ws;
    transmomo::Target target(model, t2d, H, ws);
    tm_options o = transmomo::default_options();
    o.source_height = H;
    o.units = TM_UNITS_SOURCE;
    std::vector<float> out2d = target.retarget(s2d, o, ws);
    std::vector<float> out3d = target.retarget_joints3d(s2d, o, ws);  // (15, 3, T), y up
    // The retargeted joints in the target's units: the network's mean leg length becomes
    // the bind pose's.
    auto leg = [](const std::array<V3, 15> &p) {
      return 0.5 * (norm(p[9] - p[10]) + norm(p[10] - p[11]) + norm(p[12] - p[13]) + norm(p[13] - p[14]));
    };
    std::vector<std::array<V3, 15>> frames(T);
    double net_leg = 0;
    for (size_t t = 0; t < T; t++) {
      for (int j = 0; j < 15; j++)
        frames[t][j] = {out3d[(3 * j) * T + t], out3d[(3 * j + 1) * T + t], out3d[(3 * j + 2) * T + t]};
      net_leg += leg(frames[t]) / T;
    }
    double k = leg(bind) / std::max(net_leg, 1e-12);
    for (auto &f : frames)
      for (auto &p : f) p = k * p;
    write_bvh(a.out, bind, frames, a.fps);
    std::printf("retarget_anim: %s (%zu frames at %g fps, yaw %g) onto %s -> %s: 15 joints, %zu frames, bones of "
                "the target\n",
                a.source.c_str(), T, a.fps, a.yaw, a.target.c_str(), a.out.c_str(), T);
    if (!a.check) return 0;

    // The check: the BVH read back by assimp.
    Assimp::Importer bi;
    const aiScene *b = bi.ReadFile(a.out, 0);
    if (!b || b->mNumAnimations != 1) throw std::runtime_error("assimp cannot read back " + a.out);
    Rig br = rig_of(b, "");
    int joints = 0;
    for (auto *n : br.nodes)
      for (auto *j : JOINTS) joints += std::strcmp(n->mName.C_Str(), j) == 0;
    const aiAnimation *ba = b->mAnimations[0];
    size_t keys = ba->mNumChannels ? ba->mChannels[0]->mNumRotationKeys : 0;
    double tb = ba->mTicksPerSecond > 0 ? ba->mTicksPerSecond : 25.0;
    double len_dev = 0, err = 0, worst = 0;
    std::array<double, 15> len0{};
    std::vector<std::array<V3, 15>> back;
    for (size_t t = 0; t < keys; t++) back.push_back(pose_at(b, br, ba, (double)t * tb / a.fps));
    for (size_t t = 0; t < back.size(); t++)
      for (int j = 0; j < 15; j++)
        if (PARENT[j] >= 0) {
          double l = norm(back[t][j] - back[t][PARENT[j]]);
          if (t == 0) len0[j] = l;
          len_dev = std::max(len_dev, std::fabs(l - len0[j]) / std::max(len0[j], 1e-12));
        }
    // Its front projection against the library's 2D output (source pixels, y down): the
    // read-back joints mapped by one least-squares scale and offset per axis (the BVH is in
    // the target's units and proportions, the 2D in the network's).
    double sx = 0, sy = 0, sxx = 0, sxy = 0, tx = 0, ty = 0, txx = 0, txy = 0, n = 0;
    for (size_t t = 0; t < T && t < back.size(); t++)
      for (int j = 0; j < 15; j++) {
        double X = back[t][j].x, Y = back[t][j].y, U = out2d[(2 * j) * T + t], W = out2d[(2 * j + 1) * T + t];
        sx += X, sxx += X * X, sxy += X * U, tx += U;
        sy += Y, txx += Y * Y, txy += Y * W, ty += W;
        n += 1;
      }
    double ax = (n * sxy - sx * tx) / (n * sxx - sx * sx), bx = (tx - ax * sx) / n;
    double ay = (n * txy - sy * ty) / (n * txx - sy * sy), by = (ty - ay * sy) / n;
    double lo = 1e300, hi = -1e300;
    for (size_t t = 0; t < T; t++)
      for (int j = 0; j < 15; j++) {
        lo = std::min(lo, (double)out2d[(2 * j + 1) * T + t]);
        hi = std::max(hi, (double)out2d[(2 * j + 1) * T + t]);
      }
    for (size_t t = 0; t < T && t < back.size(); t++)
      for (int j = 0; j < 15; j++) {
        double du = ax * back[t][j].x + bx - out2d[(2 * j) * T + t];
        double dv = ay * back[t][j].y + by - out2d[(2 * j + 1) * T + t];
        double e = std::sqrt(du * du + dv * dv) / (hi - lo);
        err += e / (15.0 * T);
        worst = std::max(worst, e);
      }
    bool ok = joints == 15 && back.size() == T && len_dev < 1e-3 && err < 0.05 && ax > 0 && ay < 0;
    std::printf("check: %d joints, %zu frames, bone lengths within %.1e, 2D against the library's output: mean "
                "%.2f %%, max %.2f %% of the body's height -> %s\n",
                joints, back.size(), len_dev, 100 * err, 100 * worst, ok ? "ok" : "FAILED");
    return ok ? 0 : 1;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "retarget_anim: %s\n", e.what());
    return 1;
  }
}
