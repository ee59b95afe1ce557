#pragma once
// UTF-8 validity for text read from files that must be UTF-8 (YAML) and goes on into JSON.

#include <cstddef>
#include <string_view>

namespace omniumi::core {

// The offset of the first byte that does not start a well-formed UTF-8 sequence (RFC 3629),
// or text.size() if the whole text is UTF-8.
std::size_t FirstNonUtf8(std::string_view text);

}  // namespace omniumi::core
