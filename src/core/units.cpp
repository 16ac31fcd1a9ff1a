#include "core/units.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "core/constants.hpp"

namespace hgmf::units {
namespace {

constexpr Dimension make(int length, int mass, int time, int temperature = 0, int angle = 0) {
  return {static_cast<std::int8_t>(length), static_cast<std::int8_t>(mass),
          static_cast<std::int8_t>(time), static_cast<std::int8_t>(temperature),
          static_cast<std::int8_t>(angle)};
}

// The exponents of a dimension stay small (a unit such as "m^40" means a typing error);
// the bound keeps them inside std::int8_t and every product below inside int.
constexpr int max_exponent = 32;
constexpr int max_nesting = 32;  ///< parentheses: bounds the parser's recursion

std::optional<Dimension> scaled(const Dimension d, const int power) {
  const std::array<int, 5> exponents{d.length, d.mass, d.time, d.temperature, d.angle};
  for (const int e : exponents)
    if (std::abs(static_cast<long long>(e) * power) > max_exponent) return std::nullopt;
  return make(d.length * power, d.mass * power, d.time * power, d.temperature * power,
              d.angle * power);
}

std::optional<Dimension> combined(const Dimension a, const Dimension b) {
  const Dimension sum = make(a.length + b.length, a.mass + b.mass, a.time + b.time,
                             a.temperature + b.temperature, a.angle + b.angle);
  for (const int e : {a.length + b.length, a.mass + b.mass, a.time + b.time,
                      a.temperature + b.temperature, a.angle + b.angle})
    if (std::abs(e) > max_exponent) return std::nullopt;
  return sum;
}

struct Symbol {
  std::string_view name;
  double factor;
  Dimension dimension;
  bool takes_prefix;
};

// Units a case file may use.  Symbols without prefixes are listed with their common
// prefixed forms where a prefix would be ambiguous ("min", "mm").
constexpr std::array symbols{
    Symbol{"m", 1.0, make(1, 0, 0), true},
    Symbol{"g", 1e-3, make(0, 1, 0), true},
    Symbol{"s", 1.0, make(0, 0, 1), true},
    Symbol{"min", 60.0, make(0, 0, 1), false},
    Symbol{"h", 3600.0, make(0, 0, 1), false},
    Symbol{"N", 1.0, make(1, 1, -2), true},
    Symbol{"Pa", 1.0, make(-1, 1, -2), true},
    Symbol{"bar", 1e5, make(-1, 1, -2), false},
    Symbol{"J", 1.0, make(2, 1, -2), true},
    Symbol{"W", 1.0, make(2, 1, -3), true},
    Symbol{"degC", 1.0, make(0, 0, 0, 1), false},
    Symbol{"K", 1.0, make(0, 0, 0, 1), false},
    Symbol{"rad", 1.0, make(0, 0, 0, 0, 1), false},
    Symbol{"deg", pi / 180.0, make(0, 0, 0, 0, 1), false},
    Symbol{"%", 0.01, make(0, 0, 0), false},
};

struct Prefix {
  std::string_view name;
  double factor;
};
constexpr std::array prefixes{Prefix{"G", 1e9},         Prefix{"M", 1e6},  Prefix{"k", 1e3},
                              Prefix{"c", 1e-2},        Prefix{"m", 1e-3}, Prefix{"u", 1e-6},
                              Prefix{"\xC2\xB5", 1e-6}, Prefix{"n", 1e-9}};

std::optional<Unit> lookup_symbol(const std::string_view name) {
  for (const auto& symbol : symbols)
    if (symbol.name == name) return Unit{symbol.factor, 0.0, symbol.dimension};
  for (const auto& prefix : prefixes) {
    if (name.size() <= prefix.name.size() || name.substr(0, prefix.name.size()) != prefix.name)
      continue;
    const auto rest = name.substr(prefix.name.size());
    for (const auto& symbol : symbols)
      if (symbol.takes_prefix && symbol.name == rest)
        return Unit{prefix.factor * symbol.factor, 0.0, symbol.dimension};
  }
  return std::nullopt;
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())))
    text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
    text.remove_suffix(1);
  return text;
}

