// expect: valid
#version 120
// Prototypes, helpers after main, inout/out parameters, overloads.
varying vec2 fUV;
float brighten(float v);
void split(in vec3 c, out float r, inout float g);

float brighten(vec2 v) { return brighten(v.x) + v.y; }

void main() {
    float r, g = 0.25;
    split(vec3(fUV, 0.5), r, g);
    gl_FragColor = vec4(brighten(r), g, brighten(fUV), 1.0);
}

float brighten(float v) { return min(v * 1.5, 1.0); }
void split(in vec3 c, out float r, inout float g) { r = c.r; g += c.g * 0.5; }
