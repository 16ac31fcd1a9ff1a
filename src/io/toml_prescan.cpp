#include "io/toml_prescan.hpp"

#include <vector>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace hgmf::io {
namespace {

class Scanner {
 public:
  Scanner(const std::string_view text, const std::string& file) : text_(text), file_(file) {}

  void run() {
    bool line_start = true;
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if (c == '\n') {
        ++line_;
        ++at_;
        if (open_.empty()) {
          key_context_ = true;
          key_parts_ = 1;
          line_start = true;
        }
        continue;
      }
      if (c == ' ' || c == '\t' || c == '\r') {
        ++at_;
        continue;
      }
      if (line_start && open_.empty() && c == '[') {
        table_header();
        line_start = false;
        continue;
      }
      line_start = false;
      if (c == '#') {
        skip_comment();
      } else if (c == '"' || c == '\'') {
        skip_string(c);
      } else if (key_context_) {
        key_character(c);
      } else {
        value_character(c);
      }
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(file_, line_, {}, fmt::format("not read: {}", what));
  }

  void count_key_part() {
    if (++key_parts_ > max_toml_key_parts)
      fail(fmt::format("a key has more than {} dotted parts (hgmf's keys have 2)",
                       max_toml_key_parts));
  }

  void key_character(const char c) {
    if (c == '}' || c == ',' || c == ']') {
      value_character(c);  // an empty inline table "{}" or a stray separator (it advances)
      return;
    }
    if (c == '.') {
      count_key_part();
    } else if (c == '=') {
      key_context_ = false;
    }
    ++at_;
  }

  void value_character(const char c) {
    if (c == '[' || c == '{') {
      open_.push_back(c);
      if (static_cast<int>(open_.size()) > max_toml_value_depth)
        fail(fmt::format("a value nests arrays or inline tables more than {} deep",
                         max_toml_value_depth));
      if (c == '{') start_key();
    } else if (c == ']' || c == '}') {
      if (!open_.empty()) open_.pop_back();
      key_context_ = false;
    } else if (c == ',' && !open_.empty() && open_.back() == '{') {
      start_key();
    }
    ++at_;
  }

  void start_key() {
    key_context_ = true;
    key_parts_ = 1;
  }

  /// [a.b] or [[a.b]]: its dotted parts, up to the closing bracket.
  void table_header() {
    ++at_;
    int parts = 1;
    while (at_ < text_.size() && text_[at_] != ']' && text_[at_] != '\n') {
      const char c = text_[at_];
      if (c == '"' || c == '\'') {
        skip_string(c);
        continue;
      }
      if (c == '.' && ++parts > max_toml_key_parts)
        fail(fmt::format("a table name has more than {} dotted parts (hgmf's tables have 1)",
                         max_toml_key_parts));
      ++at_;
    }
    while (at_ < text_.size() && text_[at_] == ']') ++at_;
    key_context_ = true;
    key_parts_ = 1;
  }

  void skip_comment() {
    while (at_ < text_.size() && text_[at_] != '\n') ++at_;
  }

  /// A basic ("...", with escapes), literal ('...'), or multi-line ("""...""", '''...''')
  /// string; an unterminated one runs to the end of its line (single) or text (multi).
  void skip_string(const char quote) {
    const bool multi = text_.substr(at_, 3) == std::string(3, quote);
    at_ += multi ? 3 : 1;
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if (c == '\\' && quote == '"') {
        if (at_ + 1 < text_.size() && text_[at_ + 1] == '\n') ++line_;
        at_ += 2;
        continue;
      }
      if (c == '\n') {
        if (!multi) return;  // the newline is the caller's
        ++line_;
      }
      if (c == quote && (!multi || text_.substr(at_, 3) == std::string(3, quote))) {
        at_ += multi ? 3 : 1;
        // """"" closes with up to two more quotes inside the string.
        while (multi && at_ < text_.size() && text_[at_] == quote) ++at_;
        return;
      }
      ++at_;
    }
  }

  std::string_view text_;
  const std::string& file_;
  std::size_t at_ = 0;
  int line_ = 1;
  bool key_context_ = true;
  int key_parts_ = 1;
  std::vector<char> open_;
};

}  // namespace

void check_toml_nesting(const std::string_view text, const std::string& file) {
  Scanner(text, file).run();
}

}  // namespace hgmf::io
