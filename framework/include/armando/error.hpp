// Error types. InputError means the user's input is wrong (exit code 2); RunError means a
// valid case failed while running (exit code 1). Both carry a finished, human message.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace armando {

// Where in an input file something was written. line/column are 1-based; 0 = unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;  // "case.yaml:14:5" (parts that are unknown are left out)
};

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& msg) : std::runtime_error(msg) {}
  InputError(const SourceLocation& where, const std::string& msg)
      : std::runtime_error(where.str().empty() ? msg : where.str() + ": " + msg) {}
};

class RunError : public std::runtime_error {
 public:
  explicit RunError(const std::string& msg) : std::runtime_error(msg) {}
};

// "did you mean" helper: the candidate nearest to `word` by edit distance, or "" when none
// is close enough to be a plausible misspelling.
std::string nearest_match(const std::string& word, const std::vector<std::string>& candidates);
// "a, b, c"
std::string join(const std::vector<std::string>& words, const std::string& sep = ", ");

}  // namespace armando
