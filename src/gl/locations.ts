/** Attribute locations, the same numbers as the `layout(location = N)` of shaders/lib/attributes.glsl. */
export const POSITION_LOCATION = 0;
export const NORMAL_LOCATION = 1;
export const COLOR_LOCATION = 2;
