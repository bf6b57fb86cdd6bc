// expect: valid
#version 120
#extension GL_ARB_shader_texture_lod : enable
// textureCubeLod and texture2D in the vertex stage.
uniform mat4 mViewProjection;
uniform mat4 mWorld;
uniform mat3 mWorldIT;
attribute vec3 vPosition;
attribute vec3 vNormal;
attribute vec2 vUV;
varying vec3 fPos;
varying vec3 fN;
varying vec2 fUV;
varying vec3 envColor;

void main() {
    vec4 w = mWorld * vec4(vPosition, 1.0);
    gl_Position = mViewProjection * w;
    fPos = w.xyz;
    fN = mWorldIT * vNormal;
    fUV = vUV;
    envColor = textureCubeLod(cubeMap, fN, 0.0).rgb + 0.0 * texture2D(texDiffuse, vUV).rgb;
}
