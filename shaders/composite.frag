#version 450
// Composes the two eye images (binding 0 left, 1 right) into the output mode.
// Colours are linear here: the eye images and the target are sRGB formats, decoded and encoded by the
// hardware, so the anaglyph matrices apply in linear colour as Dubois defines them.
layout(set = 0, binding = 0) uniform sampler2D left_eye;
layout(set = 0, binding = 1) uniform sampler2D right_eye;

layout(push_constant) uniform Push {
  ivec4 mode;    // x: mode (see render/output_mode.hpp), y: swap eyes, z: eye width, w: eye height
  ivec4 output_size;  // x, y: output size in pixels
} pc;

layout(location = 0) out vec4 out_color;

const int kAnaglyphRedBlue = 1;
const int kAnaglyphRedCyan = 2;
const int kAnaglyphDubois = 3;
const int kSideBySideFull = 4;
const int kSideBySideHalf = 5;
const int kTopBottom = 6;
const int kInterlaced = 7;

vec3 eye_texel(int eye, ivec2 p) {
  p = clamp(p, ivec2(0), ivec2(pc.mode.z - 1, pc.mode.w - 1));
  return eye == 0 ? texelFetch(left_eye, p, 0).rgb : texelFetch(right_eye, p, 0).rgb;
}

float luminance(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int mode = pc.mode.x;
  int first = pc.mode.y != 0 ? 1 : 0;  // the eye shown in the left (top, even-row) place
  vec3 c;
  if (mode == kAnaglyphRedBlue) {
    c = vec3(luminance(eye_texel(0, p)), 0.0, luminance(eye_texel(1, p)));
  } else if (mode == kAnaglyphRedCyan) {
    vec3 r = eye_texel(1, p);
    c = vec3(luminance(eye_texel(0, p)), r.g, r.b);  // half-colour: less retinal rivalry than full colour
  } else if (mode == kAnaglyphDubois) {
    // Dubois' least-squares red-cyan matrices (2001), rows are output R, G, B.
    const mat3 left = transpose(mat3(0.437, 0.449, 0.164, -0.062, -0.062, -0.024, -0.048, -0.050, -0.017));
    const mat3 right = transpose(mat3(-0.011, -0.032, -0.007, 0.377, 0.761, 0.009, -0.026, -0.093, 1.234));
    c = clamp(left * eye_texel(0, p) + right * eye_texel(1, p), 0.0, 1.0);
  } else if (mode == kSideBySideFull || mode == kSideBySideHalf) {
    int half_width = pc.output_size.x / 2;
    int side = p.x < half_width ? 0 : 1;
    c = eye_texel(side == 0 ? first : 1 - first, ivec2(p.x - side * half_width, p.y));
  } else if (mode == kTopBottom) {
    int half_height = pc.output_size.y / 2;
    int side = p.y < half_height ? 0 : 1;
    c = eye_texel(side == 0 ? first : 1 - first, ivec2(p.x, p.y - side * half_height));
  } else if (mode == kInterlaced) {
    int row = p.y & 1;
    c = eye_texel(row == 0 ? first : 1 - first, p);
  } else {
    c = eye_texel(0, p);
  }
  out_color = vec4(c, 1.0);
}
