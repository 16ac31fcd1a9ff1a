// The TOML nesting limit (io/toml_prescan.hpp) and fuzzing of what toml++ recursed on: a
// header of 50,000 dotted parts overflowed the stack inside toml::parse (`hgmf check`
// crashed on a 100 KB file).  Generated table headers, dotted keys, nested arrays and
// inline tables of random depth, with quotes, spaces and comments in random places, read
// as a case: every outcome is a case or an hgmf::InputError naming the file, never a crash
// (run under ASan too).  The pre-scan counts only what toml++ nests: dots and brackets in
// strings and comments do not count.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <typeinfo>
#include <vector>

#include "core/errors.hpp"
#include "fuzz_budget.hpp"
#include "io/case_reader.hpp"
#include "io/toml_prescan.hpp"

namespace hgmf::io {
namespace {

std::string repeated(const std::string& part, const std::size_t n, const std::string& separator) {
  std::string out;
  for (std::size_t k = 0; k < n; ++k) out += (k ? separator : "") + part;
  return out;
}

void expect_refused_at(const std::string& text, const int line, const std::string& what) {
  try {
    check_toml_nesting(text, "case.toml");
    ADD_FAILURE() << "accepted: " << text.substr(0, 200);
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "case.toml");
    EXPECT_EQ(error.line(), line) << error.what();
    EXPECT_NE(std::string(error.what()).find(what), std::string::npos) << error.what();
  }
}

TEST(TomlPrescan, LimitsDottedPartsOfHeadersAndKeys) {
  const auto parts = static_cast<std::size_t>(max_toml_key_parts);
  EXPECT_NO_THROW(check_toml_nesting("[" + repeated("a", parts, ".") + "]\n", "f"));
  expect_refused_at("[" + repeated("a", parts + 1, ".") + "]\n", 1, "table name");
  expect_refused_at("# x\n\n[[" + repeated("a", 50000, ".") + "]]\n", 3, "table name");
  EXPECT_NO_THROW(check_toml_nesting("[sheet]\n" + repeated("k", parts, ".") + " = 1\n", "f"));
  expect_refused_at("[sheet]\n" + repeated("k", parts + 1, " . ") + " = 1\n", 2, "key");
  expect_refused_at("x = { " + repeated("k", parts + 1, ".") + " = 1 }\n", 1, "key");
}

TEST(TomlPrescan, LimitsNestingOfValues) {
  const auto depth = static_cast<std::size_t>(max_toml_value_depth);
  EXPECT_NO_THROW(
      check_toml_nesting("x = " + std::string(depth, '[') + std::string(depth, ']'), "f"));
  expect_refused_at("\n\nx = " + std::string(depth + 1, '[') + std::string(depth + 1, ']'), 3,
                    "nests");
  expect_refused_at("x = [\n" + repeated("{ a = [", depth, "") + "\n", 2, "nests");
}

TEST(TomlPrescan, StringsAndCommentsDoNotCount) {
  const std::string many_dots(500, '.');
  const std::string many_brackets(500, '[');
  for (const std::string& text : std::vector<std::string>{
           "x = \"" + many_dots + many_brackets + "\"\n", "x = '" + many_brackets + "'\n",
           "x = \"\"\"\n" + many_brackets + "\n\"\"\"\n", "x = '''" + many_dots + "'''\n",
           "# " + many_dots + many_brackets + "\n", "[\"" + many_dots + "\"]\n",
           "\"" + many_dots + "\" = 1\n", "x = \"a\\\"" + many_brackets + "\"\n",
           "x = 1.5 # " + many_brackets + "\n", std::string("x = 1979-05-27T07:32:00.999Z\n")}) {
    EXPECT_NO_THROW(check_toml_nesting(text, "f")) << text.substr(0, 80);
  }
  // A string does not hide what follows it, nor an empty inline table (the scan skipped the
  // character after "{}" and lost the next line's header: found by a longer fuzzing run).
  expect_refused_at("x = \"[\"\ny = " + std::string(100, '[') + "\n", 2, "nests");
  expect_refused_at("x = [{}]\n[" + repeated("a", 50, ".") + "]\n", 2, "table name");
  expect_refused_at("x = [{ a = {} }, {}]\n[" + repeated("a", 50, ".") + "]\n", 2, "table name");
}

TEST(TomlPrescan, TheCrashOfTheIssueIsAnInputError) {
  // `hgmf check` on a header of 50,000 dotted parts (100 KB).
  const std::string text = "[" + repeated("a", 50000, ".") + "]\nx = 1\n";
  try {
    (void)load_case_text(text, "deep.toml", {});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "deep.toml");
    EXPECT_EQ(error.line(), 1);
  }
}

