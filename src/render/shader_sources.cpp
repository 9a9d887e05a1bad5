#include "shader_sources.hpp"

namespace sinew::render::detail {

// The vertex attributes of every mesh program (the locations of shader_sources.hpp's
// k*Attribute, which the vertex array setup binds), written once for the mesh and crowd shaders.
#define SINEW_MESH_VERTEX_INPUTS                          \
  "layout(location = 0) in vec3 a_position_model;\n"    \
  "layout(location = 1) in vec3 a_normal_model;\n"      \
  "layout(location = 2) in vec2 a_uv;\n"                \
  "layout(location = 3) in uvec4 a_joints;\n"           \
  "layout(location = 4) in vec4 a_weights;\n"

const std::string_view kMeshVertexShader = "#version 330 core\n" SINEW_MESH_VERTEX_INPUTS R"(
uniform mat4 u_world_from_model;
uniform mat4 u_clip_from_world;
uniform bool u_skinned;

#ifdef PALETTE_IN_UNIFORM_BLOCK
layout(std140) uniform Palette { mat4 u_palette[PALETTE_JOINTS]; };
mat4 palette_matrix(uint joint) { return u_palette[joint]; }
#else
uniform samplerBuffer u_palette_texels;  // four RGBA32F texels (columns) per joint
mat4 palette_matrix(uint joint) {
  int first = int(joint) * 4;
  return mat4(texelFetch(u_palette_texels, first), texelFetch(u_palette_texels, first + 1),
              texelFetch(u_palette_texels, first + 2), texelFetch(u_palette_texels, first + 3));
}
#endif

// Morph targets (glTF 2.0 §3.7.2.2), before skinning: the targets of non-zero weight, their
// displacements two RGBA32F texels per vertex and target (position, normal), target-major.
uniform samplerBuffer u_morph_texels;
uniform int u_morph_count;  // 0: no morphing on the GPU for this draw
uniform int u_morph_vertex_count;
uniform int u_morph_target[MORPH_TARGETS];
uniform float u_morph_weight[MORPH_TARGETS];

// Dual-quaternion skinning (docs/render.md, "Dual-quaternion skinning"), the runtime's
// skin_vertices_dqs over the four strongest influences: each palette entry packs the real part
// (column 0, xyzw), the dual part (column 1) and the symmetric stretch (columns 2, 3:
// s00 s01 s02 s11, s12 s22); u_stretch when some joint of the palette is not rigid.
uniform bool u_dual_quaternion;
uniform bool u_stretch;

void dual_quat_skin(inout vec3 p, inout vec3 n) {
  vec4 real = vec4(0.0), dual = vec4(0.0), pivot = vec4(0.0);
  mat3 stretch = mat3(0.0);
  float weight_sum = 0.0;
  bool have_pivot = false;
  for (int i = 0; i < 4; ++i) {
    float w = a_weights[i];
    if (w == 0.0) continue;
    mat4 joint = palette_matrix(a_joints[i]);
    if (!have_pivot) { pivot = joint[0]; have_pivot = true; }
    float signed_w = dot(pivot, joint[0]) < 0.0 ? -w : w;
    real += signed_w * joint[0];
    dual += signed_w * joint[1];
    if (u_stretch) {
      vec4 a = joint[2], b = joint[3];
      stretch += w * mat3(a.x, a.y, a.z, a.y, a.w, b.x, a.z, b.x, b.y);
      weight_sum += w;
    }
  }
  float real_length = length(real);
  if (!(real_length > 0.0)) return;  // no weight: the bind pose
  if (u_stretch && weight_sum != 0.0) {
    mat3 blended = stretch * (1.0 / weight_sum);
    p = blended * p;
    n = blended * n;
  }
  vec3 rv = real.xyz / real_length;
  float rw = real.w / real_length;
  vec3 dv = dual.xyz / real_length;
  float dw = dual.w / real_length;
  vec3 translation = 2.0 * (rw * dv - dw * rv + cross(rv, dv));
  p = p + 2.0 * cross(rv, cross(rv, p) + rw * p) + translation;
  n = n + 2.0 * cross(rv, cross(rv, n) + rw * n);
}

out vec3 v_normal_world;
out vec2 v_uv;
out vec3 v_position_model;  // the skinned position, model space (read back by transform feedback in tests)

void main() {
  vec3 position_bind = a_position_model;
  vec3 normal_bind = a_normal_model;
  for (int i = 0; i < u_morph_count; ++i) {
    int texel = 2 * (u_morph_target[i] * u_morph_vertex_count + gl_VertexID);
    position_bind += u_morph_weight[i] * texelFetch(u_morph_texels, texel).xyz;
    normal_bind += u_morph_weight[i] * texelFetch(u_morph_texels, texel + 1).xyz;
  }
  v_uv = a_uv;
  if (u_skinned && u_dual_quaternion) {
    vec3 position_model = position_bind;
    vec3 normal_model = normal_bind;
    dual_quat_skin(position_model, normal_model);
    v_normal_world = mat3(u_world_from_model) * normal_model;
    v_position_model = position_model;
    gl_Position = u_clip_from_world * (u_world_from_model * vec4(position_model, 1.0));
    return;
  }
  mat4 skin_from_bind = mat4(1.0);
  if (u_skinned) {
    skin_from_bind = a_weights.x * palette_matrix(a_joints.x) +
                     a_weights.y * palette_matrix(a_joints.y) +
                     a_weights.z * palette_matrix(a_joints.z) +
                     a_weights.w * palette_matrix(a_joints.w);
  }
  mat4 world_from_bind = u_world_from_model * skin_from_bind;
  v_normal_world = mat3(world_from_bind) * normal_bind;
  v_position_model = (skin_from_bind * vec4(position_bind, 1.0)).xyz;
  gl_Position = u_clip_from_world * (world_from_bind * vec4(position_bind, 1.0));
}
)";

