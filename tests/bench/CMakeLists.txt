find_package(benchmark REQUIRED)

# Benchmarks are built with the tests but run by hand (docs/benchmarks.md gives the commands).
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE airclay_core benchmark::benchmark)
target_compile_definitions(bench_core PRIVATE AIRCLAY_CGAL_DATA="${CGAL_DATA_DIR}")

add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE airclay_render benchmark::benchmark)
target_compile_definitions(bench_render PRIVATE AIRCLAY_CGAL_DATA="${CGAL_DATA_DIR}")
target_include_directories(bench_core PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_include_directories(bench_render PRIVATE ${PROJECT_SOURCE_DIR}/tests)

add_executable(bench_stereo bench_stereo.cpp)
target_link_libraries(bench_stereo PRIVATE airclay_render benchmark::benchmark)
target_include_directories(bench_stereo PRIVATE ${PROJECT_SOURCE_DIR}/tests)

add_executable(bench_input bench_input.cpp)
target_link_libraries(bench_input PRIVATE airclay_interaction benchmark::benchmark)
target_include_directories(bench_input PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_input PRIVATE AIRCLAY_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")

add_executable(bench_pen bench_pen.cpp)
target_link_libraries(bench_pen PRIVATE airclay_input benchmark::benchmark)

# Booleans against CGAL's corefinement (the peer) in one binary.
add_executable(bench_boolean bench_boolean.cpp heap_peak.cpp)
target_link_libraries(bench_boolean PRIVATE airclay_modelling CGAL::CGAL benchmark::benchmark)
target_include_directories(bench_boolean PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# Deformation against CGAL's Surface_mesh_deformation (ARAP) in one binary.
add_executable(bench_deform bench_deform.cpp)
target_link_libraries(bench_deform PRIVATE airclay_modelling OpenMeshTools CGAL::CGAL benchmark::benchmark)
target_include_directories(bench_deform PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_deform PRIVATE AIRCLAY_CGAL_DATA="${CGAL_DATA_DIR}" AIRCLAY_SHARED_DATA="${SHARED_DATA_DIR}")

# The deformation quality table beside CGAL's ARAP (docs/deformation.md), run by hand.
add_executable(deform_table deform_table.cpp)
target_link_libraries(deform_table PRIVATE airclay_modelling airclay_core CGAL::CGAL)
target_include_directories(deform_table PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(deform_table PRIVATE AIRCLAY_CGAL_DATA="${CGAL_DATA_DIR}")

add_executable(bench_sketch bench_sketch.cpp)
target_link_libraries(bench_sketch PRIVATE airclay_interaction benchmark::benchmark)
target_include_directories(bench_sketch PRIVATE ${PROJECT_SOURCE_DIR}/tests)

foreach(bench bench_core bench_render bench_stereo bench_input bench_pen bench_boolean bench_deform bench_sketch)
  target_sources(${bench} PRIVATE memory_policy_init.cpp)
  target_link_libraries(${bench} PRIVATE airclay_core)
endforeach()
