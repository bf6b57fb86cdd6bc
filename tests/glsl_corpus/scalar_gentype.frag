// expect: valid
#version 120
// Every genType built-in on float.
varying vec3 fN;
varying vec2 fUV;

void main() {
    float x = fUV.x * 0.5 + 0.25;
    float y = fUV.y * 0.5 + 0.25;
    float s = 0.0;
    s += radians(x) + degrees(x) * 0.001 + sin(x) + cos(x) + tan(x);
    s += asin(x) + acos(x) + atan(x) + atan(y, x);
    s += pow(x, y) + exp(x) + log(x) + exp2(x) + log2(x) + sqrt(x) + inversesqrt(x);
    s += abs(-x) + sign(x) + floor(x) + ceil(x) + fract(x) + mod(x, 0.3);
    s += min(x, y) + max(x, y) + clamp(x, 0.1, 0.9) + mix(x, y, 0.5);
    s += step(0.5, x) + smoothstep(0.0, 1.0, x);
    s += length(x) + distance(x, y) + dot(x, y) + normalize(x);
    s += faceforward(x, y, x) + reflect(x, y) + refract(x, y, 0.5);
    mat2 m = matrixCompMult(mat2(x), mat2(y));
    gl_FragColor = vec4(vec3(fract(s) + m[0][0]), 1.0);
}
