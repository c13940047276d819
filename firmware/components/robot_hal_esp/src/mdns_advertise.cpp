#include "robot_hal_esp/mdns_advertise.hpp"

#include <cstdio>

#include "esp_log.h"
#include "esp_mac.h"
#include "mdns.h"

namespace robot_esp {

bool mdns_advertise(const char* name, uint16_t port, const char* fw_version, const char* proto_version) {
    uint8_t mac[6] = {};
    esp_read_mac(mac, ESP_MAC_WIFI_STA);
    char host[32];
    std::snprintf(host, sizeof host, "pathbot-%02x%02x", mac[4], mac[5]);
    if (mdns_init() != ESP_OK) {
        ESP_LOGE("pathbot", "mDNS: init failed; find the robot by its IP address");
        return false;
    }
    mdns_hostname_set(host);
    mdns_instance_name_set(name);
    mdns_txt_item_t txt[] = {{"name", name}, {"fw", fw_version}, {"proto", proto_version}};
    if (mdns_service_add(name, "_pathbot", "_tcp", port, txt, 3) != ESP_OK) {
        ESP_LOGE("pathbot", "mDNS: service failed");
        return false;
    }
    ESP_LOGI("pathbot", "mDNS: %s.local, _pathbot._tcp port %u", host, port);
    return true;
}

}  // namespace robot_esp
