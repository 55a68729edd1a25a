#include "chassis/tyre/tyre_designation.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/core/units.hpp"
#include "chassis/tyre/speed_symbol.hpp"

namespace chassis::tyre {
namespace {

// The longest real designation with suffixes is about 30 characters; more than 6 digits in a number is a
// typing error and could overflow.
constexpr std::size_t kMaxCodeLength = 64;
constexpr std::size_t kMaxDigits = 6;

// Suffix words after the service description, and what they mark.
struct Suffix {
  std::string_view word;
  bool extra_load;  // else run-flat
};
constexpr Suffix kSuffixes[] = {
    {"XL", true},         {"RF", true},   {"REINF", true}, {"REINFORCED", true},
    {"EXTRA LOAD", true}, {"RFT", false}, {"ROF", false},  {"SSR", false},
    {"ZP", false},        {"EMT", false}, {"DSST", false}, {"RUNFLAT", false},
};

double MmPerInch() {
  static const double f =
      units::ToSiFactor("in", units::Dimension::kLength) / units::ToSiFactor("mm", units::Dimension::kLength);
  return f;
}

bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsAlpha(char c) { return c >= 'A' && c <= 'Z'; }  // the scanner works on an upper-case copy

std::vector<std::string> SuffixWords() {
  std::vector<std::string> out;
  for (const auto& x : kSuffixes) out.emplace_back(x.word);
  return out;
}

// Reads a designation left to right and reports the first character that does not fit, with a caret under it.
class Scanner {
 public:
  explicit Scanner(std::string_view code) : code_(code) {
    for (char c : code) upper_ += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }

  std::size_t pos() const { return pos_; }
  bool AtEnd() const { return pos_ >= upper_.size(); }
  char Peek(std::size_t ahead = 0) const {
    return pos_ + ahead < upper_.size() ? upper_[pos_ + ahead] : '\0';
  }
  bool LookingAt(std::string_view s) const { return upper_.compare(pos_, s.size(), s) == 0; }
  void Advance(std::size_t n = 1) { pos_ += n; }
  bool Accept(char c) { return Peek() == c ? (++pos_, true) : false; }
  void SkipSpaces() {
    while (Peek() == ' ' || Peek() == '\t') ++pos_;
  }
  bool AtSeparator() const { return AtEnd() || Peek() == ' ' || Peek() == '\t'; }

  [[noreturn]] void Fail(const std::string& expected) const { FailAt(pos_, "expected " + expected); }

  // Message: the code quoted, the 1-based position and character, the detail, then the code and a caret line.
  [[noreturn]] void FailAt(std::size_t at, const std::string& detail) const {
    std::string shown;  // one byte per byte of the code, so the caret lines up
    for (char c : code_) {
      const unsigned char u = static_cast<unsigned char>(c);
      shown += (u >= 0x20 && u < 0x7F) ? c : (c == '\t' ? ' ' : '?');
    }
    std::string where = "at the end (character " + std::to_string(code_.size() + 1) + ")";
    if (at < code_.size()) {
      const unsigned u = static_cast<unsigned char>(code_[at]);
      std::string what = "a space";
      if (u > 0x20 && u < 0x7F) what = std::string("'") + static_cast<char>(u) + "'";
      if (u < 0x20 || u >= 0x7F) {
        const char* const hex = "0123456789ABCDEF";
        what = std::string("byte 0x") + hex[u >> 4] + hex[u & 0xF];
      }
      where = "at character " + std::to_string(at + 1) + " (" + what + ")";
    }
    throw InputError("tyre designation \"" + shown + "\" is not valid " + where + ": " + detail + "\n    " +
                     shown + "\n    " + std::string(at, ' ') + "^");
  }

  struct Number {
    double value = 0.0;      // as written
    bool has_point = false;  // written with a decimal point
    std::size_t start = 0;   // position of its first digit
    std::string text;        // as written
  };

  // digits [ '.' digits ]; nothing (and no advance) when no digit is here.
  std::optional<Number> ReadNumber() {
    if (!IsDigit(Peek())) return std::nullopt;
    Number n;
    n.start = pos_;
    while (IsDigit(Peek())) ++pos_;
    if (pos_ - n.start > kMaxDigits)
      FailAt(n.start, "number has more than " + std::to_string(kMaxDigits) + " digits");
    if (Peek() == '.' && IsDigit(Peek(1))) {
      n.has_point = true;
      const std::size_t point = ++pos_;
      while (IsDigit(Peek())) ++pos_;
      if (pos_ - point > 3) FailAt(point, "at most three decimals");
    }
    n.text = upper_.substr(n.start, pos_ - n.start);
    std::from_chars(n.text.data(), n.text.data() + n.text.size(), n.value);
    return n;
  }

