// Fuzz target: bytes a policy server sends back, through what RemotePolicy does with them
// (decode, error text, action chunk), and the request encoder's inverse: whatever decodes to a
// chunk must encode and decode to the same chunk.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/status.h"
#include "policy/protocol.h"
#include "policy/wire.h"

namespace {

using omniumi::policy::Array;
using omniumi::policy::Message;
using omniumi::policy::MessageWriter;
using omniumi::policy::ProtocolError;

void Check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz_policy_reply: %s\n", what);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const Message reply(data, size);
    if (reply.Has("error")) {
      try {
        const std::string text = omniumi::core::PrintableText(reply.Str("error"));
        Check(text.find('\n') == std::string::npos, "an error text kept a newline");
      } catch (const ProtocolError&) {
      }
    }
    if (reply.Has("obs")) {
      try {
        (void)reply.Arrays("obs");
      } catch (const ProtocolError&) {
      }
    }
    if (!reply.Has("actions")) return 0;
    const Array a = reply.OneArray("actions");
    omniumi::tasks::ActionChunk chunk;
    if (!omniumi::policy::ActionsFromArray(a, &chunk).empty()) return 0;
    Check(!chunk.empty() && chunk.size() <= omniumi::policy::kMaxActionRows, "chunk size");
    MessageWriter w(1);
    w.OneArray("actions", omniumi::policy::ActionsToArray(chunk));
    const Message again(w.data(), w.size());
    omniumi::tasks::ActionChunk back;
    Check(omniumi::policy::ActionsFromArray(again.OneArray("actions"), &back).empty(),
          "an encoded chunk did not decode");
    Check(back.size() == chunk.size(), "round trip changed the row count");
    for (std::size_t i = 0; i < chunk.size(); ++i) {
      const auto x = chunk[i].ToArray(), y = back[i].ToArray();
      Check(std::memcmp(x.data(), y.data(), sizeof(double) * x.size()) == 0,
            "round trip changed an action");
    }
  } catch (const ProtocolError&) {
  }
  return 0;
}
