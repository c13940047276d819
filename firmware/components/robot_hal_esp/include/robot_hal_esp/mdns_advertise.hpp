// Network discovery: pathbot-XXXX.local (XXXX from the station MAC) and a _pathbot._tcp
// service with TXT name, fw (firmware version) and proto (protocol version).
#pragma once

#include <cstdint>

namespace robot_esp {

// Call once the station is up; returns false (and logs) if mDNS cannot start.
bool mdns_advertise(const char* name, uint16_t port, const char* fw_version, const char* proto_version);

}  // namespace robot_esp
