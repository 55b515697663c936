#pragma once
/// \file base64.h
/// RFC 4648 base64, as SVG data URLs carry embedded images.

#include <optional>
#include <string>
#include <string_view>

namespace qc {

/// `bytes` in base64 with padding ('=').
std::string base64_encode(std::string_view bytes);

/// The bytes of base64 text (padding optional; spaces and line breaks skipped); nothing when
/// another character appears or the length cannot be base64.
std::optional<std::string> base64_decode(std::string_view text);

}  // namespace qc