  std::string ReadWord() {
    const std::size_t start = pos_;
    while (IsAlpha(Peek())) ++pos_;
    return upper_.substr(start, pos_ - start);
  }

 private:
  std::string_view code_;
  std::string upper_;
  std::size_t pos_ = 0;
};

void CheckRange(const Scanner& s, const Scanner::Number& n, double lo, double hi, const char* what,
                const char* unit) {
  if (n.value < lo || n.value > hi)
    s.FailAt(n.start, std::string(what) + " " + n.text + " " + unit + " is outside the plausible range " +
                          text::FormatNumber(lo) + ".." + text::FormatNumber(hi) + " " + unit);
}

int ReadLoadIndex(Scanner& s) {
  const auto n = s.ReadNumber();
  if (!n) s.Fail("a load index (a whole number 0.." + std::to_string(kMaxLoadIndex) + ")");
  if (n->has_point) s.FailAt(n->start, "a load index is a whole number");
  if (n->value > kMaxLoadIndex)
    s.FailAt(n->start, "load index " + n->text + " is outside the ISO 4000-1 / ETRTO table 0.." +
                           std::to_string(kMaxLoadIndex));
  return static_cast<int>(n->value);
}

void ParsePrefix(Scanner& s, TyreDesignation& t) {
  static constexpr std::pair<std::string_view, TyrePrefix> kPrefixes[] = {{"LT", TyrePrefix::kLightTruck},
                                                                          {"ST", TyrePrefix::kSpecialTrailer},
                                                                          {"P", TyrePrefix::kPassenger},
                                                                          {"T", TyrePrefix::kTemporarySpare}};
  for (const auto& [code, prefix] : kPrefixes) {
    if (!s.LookingAt(code) || !IsDigit(s.Peek(code.size()))) continue;
    t.prefix = prefix;
    t.prefix_code = std::string(code);
    s.Advance(code.size());
    return;
  }
  if (!IsDigit(s.Peek()))
    s.Fail("a size such as 215/65 R15, or a prefix P, LT, ST or T written directly before the width");
}

void ParseConstruction(Scanner& s, TyreDesignation& t) {
  const char c = s.Peek();
  if (c == 'Z') {
    if (s.Peek(1) != 'R') s.FailAt(s.pos() + 1, "expected 'R' after 'Z' (the ZR marking)");
    t.zr = true;
    s.Advance();
  }
  if ((c == 'S' || c == 'H' || c == 'V') && s.Peek(1) == 'R')
    s.Fail(
        "R, ZR, B, D or '-': the old speed category in the size (SR, HR, VR) is not supported; write the "
        "service description instead, e.g. 205/60 R15 91V");
  static constexpr std::pair<char, Construction> kCodes[] = {{'R', Construction::kRadial},
                                                             {'B', Construction::kBiasBelted},
                                                             {'D', Construction::kDiagonal},
                                                             {'-', Construction::kDiagonal}};
  const auto* code =
      std::find_if(std::begin(kCodes), std::end(kCodes), [&](auto& x) { return x.first == s.Peek(); });
  if (code == std::end(kCodes))
    s.Fail("the construction code: R (radial), ZR, B (belted bias), D or '-' (diagonal)");
  t.construction = code->second;
  t.construction_code = std::string(1, code->first == '-' ? 'D' : code->first);
  s.Advance();
  if (t.construction == Construction::kRadial && s.Accept('F')) t.run_flat = true;
}

void ParseSize(Scanner& s, TyreDesignation& t) {
  const auto first = s.ReadNumber();
  if (!first) s.Fail("the section width in mm, such as 215");
  s.SkipSpaces();
  if (s.Accept('/')) {
    if (first->has_point)
      s.FailAt(first->start, "the section width before '/' is a whole number of mm, e.g. 215");
    CheckRange(s, *first, 50, 1000, "section width", "mm");
    t.width_mm = first->value;
    s.SkipSpaces();
    const auto ar = s.ReadNumber();
    if (!ar) s.Fail("the aspect ratio in % after '/', such as 65");
    if (ar->has_point) s.FailAt(ar->start, "the aspect ratio is a whole number of %, e.g. 65");
    CheckRange(s, *ar, 10, 120, "aspect ratio", "%");
    t.aspect_ratio_pct = ar->value;
  } else if (s.Accept('X')) {
    CheckRange(s, *first, 10, 100, "overall diameter", "in");
    t.flotation = true;
    t.overall_diameter_in = first->value;
    s.SkipSpaces();
    const auto w = s.ReadNumber();
    if (!w) s.Fail("the section width in inches after 'x', such as 10.50 in 31x10.50R15");
    CheckRange(s, *w, 2, 50, "section width", "in");
    t.section_width_in = w->value;
  } else {
    s.Fail(
        "'/' and the aspect ratio (215/65) or 'x' and the width of a flotation size (31x10.50); sizes "
        "without an aspect ratio, such as 165 R13 or 6.00-16, are not supported");
  }
  s.SkipSpaces();
  ParseConstruction(s, t);
  s.SkipSpaces();
  const auto rim = s.ReadNumber();
  if (!rim) s.Fail("the rim diameter in inches, such as 15");
  CheckRange(s, *rim, 4, 63, "rim diameter", "in");
  t.rim_diameter_in = rim->value;
  if (t.flotation) {
    const double sidewall_in = (*t.overall_diameter_in - t.rim_diameter_in) / 2.0;
    const double aspect = 100.0 * sidewall_in / *t.section_width_in;
    if (!(aspect >= 10.0 && aspect <= 150.0))
      s.FailAt(rim->start, "rim diameter " + rim->text + " in leaves a sidewall of " +
                               text::FormatNumber(sidewall_in, 3) + " in on an overall diameter of " +
                               text::FormatNumber(*t.overall_diameter_in) + " in (aspect ratio " +
                               text::FormatNumber(aspect, 3) + " %, plausible 10..150 %)");
  }
  s.SkipSpaces();
  const std::size_t class_at = s.pos();
  if (s.Peek() == 'C' && !IsAlpha(s.Peek(1))) {
    t.commercial = true;
    s.Advance();
  } else if (s.LookingAt("LT") && !IsAlpha(s.Peek(2))) {
    t.light_truck_suffix = true;
    s.Advance(2);
  }
  if ((t.commercial || t.light_truck_suffix) && t.prefix != TyrePrefix::kNone)
    s.FailAt(class_at, "the prefix " + t.prefix_code + " and the suffix " + (t.commercial ? "C" : "LT") +
                           " both state the tyre class; give one of them");
}

void ParseServiceDescription(Scanner& s, TyreDesignation& t) {
  s.SkipSpaces();
  const std::size_t open_at = s.pos();
  bool bracket = s.Accept('(');
  if (bracket) s.SkipSpaces();
  if (!IsDigit(s.Peek())) {
    if (bracket) s.Fail("a load index after '(', as in (96Y)");
    return;  // size only
  }
  t.load_indices.push_back(ReadLoadIndex(s));
  if (s.Accept('/')) {
    const std::size_t dual_at = s.pos();
    t.load_indices.push_back(ReadLoadIndex(s));
    const int drop = t.load_indices[0] - t.load_indices[1];  // 2..6 on real tyres (104/102, 156/150)
    if (drop < 1 || drop > 10)
      s.FailAt(dual_at, "the dual-fitment load index " + std::to_string(t.load_indices[1]) +
                            " must be 1 to 10 lower than the single-fitment index " +
                            std::to_string(t.load_indices[0]));
  }
  s.SkipSpaces();
  std::size_t bracket_at = open_at;
  if (!bracket && s.Peek() == '(') {  // "96(Y)": only the symbol in brackets
    bracket_at = s.pos();
    bracket = s.Accept('(');
  }
  const std::size_t symbol_at = s.pos();
  std::string symbol;
  if (IsAlpha(s.Peek())) {
    symbol = s.Peek();
    s.Advance();
    if (symbol == "A" && IsDigit(s.Peek())) {
      symbol += s.Peek();
      s.Advance();
    }
  }
  if (!IsSpeedSymbol(symbol))
    s.FailAt(symbol_at,
             "expected a speed symbol after the load index (A1..A8, B..H, J..N, P..W or Y), as in 95H");
  if (bracket) {
    s.SkipSpaces();
    if (!s.Accept(')')) s.Fail("')' to close the bracket at character " + std::to_string(bracket_at + 1));
  }
  if (!s.AtSeparator()) s.Fail("a space or the end after the service description");

  try {
    const SpeedCategory category = MarkedSpeedCategory(symbol, bracket, t.zr);
    t.max_speed_kmh = category.speed_kmh;
    t.speed_open_ended = category.open_ended;
  } catch (const InputError& e) {
    s.FailAt(symbol_at, e.what());
  }
  t.speed_symbol = symbol;
  t.service_in_brackets = bracket;
}

void ParseSuffixes(Scanner& s, TyreDesignation& t) {
  for (s.SkipSpaces(); !s.AtEnd(); s.SkipSpaces()) {
    const std::size_t at = s.pos();
    if (IsDigit(s.Peek()) || s.Peek() == '(')
      s.Fail(t.suffixes.empty()
                 ? "the end: a designation has one service description"
                 : "the end: the service description (e.g. 92Y) comes before suffixes such as XL");
    std::string word = s.ReadWord();
    if (word.empty()) s.Fail("a suffix (" + text::Join(SuffixWords()) + ") or the end of the designation");
    if (word == "EXTRA") {
      s.SkipSpaces();
      if (s.ReadWord() != "LOAD") s.FailAt(at, "\"EXTRA\" is only accepted as \"EXTRA LOAD\"");
      word = "EXTRA LOAD";
    }
    if (!s.AtSeparator()) s.Fail("a space or the end after the suffix " + word);
    const Suffix* found = nullptr;
    for (const auto& x : kSuffixes)
      if (x.word == word) found = &x;
    if (!found) {
      if (IsSpeedSymbol(word))
        s.FailAt(at, "speed symbol " + word + " needs a load index before it, as in 95" + word);
      s.FailAt(at, "unknown suffix \"" + word + "\"" + text::DidYouMean(word, SuffixWords()) +
                       "; accepted: " + text::Join(SuffixWords()));
    }
    for (const auto& previous : t.suffixes)
      if (previous == word) s.FailAt(at, "suffix " + word + " is given twice");
    (found->extra_load ? t.extra_load : t.run_flat) = true;
    t.suffixes.push_back(word);
  }
}

// Geometry of book Sect. 1.4.2: H = W AR/100, D = 25.4 d_rim + 2 H; a flotation size states D itself.
void FillGeometry(TyreDesignation& t) {
  const double rim_mm = t.rim_diameter_in * MmPerInch();
  if (t.flotation) {
    t.width_mm = *t.section_width_in * MmPerInch();
    t.unladen_diameter_mm = *t.overall_diameter_in * MmPerInch();
    t.sidewall_height_mm = (t.unladen_diameter_mm - rim_mm) / 2.0;
    t.aspect_ratio_pct = 100.0 * t.sidewall_height_mm / t.width_mm;
  } else {
    t.sidewall_height_mm = t.width_mm * t.aspect_ratio_pct / 100.0;
    t.unladen_diameter_mm = rim_mm + 2.0 * t.sidewall_height_mm;
  }
  t.circumference_mm = kPi * t.unladen_diameter_mm;
  t.revs_per_km = 1e6 / t.circumference_mm;
  for (int index : t.load_indices) t.load_capacity_kg.push_back(LoadIndexToKg(index));
  if (t.zr && !t.speed_symbol) {  // ZR alone: above 240 km/h, the limit agreed with the tyre maker
    t.max_speed_kmh = MarkedSpeedCategory("", false, true).speed_kmh;
    t.speed_open_ended = true;
  }
}

}  // namespace

TyreDesignation ParseTyreDesignation(std::string_view code) {
  if (code.size() > kMaxCodeLength)
    throw InputError("tyre designation \"" + std::string(code.substr(0, 24)) + "...\" is " +
                     std::to_string(code.size()) + " characters long; a designation has at most " +
                     std::to_string(kMaxCodeLength));
  Scanner s(code);
  s.SkipSpaces();
  if (s.AtEnd()) throw InputError("tyre designation is empty: expected a size such as \"215/65 R15 95H\"");
  TyreDesignation t;
  t.text = std::string(code);
  ParsePrefix(s, t);
  ParseSize(s, t);
  ParseServiceDescription(s, t);
  ParseSuffixes(s, t);
  FillGeometry(t);
  return t;
}

std::string FormatTyreDesignation(const TyreDesignation& t) {
  std::string out = t.prefix_code;
  if (t.flotation) {
    char width[32];
    const auto written = std::to_chars(width, width + sizeof width, *t.section_width_in, std::chars_format::fixed, 2);
    out += text::FormatNumber(*t.overall_diameter_in) + "x" + std::string(width, written.ptr);
  } else {
    out += text::FormatNumber(t.width_mm) + "/" + text::FormatNumber(t.aspect_ratio_pct) + " ";
  }
  bool run_flat_suffix = false;
  for (const auto& word : t.suffixes)
    for (const auto& x : kSuffixes)
      if (x.word == word && !x.extra_load) run_flat_suffix = true;
  out += std::string(t.zr ? "Z" : "") + t.construction_code + (t.run_flat && !run_flat_suffix ? "F" : "");
  out +=
      text::FormatNumber(t.rim_diameter_in) + (t.commercial ? "C" : "") + (t.light_truck_suffix ? "LT" : "");
  if (t.speed_symbol) {
    std::string service = std::to_string(t.load_indices.at(0));
    if (t.load_indices.size() > 1) service += "/" + std::to_string(t.load_indices[1]);
    service += *t.speed_symbol;
    out += t.service_in_brackets ? " (" + service + ")" : " " + service;
  }
  for (const auto& word : t.suffixes) out += " " + word;
  return out;
}

}  // namespace chassis::tyre
