#include "StateAccumulator.h"

namespace osgrt
{

namespace
{

// osg::State's rule, shared by modes and attributes: the inherited value stays when it is
// OVERRIDE and the incoming one is not PROTECTED.
bool inheritedWins(unsigned int inheritedFlags, unsigned int incomingFlags)
{
    return (inheritedFlags & osg::StateAttribute::OVERRIDE) &&
           !(incomingFlags & osg::StateAttribute::PROTECTED);
}

} // namespace

StateAccumulator::StateAccumulator(const osg::StateSet* base)
{
    _stack.push_back(std::make_shared<const Level>());
    push(base);
}

void StateAccumulator::combineAttributes(AttributeMap& inherited,
                                         const osg::StateSet::AttributeList& incoming)
{
    for (const auto& entry : incoming)
    {
        const AttributeEntry value(entry.second.first.get(), entry.second.second);
        auto found = inherited.find(entry.first);
        if (found == inherited.end())
            inherited.emplace(entry.first, value);
        else if (!inheritedWins(found->second.second, value.second))
            found->second = value;
    }
}

void StateAccumulator::combineModes(ModeMap& inherited, const osg::StateSet::ModeList& incoming)
{
    for (const auto& entry : incoming)
    {
        auto found = inherited.find(entry.first);
        if (found == inherited.end())
            inherited.emplace(entry.first, entry.second);
        else if (!inheritedWins(found->second, entry.second))
            found->second = entry.second;
    }
}

void StateAccumulator::push(const osg::StateSet* stateSet)
{
    if (!stateSet)
    {
        _stack.push_back(_stack.back());
        return;
    }
    auto level = std::make_shared<Level>(*_stack.back());
    combineAttributes(level->attributes, stateSet->getAttributeList());
    combineModes(level->modes, stateSet->getModeList());

    const osg::StateSet::TextureAttributeList& textureAttributes =
        stateSet->getTextureAttributeList();
    if (level->textureAttributes.size() < textureAttributes.size())
        level->textureAttributes.resize(textureAttributes.size());
    for (std::size_t unit = 0; unit < textureAttributes.size(); ++unit)
        combineAttributes(level->textureAttributes[unit], textureAttributes[unit]);

    const osg::StateSet::TextureModeList& textureModes = stateSet->getTextureModeList();
    if (level->textureModes.size() < textureModes.size())
        level->textureModes.resize(textureModes.size());
    for (std::size_t unit = 0; unit < textureModes.size(); ++unit)
        combineModes(level->textureModes[unit], textureModes[unit]);

    _stack.push_back(std::move(level));
}

void StateAccumulator::pop()
{
    // The bottom level (empty state) and the base StateSet's level stay.
    if (_stack.size() > 2) _stack.pop_back();
}

const osg::StateAttribute* StateAccumulator::attribute(osg::StateAttribute::Type type,
                                                       unsigned int member) const
{
    const AttributeMap& attributes = _stack.back()->attributes;
    auto found = attributes.find(osg::StateAttribute::TypeMemberPair(type, member));
    return found == attributes.end() ? nullptr : found->second.first;
}

const osg::StateAttribute* StateAccumulator::textureAttribute(unsigned int unit,
                                                              osg::StateAttribute::Type type) const
{
    const Level& level = *_stack.back();
    if (unit >= level.textureAttributes.size()) return nullptr;
    // Texture attributes are keyed with member 0 within their unit's list.
    auto found = level.textureAttributes[unit].find(osg::StateAttribute::TypeMemberPair(type, 0));
    return found == level.textureAttributes[unit].end() ? nullptr : found->second.first;
}

bool StateAccumulator::isModeOn(osg::StateAttribute::GLMode mode, bool fallback) const
{
    const ModeMap& modes = _stack.back()->modes;
    auto found = modes.find(mode);
    if (found == modes.end()) return fallback;
    return (found->second & osg::StateAttribute::ON) != 0;
}

bool StateAccumulator::isTextureModeOn(unsigned int unit, osg::StateAttribute::GLMode mode) const
{
    const Level& level = *_stack.back();
    if (unit >= level.textureModes.size()) return false;
    auto found = level.textureModes[unit].find(mode);
    return found != level.textureModes[unit].end() &&
           (found->second & osg::StateAttribute::ON) != 0;
}

} // namespace osgrt
