// libFuzzer target: the session event payload readers (core/session/event_payloads.h) on
// arbitrary text. parsePlanPayload and parseTipUpdatePayload are documented to return
// nullopt, never to throw, for anything that is not their payload: so nothing is caught
// here, and any exception, crash, or AddressSanitizer / UBSan report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/session/event_payloads.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    (void)needlesteer::parsePlanPayload(text);
    (void)needlesteer::parseTipUpdatePayload(text);
    return 0;
}
