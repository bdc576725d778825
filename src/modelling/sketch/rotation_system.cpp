#include "modelling/sketch/rotation_system.hpp"

#include <algorithm>
#include <set>

namespace airclay {
namespace {

// Which tried orders a search takes: strictly better ones, or on a plateau also equal ones it has
// not been through before (two concave corners of an L-shaped block come right only by a move that
// gains nothing followed by one that does).
class Acceptance {
 public:
  explicit Acceptance(bool plateau) : plateau_(plateau) {}
  bool takes(const RotationSystem& rotation, long tried, long current) {
    if (tried > current) return true;
    return plateau_ && tried == current && visited_.insert(state(rotation)).second;
  }
  void visit(const RotationSystem& rotation) { visited_.insert(state(rotation)); }

 private:
  // Each node's cyclic order, started at its least end.
  static std::vector<int> state(const RotationSystem& rotation) {
    std::vector<int> out;
    for (const std::vector<NodeEnd>& at : rotation.ends()) {
      std::vector<int> order;
      for (const NodeEnd& e : at) order.push_back(2 * e.curve + (e.at_start ? 0 : 1));
      std::rotate(order.begin(), std::min_element(order.begin(), order.end()), order.end());
      out.insert(out.end(), order.begin(), order.end());
      out.push_back(-1);
    }
    return out;
  }
  bool plateau_;
  std::set<std::vector<int>> visited_;
};

// The score of the faces through these nodes: the whole embedding's score changes by as much as
// this does when only their orders change.
long local_score(const RotationSystem& rotation, const std::vector<int>& nodes) {
  return embedding_score(rotation.trace_through(nodes));
}

// Tries each other cyclic order of one node's ends (the first kept in place); keeps the best.
bool improve_node(RotationSystem& rotation, std::size_t n, std::vector<NetworkFace>& traced) {
  std::vector<NodeEnd>& at = rotation.ends()[n];
  if (at.size() < 3 || at.size() > 6 || rotation.out_of_steps()) return false;
  const std::vector<int> nodes{int(n)};
  const std::vector<NodeEnd> kept = at;
  std::vector<std::size_t> order(at.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::vector<NodeEnd> best = kept;
  long best_score = local_score(rotation, nodes);
  bool better = false;
  while (!rotation.out_of_steps() && std::next_permutation(order.begin() + 1, order.end())) {
    for (std::size_t k = 0; k < order.size(); ++k) at[k] = kept[order[k]];
    if (const long tried = local_score(rotation, nodes); tried > best_score) best_score = tried, best = at, better = true;
  }
  at = best;
  if (better) traced = rotation.trace();
  return better;
}

// A loop's nodes wrong together (a tube's end, signed from far away) come right together: each
// face's nodes turned over at once.
bool improve_face(RotationSystem& rotation, std::vector<NetworkFace>& traced, Acceptance& acceptance) {
  const long current = embedding_score(traced);
  for (const NetworkFace& f : std::vector<NetworkFace>(traced)) {
    if (rotation.out_of_steps()) return false;
    std::vector<int> corners = f.corners;
    std::sort(corners.begin(), corners.end());
    corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
    auto turn_over = [&] {
      for (int n : corners) std::reverse(rotation.ends()[std::size_t(n)].begin(), rotation.ends()[std::size_t(n)].end());
    };
    const long before = local_score(rotation, corners);
    turn_over();
    if (acceptance.takes(rotation, current - before + local_score(rotation, corners), current)) {
      traced = rotation.trace();
      return true;
    }
    turn_over();
  }
  return false;
}

// Two neighbouring nodes wrong together (a tube's curve between two folds): their orders in pairs.
bool improve_pair(RotationSystem& rotation, const CurveNetwork& network, const std::vector<char>& active,
                  std::vector<NetworkFace>& traced, Acceptance& acceptance) {
  auto& ends = rotation.ends();
  const long current = embedding_score(traced);
  for (std::size_t c = 0; c < network.curves().size(); ++c) {
    if (!active[c]) continue;
    if (rotation.out_of_steps()) return false;
    const std::size_t n0 = std::size_t(network.curve(int(c)).from), n1 = std::size_t(network.curve(int(c)).to);
    if (n0 == n1 || ends[n0].size() < 3 || ends[n1].size() < 3 || ends[n0].size() > 5 || ends[n1].size() > 5) continue;
    const std::vector<int> nodes{int(n0), int(n1)};
    const long before = local_score(rotation, nodes);
    const std::vector<NodeEnd> kept0 = ends[n0], kept1 = ends[n1];
    std::vector<std::size_t> o0(kept0.size());
    for (std::size_t k = 0; k < o0.size(); ++k) o0[k] = k;
    do {
      for (std::size_t k = 0; k < o0.size(); ++k) ends[n0][k] = kept0[o0[k]];
      std::vector<std::size_t> o1(kept1.size());
      for (std::size_t k = 0; k < o1.size(); ++k) o1[k] = k;
      do {
        for (std::size_t k = 0; k < o1.size(); ++k) ends[n1][k] = kept1[o1[k]];
        if (acceptance.takes(rotation, current - before + local_score(rotation, nodes), current)) {
          traced = rotation.trace();
          return true;
        }
      } while (std::next_permutation(o1.begin() + 1, o1.end()));
    } while (std::next_permutation(o0.begin() + 1, o0.end()));
    ends[n0] = kept0, ends[n1] = kept1;
  }
  return false;
}

}  // namespace

RotationSystem::RotationSystem(const CurveNetwork& network, const std::vector<char>& active)
    : network_(network), active_(active), ends_(network.nodes().size()) {
  for (std::size_t c = 0; c < network.curves().size(); ++c) {
    if (!active_[c]) continue;
    const NetworkCurve& curve = network.curves()[c];
    ends_[std::size_t(curve.from)].push_back({int(c), true, leaving_direction(curve, true)});
    ends_[std::size_t(curve.to)].push_back({int(c), false, leaving_direction(curve, false)});
  }
}

// Half-edge 2c walks curve c forwards, 2c + 1 backwards.
std::vector<NetworkFace> RotationSystem::trace_from(const std::vector<std::size_t>& starts) const {
  auto end_index = [&](int node, int curve, bool at_start) {
    const auto& at = ends_[std::size_t(node)];
    for (std::size_t k = 0; k < at.size(); ++k)
      if (at[k].curve == curve && at[k].at_start == at_start) return int(k);
    return -1;
  };
  used_.resize(2 * network_.curves().size(), 0);
  std::vector<std::size_t> walked;
  std::vector<NetworkFace> traced;
  for (std::size_t start : starts) {
    if (!active_[start / 2] || used_[start]) continue;
    NetworkFace face;
    for (std::size_t h = start; !used_[h];) {
      used_[h] = 1;
      walked.push_back(h);
      const int c = int(h / 2);
      const bool reversed = h % 2 == 1;
      const NetworkCurve& curve = network_.curve(c);
      face.sides.push_back({c, reversed});
      face.corners.push_back(reversed ? curve.to : curve.from);
      const int node = reversed ? curve.from : curve.to;
      const auto& at = ends_[std::size_t(node)];
      const int k = end_index(node, c, reversed);  // arriving backwards means at the curve's start
      const NodeEnd& next = at[std::size_t((k - 1 + int(at.size())) % int(at.size()))];
      h = 2 * std::size_t(next.curve) + (next.at_start ? 0 : 1);
    }
    traced.push_back(std::move(face));
  }
  for (std::size_t h : walked) used_[h] = 0;
  steps_ += long(walked.size());
  return traced;
}

std::vector<NetworkFace> RotationSystem::trace() const {
  std::vector<std::size_t> all(2 * network_.curves().size());
  for (std::size_t h = 0; h < all.size(); ++h) all[h] = h;
  return trace_from(all);
}

std::vector<NetworkFace> RotationSystem::trace_through(const std::vector<int>& nodes) const {
  std::vector<std::size_t> leaving;
  for (int n : nodes)
    for (const NodeEnd& e : ends_[std::size_t(n)]) leaving.push_back(2 * std::size_t(e.curve) + (e.at_start ? 0 : 1));
  return trace_from(leaving);
}

std::vector<int> RotationSystem::parts(int* count) const {
  const std::size_t node_count = ends_.size();
  std::vector<int> part(node_count, -1);
  int parts = 0;
  for (std::size_t n = 0; n < node_count; ++n) {
    if (ends_[n].empty() || part[n] >= 0) continue;
    std::vector<std::size_t> stack{n};
    part[n] = parts;
    while (!stack.empty()) {
      const std::size_t m = stack.back();
      stack.pop_back();
      for (const NodeEnd& e : ends_[m]) {
        const NetworkCurve& curve = network_.curve(e.curve);
        const std::size_t other = std::size_t(e.at_start ? curve.to : curve.from);
        if (part[other] < 0) part[other] = parts, stack.push_back(other);
      }
    }
    ++parts;
  }
  if (count) *count = parts;
  return part;
}

bool RotationSystem::spheres(const std::vector<NetworkFace>& faces) const {
  int parts = 0;
  const std::vector<int> part = this->parts(&parts);
  long nodes = 0, curves = 0;
  for (int p : part) nodes += p >= 0;
  for (char a : active_) curves += a;
  return nodes - curves + long(faces.size()) == 2L * parts;
}

long embedding_score(const std::vector<NetworkFace>& faces) {
  // Each node stamped with the last face through it (stamps never reused, so never cleared): the
  // search scores every trial, and a scribble's faces run through hundreds of nodes.
  thread_local std::vector<unsigned long> stamp;
  thread_local unsigned long face_stamp = 0;
  long twice = 0;
  for (const NetworkFace& f : faces) {
    ++face_stamp;
    bool repeats = false;
    for (int n : f.corners) {
      if (std::size_t(n) >= stamp.size()) stamp.resize(std::size_t(n) + 1, 0);
      repeats = repeats || stamp[std::size_t(n)] == face_stamp;
      stamp[std::size_t(n)] = face_stamp;
    }
    twice += repeats;
  }
  return long(faces.size()) - 1000 * twice;
}

namespace {

std::vector<NetworkFace> search_orders(RotationSystem& rotation) {
  std::vector<NetworkFace> traced = rotation.trace();
  if (rotation.spheres(traced) && embedding_score(traced) == long(traced.size())) return traced;
  Acceptance strict(false);
  for (int pass = 0; pass < 8; ++pass) {
    bool better = false;
    for (std::size_t n = 0; n < rotation.ends().size(); ++n) better = improve_node(rotation, n, traced) || better;
    if (better) continue;
    if (improve_face(rotation, traced, strict)) continue;
    if (embedding_score(traced) == long(traced.size()) && rotation.spheres(traced)) break;
    if (!improve_pair(rotation, rotation.network(), rotation.active(), traced, strict)) break;
  }
  if (rotation.spheres(traced)) return rotation.trace();
  // Not a sphere: the drawing may have a handle, or two corners are wrong together. Moves that
  // gain nothing are taken for a while (each state once); the search keeps what it had unless one
  // of them leads higher.
  std::vector<std::vector<NodeEnd>> best = rotation.ends();
  long best_score = embedding_score(traced);
  Acceptance plateau(true);
  plateau.visit(rotation);
  const int budget = std::min(64, 2 * int(rotation.ends().size()));
  for (int step = 0; step < budget; ++step) {
    bool better = false;
    for (std::size_t n = 0; n < rotation.ends().size(); ++n) better = improve_node(rotation, n, traced) || better;
    if (better || improve_face(rotation, traced, strict) || improve_pair(rotation, rotation.network(), rotation.active(), traced, strict)) {
      // The first orders to reach a new height are kept: level moves after them could wander.
      if (embedding_score(traced) > best_score) best = rotation.ends(), best_score = embedding_score(traced);
      if (rotation.spheres(traced) && embedding_score(traced) == long(traced.size())) break;
      continue;
    }
    if (!improve_pair(rotation, rotation.network(), rotation.active(), traced, plateau) && !improve_face(rotation, traced, plateau)) break;
  }
  rotation.ends() = best;
  return rotation.trace();
}


}  // namespace

std::vector<NetworkFace> search_embedding(RotationSystem& rotation, bool* stopped) {
  std::vector<NetworkFace> faces = search_orders(rotation);
  if (stopped) *stopped = rotation.out_of_steps();
  return faces;
}

}  // namespace airclay
