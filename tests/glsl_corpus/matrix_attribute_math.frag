// expect: valid
#version 120
// Matrix inverse by hand, matrix comparisons, vector relational functions.
uniform mat3 mWorldIT;
varying vec3 fN;
varying vec2 fUV;

void main() {
    mat3 m = mWorldIT;
    mat3 mt = transpose(m);
    bool same = (m == mt);
    vec3 n = normalize(m * fN);
    bvec3 pos = greaterThanEqual(n, vec3(0.0));
    vec3 col = vec3(pos) * 0.5 + (same ? 0.25 : 0.0);
    gl_FragColor = vec4(col + vec3(notEqual(fUV, fUV), 0.0), 1.0);
}
