// traversal_counters.glsl: the tracer's work per pixel, counted only for debug=traversal-counts.
// The plugin sets the define OSGRT_TRAVERSAL_COUNTERS on pass 2's StateSet for that output
// alone (osg::StateSet::setDefine, through the import below), so every other render compiles a
// program without the counters: a timed render carries no counting cost.
#pragma import_defines(OSGRT_TRAVERSAL_COUNTERS)

#ifdef OSGRT_TRAVERSAL_COUNTERS
/// Summed over every ray of the fragment (all bounces): iterations of the BVH walk's loop (one
/// per inner node, leaf or instance entry visited; the sphere scan counts one per drawable),
/// BVH nodes fetched (a node is 2 slots), and ray/triangle tests.
int osgrt_traversalSteps = 0;
int osgrt_nodeFetches = 0;
int osgrt_triangleTests = 0;
#define osgrt_countWork(counter, amount) counter += (amount)
#else
#define osgrt_countWork(counter, amount)
#endif
