#include "modelling/sketch/free_nodes.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace airclay {
namespace {

using Adjacency = std::vector<std::vector<int>>;  // the curves at each node

Adjacency curves_at_nodes(const CurveNetwork& network) {
  Adjacency out(network.nodes().size());
  for (std::size_t c = 0; c < network.curves().size(); ++c) {
    out[std::size_t(network.curves()[c].from)].push_back(int(c));
    if (network.curves()[c].to != network.curves()[c].from) out[std::size_t(network.curves()[c].to)].push_back(int(c));
  }
  return out;
}

// Node n with the curves `at` it.
bool is_free(const CurveNetwork& network, const std::vector<int>& at, int n, double snap) {
  if (at.size() != 2) return false;
  const NetworkCurve &a = network.curve(at[0]), &b = network.curve(at[1]);
  if (a.from == a.to || b.from == b.to || a.sharp != b.sharp) return false;
  if (glm::length(network.node_axis(n)) > 0) return false;
  if (const auto& plane = network.symmetry()) {
    if (std::abs(glm::dot(network.nodes()[std::size_t(n)] - plane->point, plane->normal)) < snap) return false;
  }
  return runs_on(a, b, n);
}

// Curves from node `from` on through free nodes, in order, with the node they reach.
struct Chain {
  int from = -1, to = -1;
  std::vector<int> curves;
  std::vector<bool> forward;  // curve runs from the chain's start toward its end
  std::vector<int> free;      // the free nodes between, in order
  bool cycle = false;         // free nodes all round (`free` holds them): nothing to place them by
};

Chain walk(const CurveNetwork& network, const Adjacency& adjacency, const std::vector<bool>& free, int start_free) {
  // Back from the free node to a node that is not, then forward to the next.
  int node = start_free, came = adjacency[std::size_t(start_free)][0];
  std::vector<int> passed;
  for (std::size_t steps = 0; free[std::size_t(node)]; ++steps) {
    if ((node == start_free && steps > 0) || steps > network.curves().size()) return Chain{.free = passed, .cycle = true};
    passed.push_back(node);
    const NetworkCurve& c = network.curve(came);
    node = c.from == node ? c.to : c.from;
    if (!free[std::size_t(node)]) break;
    const std::vector<int>& at = adjacency[std::size_t(node)];
    came = at[0] == came ? at[1] : at[0];
  }
  Chain chain;
  chain.from = node;
  int curve = came;
  while (true) {
    const NetworkCurve& c = network.curve(curve);
    const bool forward = c.from == node;
    chain.curves.push_back(curve);
    chain.forward.push_back(forward);
    node = forward ? c.to : c.from;
    if (!free[std::size_t(node)]) break;
    chain.free.push_back(node);
    const std::vector<int>& at = adjacency[std::size_t(node)];
    curve = at[0] == curve ? at[1] : at[0];
  }
  chain.to = node;
  return chain;
}

double chain_length(const CurveNetwork& network, const Chain& chain) {
  double length = 0;
  for (int c : chain.curves) length += network.length(c);
  return length;
}

// One step toward the chain's free nodes at `targets` (mm along it): a split where a target has
// no node yet, else a free node at no target dissolved. False when they are all in place.
bool place_free_nodes(CurveNetwork& network, const Chain& chain, const std::vector<double>& targets) {
  std::vector<double> at;  // the free nodes' places along the chain
  double along = 0;
  for (std::size_t k = 0; k + 1 < chain.curves.size(); ++k) at.push_back(along += network.length(chain.curves[k]));
  constexpr double kSamePlace = 1e-6;
  auto has_node = [&](double t) { return std::any_of(at.begin(), at.end(), [&](double a) { return std::abs(a - t) < kSamePlace; }); };
  for (double t : targets) {
    if (has_node(t)) continue;
    double before = 0;
    for (std::size_t k = 0; k < chain.curves.size(); ++k) {
      const double length = network.length(chain.curves[k]);
      if (t < before + length || k + 1 == chain.curves.size()) {
        const double local = std::clamp(chain.forward[k] ? t - before : before + length - t, 0.0, length);
        network.split_curve(chain.curves[k], local);
        return true;
      }
      before += length;
    }
  }
  for (std::size_t k = 0; k < chain.free.size(); ++k) {
    if (std::any_of(targets.begin(), targets.end(), [&](double t) { return std::abs(at[k] - t) < kSamePlace; })) continue;
    if (network.dissolve_node(chain.free[k])) return true;
  }
  return false;
}

}  // namespace

bool is_free_node(const CurveNetwork& network, int n, double snap_mm) {
  return is_free(network, network.curves_at(n), n, snap_mm);
}

void settle_free_nodes(CurveNetwork& network, double snap_mm) {
  // Each change moves indices: find the chains again after each, a bounded number of times.
  for (std::size_t round = 0; round < 4 * network.curves().size() + 8; ++round) {
    const Adjacency adjacency = curves_at_nodes(network);
    std::vector<bool> free(network.nodes().size());
    for (std::size_t n = 0; n < free.size(); ++n) free[n] = is_free(network, adjacency[n], int(n), snap_mm);
    std::vector<Chain> chains;
    std::vector<bool> seen(free.size());
    for (std::size_t n = 0; n < free.size(); ++n) {
      if (!free[n] || seen[n]) continue;
      Chain chain = walk(network, adjacency, free, int(n));
      for (int f : chain.free) seen[std::size_t(f)] = true;
      if (!chain.cycle) chains.push_back(std::move(chain));
    }
    // How many curves or chains join each pair of nodes (a plain curve counts once).
    std::map<std::pair<int, int>, int> joining;
    auto key = [](int a, int b) { return std::pair{std::min(a, b), std::max(a, b)}; };
    for (const NetworkCurve& c : network.curves())
      if (!free[std::size_t(c.from)] && !free[std::size_t(c.to)]) ++joining[key(c.from, c.to)];
    for (const Chain& chain : chains) ++joining[key(chain.from, chain.to)];
    bool changed = false;
    for (const Chain& chain : chains) {
      const double length = chain_length(network, chain);
      std::vector<double> targets;
      if (chain.from == chain.to) targets = {length / 3, 2 * length / 3};
      else if (joining[key(chain.from, chain.to)] > 1) targets = {length / 2};
      if ((changed = place_free_nodes(network, chain, targets))) break;
    }
    if (!changed) return;
  }
}

}  // namespace airclay
