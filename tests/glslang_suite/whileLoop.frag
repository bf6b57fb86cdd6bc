#version 110

uniform vec4 bigColor;
varying vec4 BaseColor;
uniform float d;

void main()
{
    vec4 color = BaseColor;

    while (color.x < d) {
        color += bigColor;
    }

    while (bool test = color.y < d) {
        color += bigColor;
    }

    gl_FragColor = color;
}
