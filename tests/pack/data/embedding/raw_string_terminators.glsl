// Not a shader: text that a naive raw-string or CMake embedding would break.
// The default raw-string end: )"   and the generator's first delimiters: )glsl"  )glsl1"
// A line ending in a backslash, which a non-raw literal would splice: \
// CMake syntax that must stay literal: ${NOT_A_VARIABLE} @NOT_A_VARIABLE@ $ENV{HOME} [[ ]] [=[ ]=]
// List separators; semicolons;; and "quotes" and escapes \n \t \" \\
	tab-indented line, then no final newline