// Fonts and text (PLRM 5): font dictionaries, findfont through the font map, and the show family.
#pragma once

#include "interp/interpreter.h"

namespace sinew::operators {

void registerFontOperators(interp::Interpreter&);
// Substitution messages ("Substituting font Courier for Foo.") go to standard error unless quiet.
void setFontMessagesQuiet(interp::Interpreter&, bool quiet);

}  // namespace sinew::operators
