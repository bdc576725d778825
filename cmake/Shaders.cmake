# Compiles GLSL to SPIR-V with glslangValidator at build time and embeds the words in a C++ header,
# so the executables carry their shaders and need no path at run time.
function(airclay_add_shaders target)
  set(generated_headers)
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/shaders)
  file(MAKE_DIRECTORY ${out_dir})
  foreach(src ${ARGN})
    get_filename_component(name ${src} NAME)
    string(REPLACE "." "_" var ${name})
    set(header ${out_dir}/${name}.h)
    add_custom_command(
      OUTPUT ${header}
      COMMAND ${Vulkan_GLSLANG_VALIDATOR_EXECUTABLE} --target-env vulkan1.3 -V --vn ${var} -o ${header}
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
