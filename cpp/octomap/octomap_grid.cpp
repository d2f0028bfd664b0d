#include "octomap_grid.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include <octomap/AbstractOcTree.h>

namespace gridnav {
namespace {

constexpr int kMaxDepth = 16;  // octomap's tree_depth: leaves at depth 16
constexpr char kBinaryHeader[] = "# Octomap OcTree binary file";
constexpr char kFullHeader[] = "# Octomap OcTree file";

Status fail(ParseError& err, int line, const std::string& msg, Status st = Status::ParseError) {
  err.line = line;
  err.message = msg;
  return st;
}

// Walks the node stream of a .bt (2 bytes per node: 2 bits per child) or .ot (4-byte float log-odds +
// 1 child-mask byte per node) starting at `pos`, in octomap's reading order.
struct NodeWalker {
  const unsigned char* d;
  std::size_t size;
  std::size_t pos;
  std::size_t nodes = 0;
  std::string why;

  bool bt(int depth) {
    if (size - pos < 2) return truncated();
    const unsigned a = d[pos], b = d[pos + 1];
    pos += 2;
    unsigned kinds[8];
    for (int i = 0; i < 4; ++i) kinds[i] = (a >> (2 * i)) & 3u;
    for (int i = 0; i < 4; ++i) kinds[4 + i] = (b >> (2 * i)) & 3u;
    for (unsigned k : kinds)
      if (k != 0) ++nodes;
    for (unsigned k : kinds) {
      if (k != 3) continue;
      if (depth + 1 >= kMaxDepth) return too_deep();
      if (!bt(depth + 1)) return false;
    }
    return true;
  }

  bool ot(int depth) {
    if (size - pos < 5) return truncated();
    float v;
    std::memcpy(&v, d + pos, sizeof v);
    if (!std::isfinite(v)) {
      why = "non-finite log-odds value at byte " + std::to_string(pos);
      return false;
    }
    const unsigned mask = d[pos + 4];
    pos += 5;
    for (int i = 0; i < 8; ++i) {
      if (!((mask >> i) & 1u)) continue;
      if (depth + 1 > kMaxDepth) return too_deep();
      ++nodes;
      if (!ot(depth + 1)) return false;
    }
    return true;
  }

