// expect: invalid
#version 120
uniform mat4 mViewProjection;
in vec3 vPosition;
varying vec3 fPos;
varying vec3 fN;
varying vec2 fUV;
void main() {
    gl_Position = mViewProjection * vec4(vPosition, 1.0);
    fPos = vPosition; fN = vPosition; fUV = vPosition.xy;
}
