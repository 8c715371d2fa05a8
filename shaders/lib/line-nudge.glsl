// Every line is moved by the same eighth of a pixel, right and up: the quads of lib/screen-line.glsl
// and the overlay's edges drawn in the surface pass alike, so that both put an edge on the same pixels.
// A line from symmetric geometry often lies on the pixel grid (an edge through the view's centre,
// which is a pixel corner). 1 or 3 pixels wide, its sides then run through a row or column of pixel
// centres. The surface pass's test (distance < half the width) took none of them: a 1-pixel edge
// vanished, a 3-pixel one was 2 wide, and where the derivatives' rounding varied, dots. (Quads get
// one of the two from the rasteriser's tie rule.) Moved off the grid, an edge covers whole pixels,
// as wide as asked. An eighth stays above the rasteriser's snapping (subpixel grids of 1/16 pixel
// or finer) and shows nowhere.
const vec2 LINE_NUDGE = vec2(0.125);
