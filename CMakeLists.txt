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

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Dependencies)
include(Shaders)

# Vulkan structs are initialised as `VkXxx info{VK_STRUCTURE_TYPE_XXX}`: the rest zero on purpose.
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)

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
