#pragma once
// Looking at libxml2 elements without casts: names, lines, child elements, raw attribute values.

#include <libxml/tree.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace roost::xml {

// Whether `node` is an element called `name` (false for nullptr).
bool is(const xmlNode* node, std::string_view name);
std::string_view name(const xmlNode* node);  // "" for nullptr
int line(const xmlNode* node);               // 0 for nullptr
// The element children of `parent`, in document order (text, comments and processing instructions left out).
std::vector<const xmlNode*> elements(const xmlNode* parent);
// The attribute's value as written (without namespace), nullopt when absent.
std::optional<std::string> attribute(const xmlNode* node, const char* name);

}  // namespace roost::xml
