#version 450
// A headlight: the light moves with the eye (a little above and to the left of it, so faces square to
// the view still differ from their neighbours). Two-sided, so open meshes and inside faces read right.
layout(location = 0) in vec3 world_normal;
layout(location = 1) flat in int view_index;
layout(location = 2) in vec3 vertex_color;

layout(set = 0, binding = 0) uniform Views {
  mat4 view_projection[2];
  vec4 light[2];
  vec4 half_vector[2];
} views;

layout(push_constant) uniform Push {
  mat4 model;
  vec4 normal_col0;
  vec4 normal_col1;
  vec4 normal_col2;
  vec4 color;
} pc;

layout(location = 0) out vec4 out_color;

void main() {
  vec3 n = normalize(world_normal);
  float lambert = abs(dot(n, views.light[view_index].xyz));
  float specular = pow(abs(dot(n, views.half_vector[view_index].xyz)), 48.0) * 0.12;
  vec3 base = pc.normal_col1.w > 0.5 ? vertex_color : pc.color.rgb;  // a colour map, or the object's
  float highlight = pc.normal_col0.w;
  base = mix(base, vec3(1.0, 0.55, 0.1), 0.5 * highlight);
  vec3 lit = base * (0.14 + 0.76 * lambert) + vec3(specular);
  out_color = vec4(lit, 1.0);
}
