#include "modelling/opensubdiv_refiner.hpp"

#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

namespace airclay {

std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> catmark_refiner(const CatmarkTopology& t) {
  namespace Far = OpenSubdiv::Far;
  namespace Sdc = OpenSubdiv::Sdc;
  const std::vector<float> weights(t.crease_pairs.size() / 2, Sdc::Crease::SHARPNESS_INFINITE);
  Far::TopologyDescriptor desc;
  desc.numVertices = t.vertices;
  desc.numFaces = int(t.per_face.size());
  desc.numVertsPerFace = t.per_face.data();
  desc.vertIndicesPerFace = t.indices.data();
  desc.numCreases = int(weights.size());
  desc.creaseVertexIndexPairs = t.crease_pairs.data();
  desc.creaseWeights = weights.data();
  Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(t.corners_sharp ? Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER : Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  return std::unique_ptr<Far::TopologyRefiner>(Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, sdc)));
}

}  // namespace airclay
