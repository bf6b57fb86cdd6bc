// expect: valid
#version 120
// invariant, centroid, gl_PointSize, const globals, a struct with an array member.
uniform mat4 mViewProjection;
uniform mat4 mWorld;
uniform mat3 mWorldIT;
attribute vec3 vPosition;
attribute vec3 vNormal;
attribute vec2 vUV;
invariant gl_Position;
centroid varying vec2 fUV;
varying vec3 fPos;
varying vec3 fN;
const vec3 OFFSET = vec3(0.0, 0.0, 0.0);
struct Frame { vec3 axes[3]; float scale; };

void main() {
    Frame f;
    f.axes[0] = vec3(1.0, 0.0, 0.0);
    f.axes[1] = vec3(0.0, 1.0, 0.0);
    f.axes[2] = vec3(0.0, 0.0, 1.0);
    f.scale = 1.0;
    vec3 p = f.scale * (vPosition.x * f.axes[0] + vPosition.y * f.axes[1] + vPosition.z * f.axes[2]);
    vec4 w = mWorld * vec4(p + OFFSET, 1.0);
    gl_Position = mViewProjection * w;
    gl_PointSize = 1.0;
    fPos = w.xyz;
    fN = mWorldIT * vNormal;
    fUV = vUV;
}
