#pragma once
// A problem found in a tree file, named by file and line: the shared xml::Problem, so that every XML file
// of the project reports alike ("FILE:LINE: error: MESSAGE").

#include "roost/xml/problem.hpp"

namespace roost::behavior {

using Diagnostic = xml::Problem;
using xml::format;
using xml::hasErrors;

}  // namespace roost::behavior
