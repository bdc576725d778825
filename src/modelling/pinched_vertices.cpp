#include "modelling/pinched_vertices.hpp"

#include <numeric>
#include <unordered_map>

namespace airclay {

std::vector<int> split_pinched_vertices(std::vector<std::vector<int>>& faces, int vertex_count) {
  struct Corner {
    int face, slot, prev, next;
  };
  std::vector<std::vector<Corner>> at(vertex_count);
  for (int f = 0; f < int(faces.size()); ++f) {
    const auto& c = faces[f];
    const int n = int(c.size());
    for (int k = 0; k < n; ++k) at[c[k]].push_back({f, k, c[(k + n - 1) % n], c[(k + 1) % n]});
  }
  std::vector<int> copies;
  std::vector<int> parent;
  for (int v = 0; v < vertex_count; ++v) {
    const auto& corners = at[v];
    if (corners.size() < 2) continue;
    // Corners joined where one's outgoing edge is another's incoming one (the same edge, both sides).
    parent.resize(corners.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    std::unordered_map<int, int> by_prev;
    for (int i = 0; i < int(corners.size()); ++i) by_prev.emplace(corners[i].prev, i);
    for (int i = 0; i < int(corners.size()); ++i)
      if (auto it = by_prev.find(corners[i].next); it != by_prev.end()) parent[find(i)] = find(it->second);
    std::unordered_map<int, int> fan_vertex;  // fan root -> the vertex it keeps
    for (int i = 0; i < int(corners.size()); ++i) {
      const int root = find(i);
      auto [it, fresh] = fan_vertex.emplace(root, -1);
      if (fresh) {
        if (fan_vertex.size() == 1) {
          it->second = v;
        } else {
          it->second = vertex_count + int(copies.size());
          copies.push_back(v);
        }
      }
      faces[corners[i].face][corners[i].slot] = it->second;
    }
  }
  return copies;
}

}  // namespace airclay
