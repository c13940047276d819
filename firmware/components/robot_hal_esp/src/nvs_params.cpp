#include "robot_hal_esp/nvs_params.hpp"

#include "nvs.h"

namespace robot_esp {

namespace {

constexpr const char* kNamespace = "pathbot";
constexpr const char* kKey = "params";

// An open handle for the call's duration.
struct Handle {
    nvs_handle_t h = 0;
    bool ok = false;
    explicit Handle(nvs_open_mode_t mode) { ok = nvs_open(kNamespace, mode, &h) == ESP_OK; }
    ~Handle() {
        if (ok) nvs_close(h);
    }
};

}  // namespace

std::optional<std::string> NvsParamStorage::read() {
    Handle nvs(NVS_READONLY);
    size_t size = 0;
    if (!nvs.ok || nvs_get_blob(nvs.h, kKey, nullptr, &size) != ESP_OK) return std::nullopt;
    if (size > robot::kMaxParamBlob) return std::string(robot::kMaxParamBlob + 1, 'x');  // refused
    std::string blob(size, '\0');
    if (nvs_get_blob(nvs.h, kKey, blob.data(), &size) != ESP_OK) return std::nullopt;
    blob.resize(size);
    return blob;
}

bool NvsParamStorage::write(const std::string& blob) {
    Handle nvs(NVS_READWRITE);
    return nvs.ok && nvs_set_blob(nvs.h, kKey, blob.data(), blob.size()) == ESP_OK &&
           nvs_commit(nvs.h) == ESP_OK;
}

bool NvsParamStorage::erase() {
    Handle nvs(NVS_READWRITE);
    if (!nvs.ok) return false;
    const esp_err_t err = nvs_erase_key(nvs.h, kKey);
    return (err == ESP_OK || err == ESP_ERR_NVS_NOT_FOUND) && nvs_commit(nvs.h) == ESP_OK;
}

}  // namespace robot_esp
