// Error types. InputError means the user's input is wrong (exit code 2); RunError means a
// valid case failed while running (exit code 1). Both carry a finished, human message.
#pragma once

#include <cstddef>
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

// A run failure at one particle. `index` is the particle's place in the ParticleSet (models
// know it, not the id); the simulation adds the step and the particle's id to the message.
// `field` names the quantity that went wrong ("rho", "e", ...; empty when none applies).
class ParticleError : public RunError {
 public:
  ParticleError(std::size_t index, std::string field, const std::string& msg)
      : RunError(msg), index_(index), field_(std::move(field)) {}
  std::size_t index() const { return index_; }
  const std::string& field() const { return field_; }

 private:
  std::size_t index_;
  std::string field_;
};

// "did you mean" helper: the candidate nearest to `word` by edit distance, or "" when none
// is close enough to be a plausible misspelling.
std::string nearest_match(const std::string& word, const std::vector<std::string>& candidates);
// "a, b, c"
std::string join(const std::vector<std::string>& words, const std::string& sep = ", ");

}  // namespace armando
