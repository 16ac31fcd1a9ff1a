#pragma once
// Error types that cross module boundaries.  InputError is bad user input (exit status 2);
// RunError is a run that failed (diverged, non-finite values: exit status 1); Interrupted
// is a long computation stopped on the caller's request (the user's Ctrl-C: exit status
// 128 + the signal).
#include <stdexcept>
#include <string>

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