// Recursive-descent parser over: expr := term (('*'|'/') term)* ; term := atom ('^' int)? ;
// atom := symbol | '1' | '(' expr ')'.
class UnitParser {
 public:
  explicit UnitParser(const std::string_view text) : text_(text) {}

  Unit parse() {
    Unit unit = expression();
    skip_space();
    if (position_ != text_.size()) fail(fmt::format("unexpected '{}'", text_.substr(position_, 1)));
    return unit;
  }

 private:
  Unit expression() {
    Unit unit = term();
    for (;;) {
      skip_space();
      if (position_ >= text_.size()) break;
      const char op = text_[position_];
      if (op != '*' && op != '/') break;
      ++position_;
      const Unit right = term();
      const int sign = op == '*' ? 1 : -1;
      unit.factor *= std::pow(right.factor, sign);
      const auto right_dimension = scaled(right.dimension, sign);
      const auto dimension =
          right_dimension ? combined(unit.dimension, *right_dimension) : std::nullopt;
      if (!dimension) fail(too_large_exponent());
      unit.dimension = *dimension;
      n_factors_ += 1;
    }
    return unit;
  }

  Unit term() {
    Unit unit = atom();
    skip_space();
    if (position_ < text_.size() && text_[position_] == '^') {
      ++position_;
      const int power = integer();
      const auto dimension = scaled(unit.dimension, power);
      if (!dimension || std::abs(power) > max_exponent) fail(too_large_exponent());
      unit.factor = std::pow(unit.factor, power);
      unit.dimension = *dimension;
      n_factors_ += 1;
    }
    return unit;
  }

  Unit atom() {
    skip_space();
    if (position_ >= text_.size()) fail("a unit symbol is missing");
    if (text_[position_] == '(') {
      if (++depth_ > max_nesting) fail("too many nested parentheses");
      ++position_;
      Unit unit = expression();
      --depth_;
      skip_space();
      if (position_ >= text_.size() || text_[position_] != ')') fail("missing ')'");
      ++position_;
      return unit;
    }
    if (text_[position_] == '1') {
      ++position_;
      return Unit{};
    }
    const std::size_t start = position_;
    while (position_ < text_.size()) {
      const unsigned char c = static_cast<unsigned char>(text_[position_]);
      if (std::isalpha(c) || c == '%' || c >= 0x80)
        ++position_;
      else
        break;
    }
    const auto name = text_.substr(start, position_ - start);
    if (name.empty()) fail(fmt::format("unexpected '{}'", text_.substr(start, 1)));
    const auto unit = lookup_symbol(name);
    if (!unit) fail(fmt::format("unknown unit '{}'", name));
    return *unit;
  }

  int integer() {
    skip_space();
    int sign = 1;
    if (position_ < text_.size() && (text_[position_] == '-' || text_[position_] == '+')) {
      sign = text_[position_] == '-' ? -1 : 1;
      ++position_;
    }
    int value = 0;
    const char* first = text_.data() + position_;
    const auto [end, error] = std::from_chars(first, text_.data() + text_.size(), value);
    if (error != std::errc{} || end == first) fail("an integer power is expected after '^'");
    position_ += static_cast<std::size_t>(end - first);
    return sign * value;
  }

  void skip_space() {
    while (position_ < text_.size() && text_[position_] == ' ') ++position_;
  }

  static std::string too_large_exponent() {
    return fmt::format("a power of a base unit beyond {} is not a unit", max_exponent);
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(fmt::format("bad unit '{}': {}", text_, what));
  }

 public:
  int n_factors() const { return n_factors_; }

 private:
  std::string_view text_;
  std::size_t position_ = 0;
  int n_factors_ = 0;
  int depth_ = 0;
};

}  // namespace

Unit parse_unit(const std::string_view raw) {
  const auto text = trim(raw);
  if (text.empty()) return Unit{};
  UnitParser parser(text);
  Unit unit = parser.parse();
  if (!std::isfinite(unit.factor) || !(unit.factor > 0.0))
    throw std::invalid_argument(fmt::format("bad unit '{}': its size is out of range", text));
  // A lone absolute temperature converts with its offset; inside a compound ("1/K") a
  // kelvin is an interval, the same size as a degree Celsius.
  if (parser.n_factors() == 0 && text == "K") unit.offset = -273.15;
  return unit;
}

