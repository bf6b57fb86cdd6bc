// expect: valid
#version 120
// Attributes named freely and bound by their // Sem comments, bitangent included.
uniform mat4 mViewProjection;
uniform mat4 mWorld;
uniform mat3 mWorldIT;

attribute vec3 inPos;    // Sem (POSITION 0)
attribute vec3 inNormal; // sem(normal 0)
attribute vec2 inTex;    // SEM ( TEXCOORD 0 )
attribute vec3 inTan;    // Sem (TANGENT 0)
attribute vec3 inBitan;  // Sem (BINORMAL 0)

varying vec3 fPos;
varying vec3 fN;
varying vec2 fUV;
varying mat3 mTBN;

void main() {
    vec4 w = mWorld * vec4(inPos, 1.0);
    gl_Position = mViewProjection * w;
    fPos = w.xyz;
    fN = normalize(mWorldIT * inNormal);
    fUV = inTex;
    mTBN = mat3(normalize(mWorldIT * inTan), normalize(mWorldIT * inBitan), fN);
}
