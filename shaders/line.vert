#version 450
// Lines and points in one colour: polygon outlines, vertex points and the ground grid.
layout(location = 0) in vec3 in_position;

layout(push_constant) uniform Push {
  mat4 mvp;
  vec4 color;
  vec4 params;  // x: point size in pixels
} pc;

void main() {
  gl_Position = pc.mvp * vec4(in_position, 1.0);
  gl_PointSize = pc.params.x;
}
