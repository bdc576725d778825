add_library(airclay_modelling STATIC
  boolean.cpp
  contact_intersection.cpp
  coplanar_contact.cpp
  curvature.cpp
  cut_out.cpp
  deformation.cpp
  deformation_quality.cpp
  exact_predicates.cpp
  intersection_pieces.cpp
  laplacian.cpp
  mesh_intersection.cpp
  local_normals.cpp
  magnet.cpp
  patch_transform.cpp
  pinched_vertices.cpp
  self_intersection.cpp
  subdivision.cpp
  vertex_selection.cpp
  sketch/stroke_fit.cpp)
target_link_libraries(airclay_modelling PUBLIC airclay_core Eigen3::Eigen PRIVATE CGAL::CGAL OpenSubdiv::osdCPU)
