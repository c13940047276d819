// Wi-Fi as the thesis did it: up to three networks tried in turn, a restart when none
// connects; then reconnects to the one that worked, and tells the caller of every drop.
#include <cstring>

#include "esp_event.h"
#include "esp_log.h"
#include "esp_netif.h"
#include "esp_system.h"
#include "esp_wifi.h"
#include "freertos/FreeRTOS.h"
#include "freertos/event_groups.h"
#include "freertos/task.h"
#include "robot_hal_esp/hal_esp.hpp"

namespace robot_esp {

namespace {
constexpr const char* TAG = "wifi";
constexpr EventBits_t kGotIp = BIT0;
EventGroupHandle_t g_events = nullptr;
std::function<void(bool)> g_on_link;
bool g_connected = false;

void on_event(void*, esp_event_base_t base, int32_t id, void* data) {
    if (base == WIFI_EVENT && id == WIFI_EVENT_STA_DISCONNECTED) {
        if (g_connected) {
            ESP_LOGW(TAG, "link down: motors stop, reconnecting");
            if (g_on_link) g_on_link(false);
        }
        g_connected = false;
        esp_wifi_connect();
    } else if (base == IP_EVENT && id == IP_EVENT_STA_GOT_IP) {
        const auto* ev = static_cast<ip_event_got_ip_t*>(data);
        ESP_LOGI(TAG, "connected; robot address " IPSTR ", command port in the log below",
                 IP2STR(&ev->ip_info.ip));
        g_connected = true;
        xEventGroupSetBits(g_events, kGotIp);
        if (g_on_link) g_on_link(true);
    }
}

bool try_network(const WifiNetwork& n, uint32_t timeout_ms) {
    wifi_config_t cfg;
    std::memset(&cfg, 0, sizeof cfg);
    std::strncpy(reinterpret_cast<char*>(cfg.sta.ssid), n.ssid, sizeof cfg.sta.ssid - 1);
    std::strncpy(reinterpret_cast<char*>(cfg.sta.password), n.password, sizeof cfg.sta.password - 1);
    // As the thesis set it: only a WPA2 (or better) network is joined, unless menuconfig
    // allows an open one; a downgraded access point cannot take the robot.
#ifdef CONFIG_ROBOT_WIFI_ALLOW_OPEN
    cfg.sta.threshold.authmode = WIFI_AUTH_OPEN;
#else
    cfg.sta.threshold.authmode = WIFI_AUTH_WPA2_PSK;
#endif
    ESP_LOGI(TAG, "trying \"%s\"", n.ssid);
    esp_wifi_disconnect();
    ESP_ERROR_CHECK(esp_wifi_set_config(WIFI_IF_STA, &cfg));
    xEventGroupClearBits(g_events, kGotIp);
    esp_wifi_connect();
    const EventBits_t bits = xEventGroupWaitBits(g_events, kGotIp, pdFALSE, pdFALSE, pdMS_TO_TICKS(timeout_ms));
    return (bits & kGotIp) != 0;
}
}  // namespace

void wifi_connect(const WifiNetwork* networks, int count, uint32_t timeout_ms,
                  std::function<void(bool)> on_link) {
    g_events = xEventGroupCreate();
    ESP_ERROR_CHECK(esp_netif_init());
    ESP_ERROR_CHECK(esp_event_loop_create_default());
    esp_netif_create_default_wifi_sta();
    wifi_init_config_t init = WIFI_INIT_CONFIG_DEFAULT();
    ESP_ERROR_CHECK(esp_wifi_init(&init));
    ESP_ERROR_CHECK(esp_event_handler_register(WIFI_EVENT, WIFI_EVENT_STA_DISCONNECTED, &on_event, nullptr));
    ESP_ERROR_CHECK(esp_event_handler_register(IP_EVENT, IP_EVENT_STA_GOT_IP, &on_event, nullptr));
    ESP_ERROR_CHECK(esp_wifi_set_mode(WIFI_MODE_STA));
    ESP_ERROR_CHECK(esp_wifi_set_ps(WIFI_PS_NONE));  // low latency for the command link
    ESP_ERROR_CHECK(esp_wifi_start());
    for (int i = 0; i < count; ++i) {
        if (networks[i].ssid[0] == '\0') continue;
        if (try_network(networks[i], timeout_ms)) {
            g_on_link = std::move(on_link);
            return;
        }
    }
    ESP_LOGE(TAG, "no configured network connected: restarting in 5 s");
    vTaskDelay(pdMS_TO_TICKS(5000));
    esp_restart();
}

}  // namespace robot_esp
