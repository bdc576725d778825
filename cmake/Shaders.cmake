# Compiles GLSL to SPIR-V with glslangValidator at build time and embeds the words in a C++ header,
# so the executables carry their shaders and need no path at run time. A source named "file:variant"
# is compiled a second time with -DAIRCLAY_<VARIANT> into the array <file>_<variant> (for example
# "mesh.vert:multiview" gives mesh_vert_multiview, built with -DAIRCLAY_MULTIVIEW).
function(airclay_add_shaders target)
  set(generated_headers)
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/shaders)
  file(MAKE_DIRECTORY ${out_dir})
  foreach(entry ${ARGN})
    string(REPLACE ":" ";" parts ${entry})
    list(GET parts 0 src)
    get_filename_component(name ${src} NAME)
    string(REPLACE "." "_" var ${name})
    set(defines)
    list(LENGTH parts n)
    if(n GREATER 1)
      list(GET parts 1 variant)
      string(TOUPPER ${variant} upper)
      set(defines -DAIRCLAY_${upper}=1)
      set(var ${var}_${variant})
      set(name ${name}.${variant})
    endif()
    set(header ${out_dir}/${name}.h)
    add_custom_command(
      OUTPUT ${header}
      COMMAND ${Vulkan_GLSLANG_VALIDATOR_EXECUTABLE} --target-env vulkan1.3 -V ${defines} --vn ${var} -o ${header}
              ${CMAKE_CURRENT_SOURCE_DIR}/${src}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${src}
      COMMENT "glslang: ${src}"
      VERBATIM)
    list(APPEND generated_headers ${header})
  endforeach()
  add_custom_target(${target}_spirv DEPENDS ${generated_headers})
  add_library(${target} INTERFACE)
  add_dependencies(${target} ${target}_spirv)
  target_include_directories(${target} INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/generated)
endfunction()
