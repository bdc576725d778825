cmake_minimum_required(VERSION 3.25)
project(airclay VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(AIRCLAY_BUILD_TESTS "Build the unit, render and benchmark tests" ON)
# A sanitizer build (scripts/sanitize): every target compiled and linked with -fsanitize=<list>, e.g.
# "address,undefined" or "thread". With AIRCLAY_FUZZ (clang only) the libraries also carry libFuzzer's
# coverage and tests/fuzz's harnesses are built against them.
set(AIRCLAY_SANITIZE "" CACHE STRING "Sanitizers for every target (-fsanitize=...), empty for none")
option(AIRCLAY_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang, with AIRCLAY_SANITIZE)" OFF)
if(AIRCLAY_SANITIZE)
  add_compile_options(-fsanitize=${AIRCLAY_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${AIRCLAY_SANITIZE})
endif()
if(AIRCLAY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AIRCLAY_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Dependencies)
include(Shaders)

# Vulkan structs are initialised as `VkXxx info{VK_STRUCTURE_TYPE_XXX}`: the rest zero on purpose.
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)
# nlohmann's type errors name the JSON path of the value ("(/objects/0/rotation) type must be ..."), so
# a reader's message says which field was wrong. Set for every target: it changes the json type's layout.
add_compile_definitions(JSON_DIAGNOSTICS=1)
# GCC before 15 warns falsely about the parent pointers JSON_DIAGNOSTICS keeps ("array subscript ...
# partly outside array bounds", nlohmann/json#3808 and #4819: a GCC bug, fixed in 15). Out-of-bounds
# accesses are caught at run time by the AddressSanitizer build instead (scripts/sanitize).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 15)
  add_compile_options(-Wno-array-bounds)
endif()

add_subdirectory(shaders)
add_subdirectory(src/core)
add_subdirectory(src/modelling)
add_subdirectory(src/input)
add_subdirectory(src/scene)
add_subdirectory(src/interaction)
add_subdirectory(src/render)
add_subdirectory(src/app)

if(AIRCLAY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AIRCLAY_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
