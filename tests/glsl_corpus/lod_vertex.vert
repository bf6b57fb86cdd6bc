// expect: valid
#version 120
#extension GL_ARB_shader_texture_lod : enable
// texture2DLod in the vertex stage (glslang asks for the extension): displacement along the normal.
uniform mat4 mViewProjection;
uniform mat4 mWorld;
uniform mat3 mWorldIT;
uniform float dispMagnitude;
attribute vec3 vPosition;
attribute vec3 vNormal;
attribute vec2 vUV;
varying vec3 fPos;
varying vec3 fN;
varying vec2 fUV;

void main() {
    float h = texture2DLod(texNormal, vUV, 0.0).r;
    vec3 p = vPosition + vNormal * h * dispMagnitude;
    vec4 w = mWorld * vec4(p, 1.0);
    gl_Position = mViewProjection * w;
    fPos = w.xyz;
    fN = mWorldIT * vNormal;
    fUV = vUV;
}
