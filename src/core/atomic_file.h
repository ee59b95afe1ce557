#pragma once
// Writing a file so that a reader sees the old one or the whole new one, never a part: the bytes
// go to a temporary beside it (same directory, so the rename is atomic on POSIX), which is
// renamed over it at the end; a failure leaves neither the temporary nor a part. Every writer of
// results (CLI outputs, datasets, logs, PCA files, videos) goes through here.

#include <functional>
#include <string>
#include <string_view>

namespace omniumi::core {

// "<path>.tmp.<pid>": the temporary a writer of `path` uses.
std::string TemporaryBeside(const std::string& path);

// Renames tmp over path; on failure removes tmp and returns false with the reason in *why.
bool CommitTemporary(const std::string& tmp, const std::string& path, std::string* why);

// Writes `path` through write(tmp), which must create tmp and throw on a failed write. When it
// returns, tmp is renamed over path; when it throws, tmp is removed and the exception goes on. A
// failed rename throws core::UserError("<what>: cannot write <path>: <reason>").
void WriteAtomically(const std::string& path, const std::string& what,
                     const std::function<void(const std::string& tmp)>& write);

// WriteAtomically of `bytes` as they are; a failed write throws
// core::UserError("<what>: cannot write <path>").
void WriteFileAtomically(const std::string& path, const std::string& what, std::string_view bytes);

}  // namespace omniumi::core
