// expect: valid
#version 120
centroid varying vec2 fUV;
varying vec3 fPos;
varying vec3 fN;

void main() {
    vec4 c = texture2D(texDiffuse, fUV, 0.5);
    gl_FragColor = vec4(c.rgb * 0.5 + 0.5 * normalize(fN), 1.0);
}