  bool truncated() {
    why = "file is truncated: node data ends at byte " + std::to_string(size) + " in the middle of the tree (" +
          std::to_string(nodes) + " nodes read)";
    return false;
  }
  bool too_deep() {
    why = "corrupt node data: the tree is deeper than octomap's 16 levels (at byte " + std::to_string(pos) + ")";
    return false;
  }
};

// Silences std::cerr while octomap reads an already validated buffer: its readers print informational
// lines ("Reading binary octree type OcTree") on every call, which would clutter CLI output.
struct QuietCerr {
  std::ostringstream sink;  // declared (so constructed) before `old` reads its buffer
  std::streambuf* old;
  QuietCerr() : old(std::cerr.rdbuf(sink.rdbuf())) {}
  ~QuietCerr() { std::cerr.rdbuf(old); }
};

}  // namespace

Status check_octree_buffer(const char* data, std::size_t size, OctreeFileInfo& info, ParseError& err) {
  err = ParseError{};
  info = OctreeFileInfo{};
  if (data == nullptr || size == 0) return fail(err, 0, "empty file");
  // 1. First line selects the format.
  const char* nl = static_cast<const char*>(std::memchr(data, '\n', size));
  std::string first(data, nl ? static_cast<std::size_t>(nl - data) : (size < 80 ? size : 80));
  if (!first.empty() && first.back() == '\r') first.pop_back();
  if (first.compare(0, sizeof kBinaryHeader - 1, kBinaryHeader) == 0) {
    info.binary = true;
  } else if (first.compare(0, sizeof kFullHeader - 1, kFullHeader) == 0) {
    info.binary = false;
  } else {
    return fail(err, 1, "not an OctoMap OcTree file: the first line must be '" + std::string(kBinaryHeader) + "' (.bt) or '" +
                            kFullHeader + "' (.ot)");
  }
  // 2. Header lines up to `data`.
  std::size_t pos = nl ? static_cast<std::size_t>(nl - data) + 1 : size;
  int line = 1;
  bool have_data = false, have_res = false, have_size = false;
  while (pos < size && !have_data) {
    const char* e = static_cast<const char*>(std::memchr(data + pos, '\n', size - pos));
    if (!e) break;  // the `data` line must end with a newline
    std::string s(data + pos, static_cast<std::size_t>(e - (data + pos)));
    pos = static_cast<std::size_t>(e - data) + 1;
    ++line;
    if (s.size() > 4096) return fail(err, line, "header line too long (not an OctoMap file?)");
    std::istringstream ls(s);
    std::string key;
    if (!(ls >> key) || key[0] == '#') continue;
    if (key == "data") {
      have_data = true;
    } else if (key == "id") {
      ls >> info.id;
    } else if (key == "size") {
      std::string v;
      ls >> v;
      char* end = nullptr;
      const unsigned long long n = std::strtoull(v.c_str(), &end, 10);
      if (v.empty() || *end != 0 || v[0] == '-') return fail(err, line, "bad 'size' value '" + v + "' in the header");
      info.header_size = static_cast<std::size_t>(n);
      have_size = true;
    } else if (key == "res") {
      std::string v;
      ls >> v;
      char* end = nullptr;
      const double r = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != 0 || !std::isfinite(r) || !(r > 0.0))
        return fail(err, line, "bad 'res' value '" + v + "' in the header (want a positive number of metres)");
      info.resolution_m = r;
      have_res = true;
    }  // other keywords are skipped, as octomap does
  }
  if (!have_data) return fail(err, line, "file is truncated or not an OcTree: the header has no 'data' line");
  if (info.id.empty()) return fail(err, line, "header has no 'id' line");
  if (info.id != "OcTree")
    return fail(err, line, "tree type '" + info.id + "' is not supported (only OcTree)", Status::InvalidArgument);
  if (!have_res) return fail(err, line, "header has no 'res' line");
  if (!have_size) return fail(err, line, "header has no 'size' line");
  info.data_offset = pos;
  // 3. Node stream.
  NodeWalker w{reinterpret_cast<const unsigned char*>(data), size, pos};
  if (info.header_size > 0) {
    w.nodes = 1;  // the root
    const bool ok = info.binary ? w.bt(0) : w.ot(0);
    if (!ok) return fail(err, 0, w.why);
  }
  info.nodes = w.nodes;
  if (w.nodes != info.header_size)
    return fail(err, 0, "header announces " + std::to_string(info.header_size) + " nodes but the data holds " +
                            std::to_string(w.nodes));
  if (w.pos != size)
    return fail(err, 0, std::to_string(size - w.pos) + " unexpected bytes after the tree data (corrupt file?)");
  return Status::Success;
}

Status read_octree_buffer(const char* data, std::size_t size, std::unique_ptr<octomap::OcTree>& tree, ParseError& err) {
  OctreeFileInfo info;
  const Status st = check_octree_buffer(data, size, info, err);
  if (st != Status::Success) return st;
  try {
    QuietCerr quiet;
    std::istringstream ss(std::string(data, size), std::ios::in | std::ios::binary);
    if (info.binary) {
      auto t = std::make_unique<octomap::OcTree>(info.resolution_m);
      if (!t->readBinary(ss)) return fail(err, 0, "octomap's readBinary rejected the file");
      tree = std::move(t);
    } else {
      std::unique_ptr<octomap::AbstractOcTree> a(octomap::AbstractOcTree::read(ss));
      auto* o = dynamic_cast<octomap::OcTree*>(a.get());
      if (!o) return fail(err, 0, a ? "file holds a " + a->getTreeType() + ", not an OcTree" : "octomap's reader rejected the file");
      a.release();
      tree.reset(o);
    }
  } catch (const std::exception& e) {
    return fail(err, 0, std::string("octomap failed to read the file: ") + e.what());
  }
  if (tree->size() != info.nodes)
    return fail(err, 0, "octomap read " + std::to_string(tree->size()) + " nodes, expected " + std::to_string(info.nodes));
  return Status::Success;
}

Status read_octree_file(const std::string& path, std::unique_ptr<octomap::OcTree>& tree, ParseError& err) {
  err = ParseError{};
  std::ifstream f(path, std::ios::in | std::ios::binary);
  if (!f) return fail(err, 0, "cannot open '" + path + "'", Status::InvalidArgument);
  std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (f.bad()) return fail(err, 0, "cannot read '" + path + "'", Status::InvalidArgument);
  return read_octree_buffer(bytes.data(), bytes.size(), tree, err);
}

