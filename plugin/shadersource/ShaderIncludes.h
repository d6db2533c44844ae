#ifndef OSGRT_SHADERSOURCE_SHADERINCLUDES_H
#define OSGRT_SHADERSOURCE_SHADERINCLUDES_H

#include <functional>
#include <string>

namespace osgrt
{

/// Returns the text of a shader file by name, or an empty string when there is none.
using ShaderLoader = std::function<std::string(const std::string& name)>;

/// GLSL has no #include: this replaces every line of the form `#include "name"` (spaces
/// allowed around the tokens) with the text `load(name)` returns, recursively.
///
/// Each file is included at most once (later includes of it, and include cycles, expand to
/// nothing, like `#pragma once`), so several files may include scene_layout.glsl. Each inserted
/// text is bracketed by `#line` directives: `#line 1 N` before it, N being the file's number in
/// order of first appearance (the top file, `name`, is 0), and `#line L P` after it, so
/// compiler messages read "N:line" with the included file's own line numbers. Included files
/// must not have a #version line (GLSL wants it first in the program).
///
/// An include whose file `load` does not know sets `error` (naming both files and the line) and
/// returns an empty string.
std::string expandShaderIncludes(const std::string& source, const std::string& name,
                                 const ShaderLoader& load, std::string& error);

} // namespace osgrt

#endif