Quantity parse_quantity(const std::string_view raw) {
  const auto text = trim(raw);
  double value = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  // from_chars does not accept a leading '+'.
  if (first != last && *first == '+') ++first;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error == std::errc::result_out_of_range)
    throw std::invalid_argument(fmt::format(
        "'{}': the number is out of range (too large or too small for a double)", text));
  if (error != std::errc{} || end == first)
    throw std::invalid_argument(fmt::format("'{}' does not start with a number", text));
  if (!std::isfinite(value))
    throw std::invalid_argument(fmt::format("'{}' is not a finite number", text));
  const auto unit_text = std::string_view(end, static_cast<std::size_t>(last - end));
  // The unit may follow the number directly ("1.0mm", "250degC", "0.5e-3m": from_chars
  // stops where the number ends, so "1em" is the number 1 and the unknown unit "em").  A
  // unit that begins with '1' ("1/s") or '/' cannot: it would be read into the number, or
  // its numerator would be missing, so such a text is refused by the unit parser.
  if (!unit_text.empty()) {
    const auto lead = static_cast<unsigned char>(unit_text.front());
    if (std::isdigit(lead) || lead == '.' || lead == '/' || lead == '*' || lead == '^')
      throw std::invalid_argument(
          fmt::format("'{}': the number ends at '{}', which does not begin a unit", text,
                      unit_text.substr(0, 1)));
  }
  const Unit unit = parse_unit(unit_text);
  // A power-of-ten factor is applied by shifting the decimal exponent and reading the
  // number again, so "0.117 mm" gives the double nearest to 0.000117 (multiplying by 1e-3
  // would give 0.00011700000000000001).
  double scaled = value * unit.factor;
  const double decade = std::round(std::log10(unit.factor));
  if (std::abs(unit.factor - std::pow(10.0, decade)) <= 1e-15 * unit.factor) {
    const std::string_view number_text(first, static_cast<std::size_t>(end - first));
    const auto exponent_at = number_text.find_first_of("eE");
    long exponent = 0;
    if (exponent_at != std::string_view::npos) {
      const char* digits = number_text.data() + exponent_at + 1;
      if (*digits == '+') ++digits;  // from_chars takes no '+'
      std::from_chars(digits, number_text.data() + number_text.size(), exponent);
    }
    const std::string shifted = fmt::format("{}e{}", number_text.substr(0, exponent_at),
                                            exponent + static_cast<long>(decade));
    double reread = 0.0;
    const auto result = std::from_chars(shifted.data(), shifted.data() + shifted.size(), reread);
    if (result.ec == std::errc{} && std::isfinite(reread)) scaled = reread;
  }
  const double si_value = scaled + unit.offset;
  // A finite number times a finite factor can still overflow ("1e308 GPa") or underflow to
  // zero ("1e-300 nm^10"); neither is the quantity the user wrote.
  if (!std::isfinite(si_value) || (value != 0.0 && scaled == 0.0))
    throw std::invalid_argument(
        fmt::format("'{}': the value in SI units is out of range for a double", text));
  return {si_value, unit.dimension};
}

double parse_as(const std::string_view text, const std::string_view expected_unit) {
  const Unit expected = parse_unit(expected_unit);
  const Quantity quantity = parse_quantity(text);
  if (quantity.dimension != expected.dimension) {
    if (quantity.dimension.is_dimensionless())
      throw std::invalid_argument(
          fmt::format("'{}' has no unit; expected a quantity in {}", trim(text), expected_unit));
    throw std::invalid_argument(fmt::format("'{}' has the wrong unit; expected a quantity in {}",
                                            trim(text), expected_unit));
  }
  return quantity.value;
}

std::string describe(const Dimension& dimension) {
  if (dimension.is_dimensionless()) return "1";
  std::string text;
  const auto add = [&](const char* name, const int power) {
    if (power == 0) return;
    if (!text.empty()) text += ' ';
    text += name;
    if (power != 1) text += fmt::format("^{}", power);
  };
  add("m", dimension.length);
  add("kg", dimension.mass);
  add("s", dimension.time);
  add("degC", dimension.temperature);
  add("rad", dimension.angle);
  return text;
}

}  // namespace hgmf::units
