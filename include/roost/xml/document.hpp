#pragma once
// Parsing an XML file or text with libxml2: line numbers kept, no network, no entity substitution, and
// every libxml2 complaint reported as a Problem with the file and line (not printed to stderr).

#include <libxml/tree.h>

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "roost/xml/problem.hpp"

namespace roost::xml {

class Document {
 public:
  const xmlNode* root() const { return xmlDocGetRootElement(doc_.get()); }
  const std::string& file() const { return file_; }

 private:
  struct Free {
    void operator()(xmlDoc* doc) const { xmlFreeDoc(doc); }
  };
  Document(std::string file, xmlDoc* doc) : file_(std::move(file)), doc_(doc) {}
  friend std::optional<Document> parse(std::string_view, const std::string&, const Report&);
  friend class Schema;

  std::string file_;
  std::unique_ptr<xmlDoc, Free> doc_;
};

// Parses `text` (named `file` in problems). nullopt after reporting why: each libxml2 error as
// "malformed XML: ..." at its line, or a document without a root element.
std::optional<Document> parse(std::string_view text, const std::string& file, const Report& report);

// Reads the whole file and parses it; an unreadable file is "cannot read the file: REASON" (line 0).
std::optional<Document> load(const std::string& path, const Report& report);

// The file's bytes, or nullopt with the reason in *error.
std::optional<std::string> readFile(const std::string& path, std::string* error = nullptr);
// The file's bytes, or nullopt after reporting "cannot read the file: REASON" (line 0).
std::optional<std::string> readFile(const std::string& path, const Report& report);

}  // namespace roost::xml
