// expect: valid
#version 120
varying vec3 fPos;
varying vec3 fN;
varying vec2 fUV;

void main() {
    gl_FragColor = vec4(getDiffuseColor(fUV).rgb * (0.5 + 0.5 * normalize(fN).y), 1.0);
}
