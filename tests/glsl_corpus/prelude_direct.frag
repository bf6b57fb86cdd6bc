// expect: valid
#version 120
// The prelude's names read directly: cubeMap, texDiffuse, colSpecular.
uniform vec3 worldCam;
varying vec3 fPos;
varying vec3 fN;
varying vec2 fUV;

void main() {
    vec3 R = reflect(normalize(fPos - worldCam), normalize(fN));
    vec4 env = textureCube(cubeMap, R);
    vec4 kd = texture2D(texDiffuse, fUV);
    gl_FragColor = vec4(0.5 * env.rgb + 0.3 * kd.rgb + 0.2 * colSpecular.rgb, 1.0);
}
