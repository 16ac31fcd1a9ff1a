#pragma once
// Error types that cross module boundaries.  InputError is bad user input (exit status 2);
// RunError is a run that failed (diverged, non-finite values: exit status 1); Interrupted
// is a long computation stopped on the caller's request (the user's Ctrl-C: exit status
// 128 + the signal).
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hgmf {

/// Bad input: a case file, a --set value, a table.  Carries where it came from so the
/// message can name the file, the line and the key, and says what was expected.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string key, std::string message);
  explicit InputError(std::string message) : InputError({}, 0, {}, std::move(message)) {}

  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }  ///< 0 when unknown
  const std::string& key() const noexcept { return key_; }
  const std::string& detail() const noexcept { return detail_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string detail_;
};

/// A module's parameter struct holds a value the module cannot use.  `Field` is the module's
/// enum of its struct's fields: the modules know no case keys, so they say which field is
/// wrong (the one at fault first, then those it was checked against) and io maps the fields
/// to the user's keys, file and line (io/parameter_keys.hpp).  The message describes the
/// values, never a key.  An InputError, so that one io did not map still exits with 2.
template <class Field>
class ParameterError : public InputError {
 public:
  ParameterError(std::vector<Field> fields, std::string message)
      : InputError(std::move(message)), fields_(std::move(fields)) {}
  ParameterError(const Field field, std::string message)
      : ParameterError(std::vector<Field>{field}, std::move(message)) {}

  [[nodiscard]] const std::vector<Field>& fields() const noexcept { return fields_; }

 private:
  std::vector<Field> fields_;
};

/// A run that failed on the way: the message says when and where.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A computation that stopped because its interrupt callback asked it to (the modules poll
/// a callback the caller passes in; they know nothing of signals).  The message says
/// where it stopped.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hgmf