/// A random key part: bare, quoted (with dots inside), or empty-quoted, with spaces.
std::string random_part(std::mt19937& random) {
  switch (random() % 6) {
    case 0:
      return "\"a.b\"";
    case 1:
      return "'x.y.z'";
    case 2:
      return " sheet ";
    case 3:
      return "\"\"";
    default:
      return "k" + std::to_string(random() % 10);
  }
}

std::string random_dotted(std::mt19937& random, const std::size_t parts) {
  std::string out;
  for (std::size_t k = 0; k < parts; ++k)
    out += (k ? (random() % 4 == 0 ? " . " : ".") : "") + random_part(random);
  return out;
}

std::string random_value(std::mt19937& random, const std::size_t depth) {
  if (depth == 0) {
    const char* leaves[] = {"1", "\"1 mm\"", "[]", "{}", "'[[['", "\"]]]\"", "1.5", "true"};
    return leaves[random() % 8];
  }
  if (random() % 2 == 0) return "[" + random_value(random, depth - 1) + "]";
  return "{ " + random_dotted(random, 1 + random() % 3) + " = " + random_value(random, depth - 1) +
         " }";
}

/// One generated document: headers, dotted keys and values of random depth (mostly near
/// and beyond the limits, sometimes far beyond), comments and junk lines between them.
std::string random_document(std::mt19937& random) {
  std::string text;
  const int n_lines = 1 + static_cast<int>(random() % 6);
  const auto depth = [&]() -> std::size_t {
    switch (random() % 4) {
      case 0:
        return 1 + random() % 4;
      case 1:
        return 10 + random() % 12;  // around the limit of 16
      case 2:
        return 100 + random() % 1000;
      default:
        return 1000 + random() % 20000;
    }
  };
  for (int line = 0; line < n_lines; ++line) {
    switch (random() % 7) {
      case 0:
        text += "[" + random_dotted(random, depth()) + "]\n";
        break;
      case 1:
        text += "[[" + random_dotted(random, depth()) + "]]\n";
        break;
      case 2:
        text += random_dotted(random, depth()) + " = 1\n";
        break;
      case 3:
        text += "x = " + random_value(random, std::min<std::size_t>(depth(), 3000)) + "\n";
        break;
      case 4:
        text += "# [" + random_dotted(random, 5) + "\n";
        break;
      case 5:
        text += "[sheet]\nthickness = \"1 mm\"\n";
        break;
      default:
        text += std::string(1 + random() % 50, "[]{}.=\"',#\n a"[random() % 14]) + "\n";
        break;
    }
  }
  return text;
}

TEST(TomlFuzz, GeneratedHeadersKeysAndValuesAreACaseOrAnInputError) {
  std::mt19937 random(2024);
  long n_errors = 0;
  for (test::FuzzBudget budget(300); budget.next();) {
    const std::string text = random_document(random);
    try {
      (void)load_case_text(text, "generated.toml", {});
    } catch (const InputError& error) {
      ++n_errors;
      EXPECT_EQ(error.file(), "generated.toml") << error.what();
    } catch (const std::exception& error) {
      ADD_FAILURE() << typeid(error).name() << ": " << error.what() << "\n" << text.substr(0, 300);
    }
  }
  EXPECT_GT(n_errors, 100);
}

TEST(TomlFuzz, GeneratedSetValuesAreACaseOrAnInputError) {
  std::mt19937 random(77);
  for (test::FuzzBudget budget(300); budget.next();) {
    const std::string assignment =
        (random() % 2 == 0 ? "bed.particle_diameters=" : "sheet.thickness=") +
        random_value(random, random() % 3 == 0 ? 5000 : random() % 30);
    try {
      (void)load_case(std::nullopt, {assignment});
    } catch (const InputError& error) {
      EXPECT_EQ(error.file(), "--set") << error.what();
    } catch (const std::exception& error) {
      ADD_FAILURE() << typeid(error).name() << ": " << error.what();
    }
  }
}

}  // namespace
}  // namespace hgmf::io
