#version 450
// A headlight: the light moves with the eye (a little above and to the left of it, so faces square to
// the view still differ from their neighbours). Two-sided, so open meshes and inside faces read right.
layout(location = 0) in vec3 view_normal;

layout(push_constant) uniform Push {
  mat4 mvp;
  vec4 normal_col0;
  vec4 normal_col1;
  vec4 normal_col2;
  vec4 color;
} pc;

layout(location = 0) out vec4 out_color;

void main() {
  vec3 n = normalize(view_normal);
  const vec3 light = normalize(vec3(-0.35, 0.45, 1.0));
  float lambert = abs(dot(n, light));
  vec3 half_vector = normalize(light + vec3(0.0, 0.0, 1.0));
  float specular = pow(abs(dot(n, half_vector)), 48.0) * 0.12;
  vec3 base = pc.color.rgb;
  float highlight = pc.normal_col0.w;
  base = mix(base, vec3(1.0, 0.55, 0.1), 0.5 * highlight);
  vec3 lit = base * (0.14 + 0.76 * lambert) + vec3(specular);
  out_color = vec4(lit, 1.0);
}
