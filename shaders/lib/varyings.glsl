// The lab's flat shading: the `flat` qualifier turns interpolation off, so the whole triangle takes
// the value of its provoking vertex, which WebGL2 fixes as the LAST vertex of the triangle.
#if FLAT
#define SHADED_COLOR flat
#else
#define SHADED_COLOR smooth
#endif