Status project_octree(const octomap::OcTree& tree, const OctomapProjection& p, Grid& out, ParseError& err) {
  err = ParseError{};
  // 1. Parameters and the x-y footprint of the tree's bounding box.
  if (!std::isfinite(p.z_min_m) || !std::isfinite(p.z_max_m) || p.z_min_m > p.z_max_m)
    return fail(err, 0, "need finite z_min <= z_max", Status::InvalidArgument);
  if (!(p.resolution_m >= 0.0) || !std::isfinite(p.resolution_m))
    return fail(err, 0, "resolution must be positive (or 0 for the tree's)", Status::InvalidArgument);
  const double res = p.resolution_m > 0.0 ? p.resolution_m : tree.getResolution();
  if (!std::isfinite(res) || !(res > 0.0)) return fail(err, 0, "resolution must be a positive number", Status::InvalidArgument);
  if (tree.size() == 0) return fail(err, 0, "the tree is empty (no leaves)", Status::InvalidArgument);
  double min_x, min_y, min_z, max_x, max_y, max_z;
  tree.getMetricMin(min_x, min_y, min_z);
  tree.getMetricMax(max_x, max_y, max_z);
  const double cw = std::ceil((max_x - min_x) / res - 1e-6), ch = std::ceil((max_y - min_y) / res - 1e-6);
  if (!(cw >= 1.0) || !(ch >= 1.0) || cw * ch > 2.0e8)
    return fail(err, 0, "projected grid would be " + std::to_string(cw) + " x " + std::to_string(ch) + " cells (too large: raise resolution)",
                Status::InvalidArgument);
  const int w = static_cast<int>(cw), h = static_cast<int>(ch);
  std::vector<std::uint8_t> occ(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0), fre(occ.size(), 0);
  // 2. Every leaf in the band marks the cells its square overlaps (kTol absorbs float coordinates).
  constexpr double kTol = 1e-3;  // cells
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const double s = it.getSize(), half = 0.5 * s;
    const double z = it.getZ();
    if (z - half > p.z_max_m || z + half <= p.z_min_m) continue;
    const double x = it.getX(), y = it.getY();
    int x0 = static_cast<int>(std::floor((x - half - min_x) / res + kTol));
    int x1 = static_cast<int>(std::ceil((x + half - min_x) / res - kTol)) - 1;
    int y0 = static_cast<int>(std::floor((y - half - min_y) / res + kTol));
    int y1 = static_cast<int>(std::ceil((y + half - min_y) / res - kTol)) - 1;
    x0 = x0 < 0 ? 0 : x0;
    y0 = y0 < 0 ? 0 : y0;
    x1 = x1 >= w ? w - 1 : x1;
    y1 = y1 >= h ? h - 1 : y1;
    std::vector<std::uint8_t>& dst = tree.isNodeOccupied(*it) ? occ : fre;
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx) dst[static_cast<std::size_t>(cy) * static_cast<std::size_t>(w) + static_cast<std::size_t>(cx)] = 1;
  }
  // 3. Occupied wins over free; cells with neither follow the unknown policy.
  const std::uint8_t unknown_state =
      p.unknown == UnknownPolicy::Free ? kFree : (p.unknown == UnknownPolicy::Unknown ? kUnknown : kOccupied);
  Grid g(w, h, res, Point2{min_x, min_y}, 0.0, kFree);
  std::uint8_t* cells = g.mutable_data();
  for (std::size_t i = 0; i < occ.size(); ++i) cells[i] = occ[i] ? kOccupied : (fre[i] ? kFree : unknown_state);
  g.touch();
  out = std::move(g);
  return Status::Success;
}

Status load_octomap_grid(const std::string& path, const OctomapProjection& params, Grid& out, ParseError& err) {
  std::unique_ptr<octomap::OcTree> tree;
  const Status st = read_octree_file(path, tree, err);
  if (st != Status::Success) return st;
  return project_octree(*tree, params, out, err);
}

std::vector<OctreeLeaf> octree_leaves(const octomap::OcTree& tree) {
  std::vector<OctreeLeaf> out;
  out.reserve(tree.getNumLeafNodes());
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
    out.push_back(OctreeLeaf{it.getX(), it.getY(), it.getZ(), it.getSize(), tree.isNodeOccupied(*it)});
  return out;
}

}  // namespace gridnav
