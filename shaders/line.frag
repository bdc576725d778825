#version 450
layout(push_constant) uniform Push {
  mat4 model;
  vec4 color;
  vec4 params;
} pc;

layout(location = 0) out vec4 out_color;

void main() { out_color = pc.color; }
