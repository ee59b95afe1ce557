#pragma once
// Status values for real-time paths (no allocation, no exceptions) and the UserError exception
// for configuration-time mistakes a user can fix (bad files, flags, fields; exit code 2).

#include <stdexcept>
#include <string>
#include <string_view>

namespace omniumi::core {

enum class StatusCode { kOk = 0, kInvalidArgument, kOutOfRange, kFault, kUnavailable };

// A status as returned by read()/update()/write(). `message` must point to static storage so
// that creating a Status never allocates.
class Status {
 public:
  constexpr Status() = default;
  constexpr Status(StatusCode code, const char* message) : code_(code), message_(message) {}
  static constexpr Status Ok() { return {}; }

  [[nodiscard]] constexpr bool ok() const { return code_ == StatusCode::kOk; }
  [[nodiscard]] constexpr StatusCode code() const { return code_; }
  [[nodiscard]] constexpr const char* message() const { return message_; }

 private:
  StatusCode code_ = StatusCode::kOk;
  const char* message_ = "";
};

const char* StatusCodeName(StatusCode code);

// A mistake in user input: a file, a flag, a configuration field. The message names the
// offending thing and what is wrong in one line; the CLI prints it and exits with code 2.
class UserError : public std::runtime_error {
 public:
  explicit UserError(const std::string& what) : std::runtime_error(what) {}
};

// Text from outside (a policy server's error, a file's field) made safe for a one-line message
// and the JSON records: valid UTF-8 is kept, control characters and bytes that are not UTF-8
// become \xNN, and more than `max_chars` characters are cut with "...".
std::string PrintableText(std::string_view text, std::size_t max_chars = 300);

}  // namespace omniumi::core
