// A line as a screen-space quad, so that its width is exact in device pixels (WebGL has no wide
// lines): two triangles over four corners, 0 = (a, left), 1 = (a, right), 2 = (b, left),
// 3 = (b, right), reaching half a width past each end so that lines meet at their corners.

// which corner vertex k (0..5) of a quad's two triangles is
int lineQuadCorner(int k) {
  int ids[6] = int[6](0, 1, 2, 2, 1, 3);
  return ids[k];
}

#include "lib/line-nudge.glsl"

// corner c of the quad of the line from clip-space pa to pb, `width` device pixels wide in a
// viewport of `viewport` device pixels
vec4 lineCorner(vec4 pa, vec4 pb, int c, vec2 viewport, float width) {
  vec2 sa = pa.xy / pa.w * viewport * 0.5;
  vec2 sb = pb.xy / pb.w * viewport * 0.5;
  vec2 d = sb - sa;
  vec2 dir = dot(d, d) > 1e-12 ? normalize(d) : vec2(1.0, 0.0);
  vec2 across = vec2(-dir.y, dir.x);
  vec4 p = c < 2 ? pa : pb;
  vec2 offset = (across * ((c % 2 == 0) ? -1.0 : 1.0) + dir * (c < 2 ? -1.0 : 1.0)) * (width * 0.5) + LINE_NUDGE;
  p.xy += offset / (viewport * 0.5) * p.w;
  return p;
}
