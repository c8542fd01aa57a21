#include "cycle_c.glsl"
