#pragma once
// What `amoeba publish` can write into a document: each generator a name, its arguments (the
// result tables it reads, by name: results/data/NAME.json, and key=value options) and the
// Markdown it makes. Adding one is its function and a line in the registry (generators.cpp).
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "sweep/store/result_table.hpp"

namespace amoeba::sweep {

// The result tables of a repository, each loaded once.
class PublishData {
 public:
  explicit PublishData(std::filesystem::path root) : root_(std::move(root)) {}
  // results/data/NAME.json; throws InputError naming the table when it is missing.
  const ResultTable& table(const std::string& name);
  const std::filesystem::path& root() const { return root_; }

 private:
  std::filesystem::path root_;
  std::map<std::string, ResultTable> tables_;
};

struct GeneratorArgs {
  std::vector<std::string> tables;             // positional arguments
  std::map<std::string, std::string> options;  // key=value arguments
};

struct Generator {
  std::string name, summary;
  bool inline_text = false;  // writes a few words inside a sentence, not a block
  std::function<std::string(const GeneratorArgs&, PublishData&)> make;
};

const std::vector<Generator>& generators();
// Refuses, naming it, an option of `generator` that is not in `allowed`.
void check_options(const GeneratorArgs& a, const char* generator,
                   const std::vector<std::string>& allowed);
const Generator* find_generator(const std::string& name);

}  // namespace amoeba::sweep
