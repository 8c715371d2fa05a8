// Depth peeling's composite (src/gl/renderer.ts, drawPeeled): a peeled layer, premultiplied by its
// alpha, put under the layers in front of it; or those layers (premultiplied already) over the image.
uniform highp sampler2D uLayer;
uniform bool uPremultiply;

out vec4 fragColor;

void main() {
  vec4 c = texelFetch(uLayer, ivec2(gl_FragCoord.xy), 0);
  fragColor = uPremultiply ? vec4(c.rgb * c.a, c.a) : c;
}
