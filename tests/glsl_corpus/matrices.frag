// expect: valid
#version 120
// Matrix arithmetic: constructors, transpose, outer product, non-square types, vec * mat.
uniform mat4 mView;
varying vec3 fN;
varying vec2 fUV;

void main() {
    mat3 r = mat3(mView);
    vec3 n = normalize(fN) * r;
    mat2 m = mat2(fUV, fUV.yx);
    mat2 t = transpose(m) * 0.5;
    mat3x2 q = mat3x2(1.0);
    vec2 z = q * vec3(0.1, 0.2, 0.3);
    mat3 o = outerProduct(n, n);
    gl_FragColor = vec4(abs(n) * 0.5 + vec3(t[0][1], z) * 0.25 + o[0] * 0.01, 1.0);
}