const std::string_view kMeshFragmentShader = R"(#version 330 core
in vec3 v_normal_world;
in vec2 v_uv;

uniform vec4 u_base_color_factor;  // linear
uniform sampler2D u_base_color_texture;  // sRGB storage, sampled as linear
uniform vec3 u_light_direction_world;  // towards the light, unit length
uniform vec3 u_light_color;
uniform vec3 u_sky_color;
uniform vec3 u_ground_color;

out vec4 o_color;

vec3 srgb_from_linear(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

void main() {
  vec4 base = u_base_color_factor * texture(u_base_color_texture, v_uv);
  vec3 n = v_normal_world;
  float n_length = length(n);
  n = n_length > 1e-8 ? n / n_length : vec3(0.0, 1.0, 0.0);
  if (!gl_FrontFacing) n = -n;
  float diffuse = max(dot(n, u_light_direction_world), 0.0);
  vec3 ambient = mix(u_ground_color, u_sky_color, n.y * 0.5 + 0.5);
  vec3 lit = base.rgb * (ambient + diffuse * u_light_color);
  o_color = vec4(srgb_from_linear(lit), 1.0);
}
)";

const std::string_view kDebugVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position_world;
layout(location = 1) in vec4 a_color;
uniform mat4 u_clip_from_world;
out vec4 g_color;
void main() {
  g_color = a_color;
  gl_Position = u_clip_from_world * vec4(a_position_world, 1.0);
}
)";

// A line segment becomes a quad `u_width_px` wide in screen space. Segments behind the eye are
// dropped; segments crossing the near plane are clipped to it first.
const std::string_view kDebugLineGeometryShader = R"(#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 u_viewport_px;
uniform float u_width_px;
in vec4 g_color[];
out vec4 f_color;
void main() {
  vec4 a = gl_in[0].gl_Position;
  vec4 b = gl_in[1].gl_Position;
  const float near_w = 1e-4;
  if (a.w < near_w && b.w < near_w) return;
  if (a.w < near_w) a = mix(a, b, (near_w - a.w) / (b.w - a.w));
  if (b.w < near_w) b = mix(b, a, (near_w - b.w) / (a.w - b.w));
  vec2 a_px = a.xy / a.w * u_viewport_px * 0.5;
  vec2 b_px = b.xy / b.w * u_viewport_px * 0.5;
  vec2 along = b_px - a_px;
  float along_length = length(along);
  vec2 side = along_length > 1e-6 ? vec2(-along.y, along.x) / along_length : vec2(1.0, 0.0);
  vec2 offset_ndc = side * u_width_px / u_viewport_px;
  f_color = g_color[0]; gl_Position = vec4(a.xy + offset_ndc * a.w, a.zw); EmitVertex();
  f_color = g_color[0]; gl_Position = vec4(a.xy - offset_ndc * a.w, a.zw); EmitVertex();
  f_color = g_color[1]; gl_Position = vec4(b.xy + offset_ndc * b.w, b.zw); EmitVertex();
  f_color = g_color[1]; gl_Position = vec4(b.xy - offset_ndc * b.w, b.zw); EmitVertex();
  EndPrimitive();
}
)";

