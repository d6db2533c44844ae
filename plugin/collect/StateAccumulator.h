#ifndef OSGRT_COLLECT_STATEACCUMULATOR_H
#define OSGRT_COLLECT_STATEACCUMULATOR_H

#include <osg/StateSet>

#include <map>
#include <memory>
#include <vector>

namespace osgrt
{

/// The effective state down a NodePath, combined with the rule osg::State applies when it
/// pushes StateSets at draw time (State::pushModeList / pushAttributeList): an incoming entry
/// replaces the inherited one unless the inherited one carries OVERRIDE and the incoming one
/// does not carry PROTECTED. The inherited entry keeps its own flags, so an OVERRIDE keeps
/// winning further down.
///
/// Why not StateSet::merge, as the 2013 seed did? merge(rhs) applies the same rule with `this`
/// as the ancestor, so `accumulated.merge(childStateSet)` gives the right answer, but it needs
/// a StateSet copy per level and registers the accumulated set as a parent of every user
/// attribute it touches (StateAttribute::addParent), i.e. it mutates the user's scene while the
/// collector promises not to, and would race a concurrent draw. Merging the other way round
/// (child.merge(parent)) inverts the rule and is simply wrong. This class keeps plain maps.
///
/// The pointers it stores are owned by the scene graph, which outlives a traversal.
class StateAccumulator
{
public:
    /// Starts from `base`, pushed like the first ancestor (osgviewer pushes its camera's global
    /// StateSet first in SceneView::cull); may be null.
    explicit StateAccumulator(const osg::StateSet* base = nullptr);

    /// Combines `stateSet` (may be null: nothing changes) into a new top level.
    void push(const osg::StateSet* stateSet);
    void pop();

    const osg::StateAttribute* attribute(osg::StateAttribute::Type type,
                                         unsigned int member = 0) const;
    const osg::StateAttribute* textureAttribute(unsigned int unit,
                                                osg::StateAttribute::Type type) const;
    /// Whether the mode is ON; `fallback` when no StateSet on the path sets it (GL's default).
    bool isModeOn(osg::StateAttribute::GLMode mode, bool fallback = false) const;
    bool isTextureModeOn(unsigned int unit, osg::StateAttribute::GLMode mode) const;

private:
    using AttributeEntry =
        std::pair<const osg::StateAttribute*, osg::StateAttribute::OverrideValue>;
    using AttributeMap = std::map<osg::StateAttribute::TypeMemberPair, AttributeEntry>;
    using ModeMap = std::map<osg::StateAttribute::GLMode, osg::StateAttribute::GLModeValue>;

    struct Level
    {
        AttributeMap attributes;
        ModeMap modes;
        std::vector<AttributeMap> textureAttributes;
        std::vector<ModeMap> textureModes;
    };

    static void combineAttributes(AttributeMap& inherited, const osg::StateSet::AttributeList& in);
    static void combineModes(ModeMap& inherited, const osg::StateSet::ModeList& in);

    // Levels are shared between consecutive stack entries when a node has no StateSet, so a
    // deep graph without state costs one pointer per level.
    std::vector<std::shared_ptr<const Level>> _stack;
};

} // namespace osgrt

#endif
