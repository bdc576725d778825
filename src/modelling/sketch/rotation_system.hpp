// The rotation system of a curve network (network_faces.hpp): at each node the curves leaving it,
// in counter-clockwise order once find_faces has sorted them; its faces are traced by turning, at
// every node, to the curve just clockwise of the one arrived by. And the search for the orders that
// give the drawing's embedding: fewest faces through a node twice, then the most faces (the least
// genus).
#pragma once

#include <vector>

#include "modelling/sketch/curve_network.hpp"
#include "modelling/sketch/network_faces.hpp"

namespace airclay {

struct NodeEnd {
  int curve = -1;
  bool at_start = true;
  glm::dvec3 tangent{0.0};  // unit, leaving the node (along the first 30 % of the curve, 15 mm at most)
};

class RotationSystem {
 public:
  // The ends of the active curves at their nodes, in curve order.
  RotationSystem(const CurveNetwork& network, const std::vector<char>& active);
  std::vector<std::vector<NodeEnd>>& ends() { return ends_; }
  const std::vector<std::vector<NodeEnd>>& ends() const { return ends_; }
  std::vector<NetworkFace> trace() const;
  // The faces through any of these nodes. Changing only their orders changes only these faces
  // (the rest keep their half-edges), so a trial is scored by them alone.
  std::vector<NetworkFace> trace_through(const std::vector<int>& nodes) const;
  // Each node's connected part (-1 for a node without active curves), and how many there are.
  std::vector<int> parts(int* count = nullptr) const;
  // Every connected part a sphere (V - E + F = 2; an open patch's border is one of its faces).
  bool spheres(const std::vector<NetworkFace>& faces) const;
  const CurveNetwork& network() const { return network_; }
  const std::vector<char>& active() const { return active_; }

  // The search's work: half-edges walked by all traces so far, and the most it may walk. The limit
  // bounds the search's time on any drawing (a scribble of a thousand crossing strokes too).
  long steps() const { return steps_; }
  bool out_of_steps() const { return steps_ > step_limit_; }
  void set_step_limit(long limit) { step_limit_ = limit; }
  static constexpr long kDefaultStepLimit = 30'000'000;

 private:
  const CurveNetwork& network_;
  std::vector<char> active_;
  std::vector<std::vector<NodeEnd>> ends_;
  std::vector<NetworkFace> trace_from(const std::vector<std::size_t>& starts) const;
  mutable long steps_ = 0;
  mutable std::vector<char> used_;  // per half-edge, cleared after each trace
  long step_limit_ = kDefaultStepLimit;
};

// Higher is better: each face through a node twice costs 1000, each face counts 1.
long embedding_score(const std::vector<NetworkFace>& faces);

// Unless the traced faces are already simple spheres, changes the orders while the score grows:
// each node's other cyclic orders (up to six ends), a face's nodes turned over together, the orders
// of two nodes joined by a curve together. Returns the faces of the orders it leaves; `stopped`
// says whether it ran out of steps before it was done.
std::vector<NetworkFace> search_embedding(RotationSystem& rotation, bool* stopped = nullptr);

}  // namespace airclay
