// expect: valid
#version 120
// Macros with arguments, #ifdef / #else, #if with arithmetic.
#define SQUARE(x) ((x) * (x))
#define USE_RIM
#define LEVEL 2
varying vec3 fN;
varying vec2 fUV;

void main() {
    vec3 c = getDiffuseColor(fUV).rgb;
#ifdef USE_RIM
    c += vec3(SQUARE(1.0 - abs(normalize(fN).z)));
#else
    c = vec3(0.0);
#endif
#if LEVEL * 2 > 3
    c *= 0.5;
#endif
    gl_FragColor = vec4(c, 1.0);
}
