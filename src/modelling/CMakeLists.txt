add_library(airclay_modelling STATIC
  boolean.cpp
  coplanar_contact.cpp
  curvature.cpp
  cut_out.cpp
  exact_predicates.cpp
  mesh_intersection.cpp
  local_normals.cpp
  magnet.cpp
  patch_transform.cpp
  subdivision.cpp
  vertex_selection.cpp)
target_link_libraries(airclay_modelling PUBLIC airclay_core PRIVATE CGAL::CGAL OpenSubdiv::osdCPU)
