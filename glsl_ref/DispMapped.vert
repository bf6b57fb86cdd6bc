#version 120
// Displacement mapping, vertex stage: the height map sits in the normal slot; vertices move
// along the object-space normal by height · dispMagnitude, before the world transform.
//
// DISPLACED_NORMALS (<displacedNormals>true</displacedNormals>, with a height texture): the
// normal is rebuilt from the height map's gradient, as wgsl/DispMapped.wgsl explains and
// computes (same steps, same order).  WGSL reads texels with textureLoad and the size with
// textureDimensions; GLSL 1.20 has neither, so this file samples at texel centres and reads
// the size from normalTextureSize, the one uniform the course framework never had (set by
// a4wgpu for every material: the normal-slot texture's width and height in texels).

uniform mat4 mViewProjection;
uniform mat4 mWorld;
uniform mat3 mWorldIT;
uniform float dispMagnitude;
#ifdef DISPLACED_NORMALS
uniform vec2 normalTextureSize;
#endif

attribute vec4 vPosition;
attribute vec3 vNormal;
attribute vec2 vUV;
#ifdef DISPLACED_NORMALS
attribute vec3 vDPdu;   // the mesh's ∂P/∂u and ∂P/∂v, with their lengths
attribute vec3 vDPdv;
#endif

varying vec3 worldPos;
varying vec3 worldNormal;
varying vec2 uv;

// Height = mean of the map's rgb (the assignment's rule).
float height_at(vec2 uv) {
    return dot(getNormalColor(uv).rgb, vec3(1.0 / 3.0));
}

#ifdef DISPLACED_NORMALS
// The height of one texel (column, row): the filtered lookup at a texel centre returns that
// texel exactly.  Texel coordinates are whole numbers held in floats (exact below 2^24), since
// GLSL 1.20 has neither texelFetch nor integer min/max.
float texel_height(vec2 texel) {
    return height_at((texel + 0.5) / normalTextureSize);
}

// ∂h/∂u (axis (1, 0)) or ∂h/∂v (axis (0, 1)) at a texel centre, per unit of uv: the central
// difference over two texels, one-sided at an edge, 0 along a side one texel long.
float texel_slope(vec2 texel, vec2 axis) {
    vec2 size = normalTextureSize;
    vec2 hi = min(texel + axis, size - 1.0);
    vec2 lo = max(texel - axis, vec2(0.0));
    float span = dot(hi - lo, axis);
    float per_uv = dot(size, axis) / max(span, 1.0);
    return span > 0.0 ? (texel_height(hi) - texel_height(lo)) * per_uv : 0.0;
}

// (h_u, h_v) at uv: texel slopes interpolated with the bilinear weights of clamp-to-edge
// linear filtering (texel coordinate uv·size − ½, clamped to the texel-centre range).
vec2 height_gradient(vec2 uv) {
    vec2 size = normalTextureSize;
    vec2 x = clamp(uv * size - 0.5, vec2(0.0), size - 1.0);
    vec2 t00 = floor(x);
    vec2 t11 = min(t00 + 1.0, size - 1.0);
    vec2 t10 = vec2(t11.x, t00.y);
    vec2 t01 = vec2(t00.x, t11.y);
    vec2 f = x - floor(x);
    vec2 g = vec2(0.0);
    for (int k = 0; k < 2; k++) {
        vec2 axis = vec2(1 - k, k);
        float s0 = mix(texel_slope(t00, axis), texel_slope(t10, axis), f.x);
        float s1 = mix(texel_slope(t01, axis), texel_slope(t11, axis), f.x);
        g[k] = mix(s0, s1, f.y);
    }
    return g;
}

vec3 displaced_normal(vec3 N, vec2 uv, vec3 dPdu, vec3 dPdv) {
    vec2 g = height_gradient(uv) * dispMagnitude;
    vec3 base = cross(dPdu, dPdv);
    vec3 n = cross(dPdu + N * g.x, dPdv + N * g.y);
    vec3 oriented = dot(base, N) < 0.0 ? -n : n;
    // P_u and P_v (nearly) parallel or zero: no frame, keep the mesh normal.
    bool usable = dot(base, base) > 1e-12 * dot(dPdu, dPdu) * dot(dPdv, dPdv);
    return usable && dot(n, n) > 0.0 ? oriented : N;
}
#endif

void main() {
    vec3 p = vPosition.xyz + vNormal * height_at(vUV) * dispMagnitude;
#ifdef DISPLACED_NORMALS
    vec3 n = displaced_normal(vNormal, vUV, vDPdu, vDPdv);
#else
    vec3 n = vNormal;
#endif
    vec4 world = mWorld * vec4(p, 1.0);
    gl_Position = mViewProjection * world;
    worldPos = world.xyz;
    worldNormal = mWorldIT * n;
    uv = vUV;
}
