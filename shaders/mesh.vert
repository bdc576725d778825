#version 450
// Shaded polygon faces: positions in object space, one normal per face (flat shading keeps the
// polygon structure visible). Views (one, or both eyes with multiview) come from a uniform buffer.
#ifdef AIRCLAY_MULTIVIEW
#extension GL_EXT_multiview : require
#define VIEW gl_ViewIndex
#else
#define VIEW 0
#endif

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec3 in_color;  // a colour map's colour (used when normal_col1.w is 1)

layout(set = 0, binding = 0) uniform Views {
  mat4 view_projection[2];
  vec4 light[2];        // world-space direction towards the light (it moves with the eye)
  vec4 half_vector[2];  // world-space half vector between light and view direction
} views;

layout(push_constant) uniform Push {
  mat4 model;
  vec4 normal_col0;  // columns of the object-to-world normal matrix; col0.w: selection highlight
  vec4 normal_col1;
  vec4 normal_col2;
  vec4 color;
} pc;

layout(location = 0) out vec3 world_normal;
layout(location = 1) flat out int view_index;
layout(location = 2) out vec3 vertex_color;

void main() {
  mat3 normal_matrix = mat3(pc.normal_col0.xyz, pc.normal_col1.xyz, pc.normal_col2.xyz);
  world_normal = normal_matrix * in_normal;
  view_index = VIEW;
  vertex_color = in_color;
  gl_Position = views.view_projection[VIEW] * pc.model * vec4(in_position, 1.0);
}
