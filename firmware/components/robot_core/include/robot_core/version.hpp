// What the robot says it is: getVersion, and the mDNS TXT records fw and proto.
#pragma once

namespace robot {

constexpr const char* kFirmwareVersion = "0.4.0";
// Bumped when a command or reply changes meaning (docs/PROTOCOL.md).
constexpr const char* kProtocolVersion = "4";

}  // namespace robot
