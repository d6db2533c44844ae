// bvh_traverse.glsl: the two-level BVH traversal over the packed scene (layout: "osgrt_bvhNodes"
// and "osgrt_instances" in scene_layout.glsl). Included by scene_trace.glsl after RayHit and
// nearestInTriangles(), the one triangle loop it calls at a leaf.
#include "traversal_counters.glsl"
// disable=stack-links (plugin/options/OptionValues.def) compiles the stack of node indices back
// in, for measuring.
#pragma import_defines(OSGRT_DISABLE_STACK_LINKS)

/// Slab test of a box against the ray origin + t direction, t in [0, tMax]; `inverseDirection`
/// is 1 / direction with zero components replaced (osgrt_safeInverse). Returns the entry t, or
/// -1 when the ray misses the box or enters it at or beyond tMax.
float osgrt_slabEntry(vec3 boxMin, vec3 boxMax, vec3 origin, vec3 inverseDirection, float tMax)
{
    vec3 t0 = (boxMin - origin) * inverseDirection;
    vec3 t1 = (boxMax - origin) * inverseDirection;
    vec3 near = min(t0, t1);
    vec3 far = max(t0, t1);
    float enter = max(max(near.x, near.y), max(near.z, 0.0));
    float leave = min(min(far.x, far.y), min(far.z, tMax));
    return (enter <= leave && enter < tMax) ? enter : -1.0;
}

/// 1 / direction, a (near) zero component replaced by a tiny one so that no slab product is
/// 0 * infinity = NaN; a ray that parallel to a slab cannot reach it either way.
vec3 osgrt_safeInverse(vec3 direction)
{
    const float tiny = 1.0e-30;
    return 1.0 / mix(direction, vec3(tiny), lessThan(abs(direction), vec3(tiny)));
}

/// What the traversal stack keeps of a pushed child (`index`: its node number): its first and
/// count in one int, from which a pop rebuilds the node without fetching it (the speed-up
/// stack-links: its box was already tested when it was pushed); or, disabled, its index.
int osgrt_stackEntry(BvhNode child, int index)
{
#ifdef OSGRT_DISABLE_STACK_LINKS
    return index;
#else
    return (child.first << OSGRT_BVH_STACK_COUNT_BITS) | child.count;
#endif
}

/// Hits with 0 < t < hit.t through the top level and the instances' bottom levels. On entry
/// hit.t bounds the search (3.0e38 for "anywhere"); on a hit, hit holds the nearest one found
/// and the function returns true.
///
/// Depth first with an explicit stack of (node, entry t; the node as osgrt_stackEntry keeps it): at an inner node both children are
/// slab-tested, the nearer is visited next and the farther pushed; a popped node whose entry t
/// is no longer below hit.t is skipped. A top-level leaf names a drawable instance: the ray is
/// taken into its stored frame (direction not renormalised, so t keeps its meaning) and its
/// geometry's root is visited; popping back below the stack height at which the instance was
/// entered returns to world space. The packer guarantees the stack suffices
/// (OSGRT_BVH_STACK_SIZE >= top-level depth + deepest bottom-level depth).
bool traverseBvh(vec3 origin, vec3 direction, inout RayHit hit)
{
    if (osgrt_topLevelNodeCount == 0) return false;
    int nodeStack[OSGRT_BVH_STACK_SIZE];
    float entryStack[OSGRT_BVH_STACK_SIZE];
    int stackSize = 0;
    bool found = false;

    vec3 rayOrigin = origin;
    vec3 rayDirection = direction;
    vec3 worldInverse = osgrt_safeInverse(direction);
    vec3 inverseDirection = worldInverse;
    int instance = -1;    // -1: in the top level (world space)
    int instanceBase = 0; // stack height when the instance was entered

    BvhNode node = fetchTopNode(0);
    osgrt_countWork(osgrt_nodeFetches, 1);
    bool visiting =
        osgrt_slabEntry(node.boxMin, node.boxMax, rayOrigin, inverseDirection, hit.t) >= 0.0;
    while (visiting)
    {
        osgrt_countWork(osgrt_traversalSteps, 1);
        if (node.count == 0)
        {
            bool inInstance = instance >= 0;
            BvhNode left = inInstance ? fetchBottomNode(node.first) : fetchTopNode(node.first);
            BvhNode right =
                inInstance ? fetchBottomNode(node.first + 1) : fetchTopNode(node.first + 1);
            osgrt_countWork(osgrt_nodeFetches, 2);
            float tLeft =
                osgrt_slabEntry(left.boxMin, left.boxMax, rayOrigin, inverseDirection, hit.t);
            float tRight =
                osgrt_slabEntry(right.boxMin, right.boxMax, rayOrigin, inverseDirection, hit.t);
            if (tLeft >= 0.0 && tRight >= 0.0)
            {
                bool leftFirst = tLeft <= tRight;
                if (stackSize < OSGRT_BVH_STACK_SIZE)
                {
                    nodeStack[stackSize] = leftFirst ? osgrt_stackEntry(right, node.first + 1)
                                                     : osgrt_stackEntry(left, node.first);
                    entryStack[stackSize] = leftFirst ? tRight : tLeft;
                    ++stackSize;
                }
                node = leftFirst ? left : right;
                continue;
            }
            if (tLeft >= 0.0)
            {
                node = left;
                continue;
            }
            if (tRight >= 0.0)
            {
                node = right;
                continue;
            }
        }
        else if (instance < 0)
        {
            SceneInstance entered = fetchInstance(node.first);
            instance = node.first;
            instanceBase = stackSize;
            rayOrigin = instancePointToStored(entered, origin);
            rayDirection = instanceVectorToStored(entered, direction);
            inverseDirection = osgrt_safeInverse(rayDirection);
            node = fetchBottomNode(entered.rootNode);
            osgrt_countWork(osgrt_nodeFetches, 1);
            if (osgrt_slabEntry(node.boxMin, node.boxMax, rayOrigin, inverseDirection, hit.t) >=
                0.0)
                continue;
        }
        else
        {
            // A bottom-level leaf: its triangles, in the entered instance's stored frame.
            if (nearestInTriangles(rayOrigin, rayDirection, node.first, node.count, instance, hit))
                found = true;
        }

        // Next: the top of the stack that can still hold a nearer hit.
        visiting = false;
        while (stackSize > 0 && !visiting)
        {
            --stackSize;
            if (instance >= 0 && stackSize < instanceBase)
            {
                instance = -1;
                rayOrigin = origin;
                rayDirection = direction;
                inverseDirection = worldInverse;
            }
            if (entryStack[stackSize] >= hit.t) continue;
#ifdef OSGRT_DISABLE_STACK_LINKS
            node = instance >= 0 ? fetchBottomNode(nodeStack[stackSize])
                                 : fetchTopNode(nodeStack[stackSize]);
            osgrt_countWork(osgrt_nodeFetches, 1);
#else
            node.first = nodeStack[stackSize] >> OSGRT_BVH_STACK_COUNT_BITS;
            node.count = nodeStack[stackSize] & ((1 << OSGRT_BVH_STACK_COUNT_BITS) - 1);
#endif
            visiting = true;
        }
    }
    return found;
}
