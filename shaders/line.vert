#version 450
// Lines and points in one colour: polygon outlines, vertex points, the ground grid and cues.
#ifdef AIRCLAY_MULTIVIEW
#extension GL_EXT_multiview : require
#define VIEW gl_ViewIndex
#else
#define VIEW 0
#endif

layout(location = 0) in vec3 in_position;

layout(set = 0, binding = 0) uniform Views {
  mat4 view_projection[2];
  vec4 light[2];
  vec4 half_vector[2];
} views;

layout(push_constant) uniform Push {
  mat4 model;
  vec4 color;
  vec4 params;  // x: point size in pixels
} pc;

void main() {
  gl_Position = views.view_projection[VIEW] * pc.model * vec4(in_position, 1.0);
  gl_PointSize = pc.params.x;
}
