// Fonts and text (PLRM 5): font dictionaries, findfont through the font map, and the show family.
#pragma once

#include <string>
#include <vector>

#include "interp/interpreter.h"

namespace sinew::operators {

void registerFontOperators(interp::Interpreter&);
// Substitution messages ("Substituting font Courier for Foo.") go to standard error unless quiet.
void setFontMessagesQuiet(interp::Interpreter&, bool quiet);
// Folders searched for fonts and Fontmap files before the fonts installed on the system.
void setFontSearchPath(interp::Interpreter&, std::vector<std::string> directories);

}  // namespace sinew::operators
