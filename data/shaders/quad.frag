// Full-screen quad: shows the evaluated, already tone-mapped image texel for pixel (the CPU applies
// the Previewer's sRGB tone map, so the window shows exactly what the offline PNG holds).
#version 330 core

in vec2 texCoord;
uniform sampler2D uImage;
out vec4 outColor;

void main() { outColor = vec4(texture(uImage, texCoord).rgb, 1.0); }
