# Every third-party dependency of the design, found once here and linked only by the layer that uses it
# (see docs/architecture.md). All come from Debian 12 packages (scripts/install-deps.sh).
find_package(Threads REQUIRED)
find_package(Vulkan 1.3 REQUIRED COMPONENTS glslangValidator)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
# Debian's OpenSubdiv CMake package names static libraries it does not ship (libosdCPU.a), so
# find_package(OpenSubdiv) fails; find the shared library and headers directly instead.
find_library(OSD_CPU_LIBRARY osdCPU REQUIRED)
find_path(OSD_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
add_library(OpenSubdiv::osdCPU UNKNOWN IMPORTED)
set_target_properties(OpenSubdiv::osdCPU PROPERTIES IMPORTED_LOCATION ${OSD_CPU_LIBRARY}
                                                    INTERFACE_INCLUDE_DIRECTORIES ${OSD_INCLUDE_DIR})
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d videoio)
find_package(nlohmann_json 3.10 REQUIRED)
# tinygltf 2.7 (libtinygltf-dev): glTF 2.0 in and out (core/gltf_io.cpp only). Chosen over assimp: it
# reads and writes glTF exactly as stored (docs/architecture.md, "glTF"); assimp reads the tests' copies.
find_package(TinyGLTF REQUIRED)
# CGAL 5.5 (header-only): exact geometric predicates for the Booleans (modelling/exact_predicates.cpp
# only); its corefinement is the Boolean peer in tests and benchmarks.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(OPENXR REQUIRED IMPORTED_TARGET openxr)

# stb (PNG write and read for renders and golden images), compiled library from libstb-dev.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# OpenMesh's CMake package names its target OpenMeshCore.
if(NOT TARGET OpenMeshCore)
  message(FATAL_ERROR "OpenMesh found but target OpenMeshCore is missing")
endif()
