// Per-fragment operations live in fragment_ops.h (inline, so the rasterizer's loops inline them).
#include "raster.h"
