// Arrays stored as textures (src/gl/data-texture.ts): element i sits at texel (i mod W, i div W),
// W = 2048 (DATA_TEX_WIDTH there; a unit test checks the two agree). W is a power of two, so the
// address is a mask and a shift: SwiftShader has no vector integer division and would split
// i % W and i / W into one division per lane, for every texel fetched.
const int DATA_TEX_SHIFT = 11;

ivec2 dataTexel(int i) {
  return ivec2(i & ((1 << DATA_TEX_SHIFT) - 1), i >> DATA_TEX_SHIFT);
}
