// What each stage computes, and so which varyings a variant passes (each one costs interpolation
// set-up per triangle, which counts on meshes of a million small triangles).
#define VERTEX_LIGHTING (GOURAUD || FLAT)
#define FRAGMENT_LIGHTING (!(GOURAUD || FLAT || UNLIT))
#define NEEDS_WORLD_POS (FACET) // its normal from the position's derivatives (e comes from the pixel: lib/eye.glsl)
#define NEEDS_NORMAL ((FRAGMENT_LIGHTING || DEBUG_NORMAL) && !FACET)
#define NEEDS_VERTEX_COLOR (FRAGMENT_LIGHTING && VERTEX_COLOR)
#define NEEDS_COLOR (VERTEX_LIGHTING || (UNLIT && (VERTEX_COLOR || COLOR_NORMAL)))
// two-sided lighting per vertex, as OpenGL's: the colour of the face's back too, which a face seen
// from behind shows (the fragment stage picks one of the two by gl_FrontFacing)
#define NEEDS_BACK_COLOR (VERTEX_LIGHTING && TWO_SIDED)

// The lab's flat shading: the `flat` qualifier turns interpolation off, so the whole triangle takes
// the value of its provoking vertex, which WebGL2 fixes as the LAST vertex of the triangle.
#if FLAT
#define SHADED_COLOR flat
#else
#define SHADED_COLOR smooth
#endif
