#pragma once
// `amoeba publish`: the numbers and tables of README.md and results/*.md remade from the
// committed result tables (results/data/NAME.json). A document marks each generated part
//   <!-- publish: GENERATOR ARGS... -->generated text<!-- end publish -->
// (on one line, or with the text on the lines between); publishing replaces the text between
// the markers by what the generator writes now, and --check reports every part that differs.
// A marker right after a backtick is quoted documentation and left alone.
#include <filesystem>
#include <string>
#include <vector>

namespace amoeba::sweep {

struct PublishedPart {
  std::filesystem::path document;
  int line = 0;           // of the opening marker, from 1
  std::string directive;  // "claims paper"
  bool changed = false;
};

// The documents publish reads under `root`: README.md and results/*.md.
std::vector<std::filesystem::path> published_documents(const std::filesystem::path& root);

// Rewrites (or, with `check`, only compares) every marked part of the documents. Throws
// InputError naming the document and line for an unclosed marker or an unknown generator.
std::vector<PublishedPart> publish(const std::filesystem::path& root,
                                   const std::vector<std::filesystem::path>& documents, bool check);

}  // namespace amoeba::sweep
