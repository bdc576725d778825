// What the subdivision of meshes and of sketched curve networks share with OpenSubdiv: a vertex as
// its primvar refiner wants it (double precision) and a Catmull-Clark refiner for a face list with
// infinitely sharp crease edges.
#pragma once

#include <opensubdiv/far/topologyRefiner.h>

#include <memory>
#include <vector>

namespace airclay {

struct OsdPoint {
  double p[3];
  void Clear() { p[0] = p[1] = p[2] = 0; }
  void AddWithWeight(const OsdPoint& other, double w) {
    for (int k = 0; k < 3; ++k) p[k] += w * other.p[k];
  }
};

struct CatmarkTopology {
  int vertices = 0;
  std::vector<int> per_face;      // corners of each face
  std::vector<int> indices;       // the faces' corners, face after face
  std::vector<int> crease_pairs;  // two vertices per infinitely sharp edge
  bool corners_sharp = false;     // border corners stay put (else only the border edges are kept)
};

// Null when OpenSubdiv refuses the topology.
std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> catmark_refiner(const CatmarkTopology& topology);

}  // namespace airclay
