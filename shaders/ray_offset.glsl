// ray_offset.glsl: where a secondary ray starts so that it cannot hit the surface it leaves.
//
// Wächter and Binder, "A Fast and Robust Method for Avoiding Self-Intersection", Ray Tracing
// Gems (2019) ch. 6. A hit point carries a rounding error proportional to its magnitude, so a
// fixed-length offset is too small far from the origin and too large near it. This one moves
// each coordinate by a number of units in the last place proportional to the normal (integer
// arithmetic on the float bits), which scales with the coordinate's own precision; near zero,
// where the representable spacing shrinks without bound and the point's error is dominated by
// that of its (larger) operands, it falls back to a small fixed offset.

/// Below this |coordinate| the fixed fallback offset is used.
const float OSGRT_OFFSET_ORIGIN = 1.0 / 32.0;
/// The fallback offset along the normal.
const float OSGRT_OFFSET_FLOAT_SCALE = 1.0 / 65536.0;
/// Units in the last place moved per unit of normal.
const float OSGRT_OFFSET_INT_SCALE = 256.0;

/// p moved off its surface to the side `normal` points to. normal: unit length, pointing to the
/// side the new ray leaves into (for a reflection, the side the incoming ray came from).
vec3 offsetRayOrigin(vec3 p, vec3 normal)
{
    ivec3 ulps = ivec3(OSGRT_OFFSET_INT_SCALE * normal);
    // Adding to the bits of a negative float moves it towards -infinity: flip the step there.
    ivec3 towardsNormal = ivec3(greaterThanEqual(p, vec3(0.0))) * 2 - 1;
    vec3 moved = intBitsToFloat(floatBitsToInt(p) + towardsNormal * ulps);
    vec3 nearZero = p + OSGRT_OFFSET_FLOAT_SCALE * normal;
    return mix(moved, nearZero, lessThan(abs(p), vec3(OSGRT_OFFSET_ORIGIN)));
}