// A point becomes a square `u_width_px` wide (gl_PointSize has a small limit on some drivers).
const std::string_view kDebugPointGeometryShader = R"(#version 330 core
layout(points) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 u_viewport_px;
uniform float u_width_px;
in vec4 g_color[];
out vec4 f_color;
void main() {
  vec4 p = gl_in[0].gl_Position;
  if (p.w <= 1e-4) return;
  vec2 half_ndc = vec2(u_width_px) / u_viewport_px * p.w;
  f_color = g_color[0]; gl_Position = p + vec4(-half_ndc.x, -half_ndc.y, 0.0, 0.0); EmitVertex();
  f_color = g_color[0]; gl_Position = p + vec4(half_ndc.x, -half_ndc.y, 0.0, 0.0); EmitVertex();
  f_color = g_color[0]; gl_Position = p + vec4(-half_ndc.x, half_ndc.y, 0.0, 0.0); EmitVertex();
  f_color = g_color[0]; gl_Position = p + vec4(half_ndc.x, half_ndc.y, 0.0, 0.0); EmitVertex();
  EndPrimitive();
}
)";

const std::string_view kDebugFragmentShader = R"(#version 330 core
in vec4 f_color;  // linear
out vec4 o_color;
vec3 srgb_from_linear(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
void main() { o_color = vec4(srgb_from_linear(f_color.rgb), f_color.a); }
)";

// The Renderer's skinning without morph targets, its matrices read per instance: world_from_bind
// = world_from_model * palette[joint], premultiplied on the CPU and stored as three rows (the
// bottom row of an affine matrix is 0 0 0 1), so a vertex fetches 12 texels, not 20.
const std::string_view kCrowdVertexShader = "#version 330 core\n" SINEW_MESH_VERTEX_INPUTS R"(
uniform mat4 u_clip_from_world;
// Per instance, u_instance_stride matrices, three RGBA32F texels (rows) each: world_from_model,
// then world_from_model * palette[k] for every skin's palette.
uniform samplerBuffer u_instance_texels;
uniform int u_instance_stride;
uniform int u_palette_offset;  // this mesh's skin's first matrix within an instance; -1: unskinned

out vec3 v_normal_world;
out vec2 v_uv;

void main() {
  int base = gl_InstanceID * u_instance_stride;
  vec4 r0, r1, r2;  // rows of world_from_bind
  if (u_palette_offset >= 0) {
    r0 = vec4(0.0); r1 = vec4(0.0); r2 = vec4(0.0);
    for (int i = 0; i < 4; ++i) {
      int t = 3 * (base + u_palette_offset + int(a_joints[i]));
      float w = a_weights[i];
      r0 += w * texelFetch(u_instance_texels, t);
      r1 += w * texelFetch(u_instance_texels, t + 1);
      r2 += w * texelFetch(u_instance_texels, t + 2);
    }
  } else {
    int t = 3 * base;
    r0 = texelFetch(u_instance_texels, t);
    r1 = texelFetch(u_instance_texels, t + 1);
    r2 = texelFetch(u_instance_texels, t + 2);
  }
  vec4 p = vec4(a_position_model, 1.0);
  vec3 n = a_normal_model;
  v_normal_world = vec3(dot(r0.xyz, n), dot(r1.xyz, n), dot(r2.xyz, n));
  v_uv = a_uv;
  gl_Position = u_clip_from_world * vec4(dot(r0, p), dot(r1, p), dot(r2, p), 1.0);
}
)";

#undef SINEW_MESH_VERTEX_INPUTS

}  // namespace sinew::render::detail
