#version 450
// Shaded polygon faces: positions in object space, one normal per face (flat shading keeps the
// polygon structure visible).
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(push_constant) uniform Push {
  mat4 mvp;
  vec4 normal_col0;  // columns of the object-to-view normal matrix; col0.w: selection highlight
  vec4 normal_col1;
  vec4 normal_col2;
  vec4 color;
} pc;

layout(location = 0) out vec3 view_normal;

void main() {
  mat3 normal_matrix = mat3(pc.normal_col0.xyz, pc.normal_col1.xyz, pc.normal_col2.xyz);
  view_normal = normal_matrix * in_normal;
  gl_Position = pc.mvp * vec4(in_position, 1.0);
}
