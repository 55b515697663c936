#pragma once
/// \file number_text.h
/// Numbers appended to text as printf would write them in the "C" locale, through
/// std::to_chars: the same characters as "%.*g", "%.*f" and "%zu", without printf's format
/// parsing and multi-precision digits (the writers of large OBJ files spend most of their
/// time there).

#include <cstddef>
#include <string>

namespace qc {

/// Appends x as std::printf("%.*g", precision, x) writes it. \pre 1 ≤ precision ≤ 17
void append_general(std::string& out, double x, int precision);

/// Appends x as std::printf("%.*f", precision, x) writes it. \pre 0 ≤ precision ≤ 17
void append_fixed(std::string& out, double x, int precision);

/// Appends n in decimal, as "%zu".
void append_decimal(std::string& out, std::size_t n);

}  // namespace qc
