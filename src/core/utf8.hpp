#pragma once
// UTF-8 validity, for text that ends up in JSON or YAML outputs (paths) and for YAML input, which
// must be Unicode.

#include <cstddef>
#include <string>
#include <string_view>

namespace hstdyn::text {

/// Offset of the first byte that does not belong to a well-formed UTF-8 sequence (overlong forms,
/// surrogates and code points above U+10FFFF included), or npos when `s` is valid.
std::size_t first_invalid_utf8(std::string_view s);

/// `s` with every byte outside printable ASCII written as \xHH, for messages.
std::string escape_bytes(std::string_view s);

}  // namespace hstdyn::text
