// expect: valid
#version 120
// discard, gl_FrontFacing, gl_FragData[0], gl_FragCoord, swizzles on the left side.
varying vec2 fUV;

void main() {
    if (fUV.x < 0.02) discard;
    vec4 c = vec4(0.0);
    c.xz = fUV;
    c.w = 1.0;
    c.y += gl_FrontFacing ? 0.5 : 0.0;
    c.rgb *= 0.5 + 0.5 * fract(gl_FragCoord.x * 0.01);
    gl_FragData[0] = c;
}
