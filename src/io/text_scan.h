#pragma once
/// \file text_scan.h
/// Small, locale-independent helpers for the hand-written text readers (OBJ, OFF, ASCII STL and
/// PLY, and evaluate's reading of a kit's pieces.obj and pages). Not part of the library's
/// interface.

#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>

namespace qc::io_detail {

/// The text without a leading UTF-8 byte-order mark (EF BB BF), which some editors write at the
/// start of text files; every text reader strips it before reading the first line.
inline std::string_view without_bom(std::string_view text) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  return text;
}

inline bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

inline void skip_blanks(std::string_view& s) {
  std::size_t i = 0;
  while (i < s.size() && is_blank(s[i])) ++i;
  s.remove_prefix(i);
}

/// Takes the next blank-separated token off the front of `s`; empty when none is left.
inline std::string_view next_token(std::string_view& s) {
  skip_blanks(s);
  std::size_t i = 0;
  while (i < s.size() && !is_blank(s[i])) ++i;
  std::string_view tok = s.substr(0, i);
  s.remove_prefix(i);
  return tok;
}

/// Parses a whole token as a double (accepts a leading '+', "nan" and "inf" parse and are
/// rejected later as non-finite). Returns false when the token is not a number.
inline bool parse_double(std::string_view tok, double& out) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  if (tok.empty()) return false;
  auto r = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  return r.ec == std::errc() && r.ptr == tok.data() + tok.size();
}

/// Parses the leading integer of a token (stops at the first non-digit, e.g. at '/' in OBJ).
inline bool parse_leading_int(std::string_view tok, long long& out, std::size_t* used = nullptr) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  auto r = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  if (used) *used = static_cast<std::size_t>(r.ptr - tok.data());
  return r.ec == std::errc() && r.ptr != tok.data();
}

inline bool parse_int(std::string_view tok, long long& out) {
  std::size_t used = 0;
  return parse_leading_int(tok, out, &used) && used == tok.size() - (tok.front() == '+' ? 1 : 0);
}

/// Iterates over the lines of a text buffer, counting them (1-based) for error messages.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  /// Sets `line` to the next line without its end-of-line characters; false at the end.
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    line = text_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end + 1;
    ++line_no_;
    return true;
  }
  int line_number() const { return line_no_; }
  /// Byte offset just after the last line returned.
  std::size_t offset() const { return pos_ > text_.size() ? text_.size() : pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_no_ = 0;
};

/// A token stream over text that may span lines, with '#' comments (OFF, ASCII PLY bodies).
class TokenReader {
 public:
  explicit TokenReader(std::string_view text, int first_line = 1)
      : text_(text), line_no_(first_line) {}
  /// Next token, or empty at the end of the text.
  std::string_view next() {
    for (;;) {
      while (pos_ < text_.size() && (is_blank(text_[pos_]) || text_[pos_] == '\n')) {
        if (text_[pos_] == '\n') ++line_no_;
        ++pos_;
      }
      if (pos_ < text_.size() && text_[pos_] == '#' && comments_) {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
        continue;
      }
      break;
    }
    std::size_t start = pos_;
    while (pos_ < text_.size() && !is_blank(text_[pos_]) && text_[pos_] != '\n') ++pos_;
    return text_.substr(start, pos_ - start);
  }
  int line_number() const { return line_no_; }
  void set_comments(bool on) { comments_ = on; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_no_;
  bool comments_ = true;
};

}  // namespace qc::io_detail
