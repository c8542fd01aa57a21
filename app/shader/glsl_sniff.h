#pragma once
// Whether a text begins the way GLSL source does, for files that come from
// a stranger's image record: a record that names /etc/passwd as its
// fragment shader must not get that file to the compiler, whose messages
// would quote it. Comments and blank lines are skipped; the first token must
// be a preprocessor line or a word a GLSL file can start with (a type, a
// qualifier, a declaration keyword). An empty text passes: there is nothing
// in it to give away.
#include <string_view>

namespace ps::live {

bool looksLikeGlsl(std::string_view text);

}  // namespace ps::live
