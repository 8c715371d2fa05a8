/**
 * Attribute locations, the same numbers as the `layout(location = N)` of shaders/lib/attributes.glsl
 * (and of shaders/lib/pull.glsl for the corner word of the overlay pass).
 */
export const POSITION_LOCATION = 0;
export const NORMAL_LOCATION = 1;
export const COLOR_LOCATION = 2;
export const CORNER_LOCATION = 3;
/** The direction the animation's wave moves a vertex (its normal but where a crease angle split it). */
export const WAVE_LOCATION = 4;
