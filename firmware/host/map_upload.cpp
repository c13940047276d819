#include "map_upload.hpp"

#include <cmath>

namespace sim {

namespace {

bool whole(double v, double lo, double hi) { return v >= lo && v <= hi && v == std::floor(v); }

int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

}  // namespace

std::string MapUpload::begin(double width, double height, double cell_size, double radius) {
    map_.reset();
    if (!whole(width, 1, kMaxSide) || !whole(height, 1, kMaxSide) ||
        width * height > static_cast<double>(kMaxCells))
        return "out of range: simMapBegin takes W and H 1..4096 with W*H <= 4194304";
    if (!(cell_size > 0 && cell_size < 1000)) return "out of range: simMapBegin takes CELL in (0, 1000) m";
    if (!(radius >= 0 && radius < 100)) return "out of range: simMapBegin takes RADIUS in [0, 100) m";
    map_ = std::make_unique<WorldMap>(static_cast<int>(width), static_cast<int>(height), cell_size);
    filled_.assign(static_cast<std::size_t>(height), 0);
    radius_ = radius;
    return {};
}

std::string MapUpload::row(double y, double x, std::string_view hex) {
    if (!map_) return "no map upload: send simMapBegin first";
    if (!whole(y, 0, map_->height() - 1)) return "out of range: simMapRow Y is not a row of the map";
    const auto r = static_cast<std::size_t>(y);
    if (x != filled_[r]) return "out of range: simMapRow X must be " + std::to_string(filled_[r]);
    const int left = map_->width() - filled_[r];
    if (hex.empty() || static_cast<int>(hex.size()) > (left + 3) / 4)
        return "out of range: simMapRow takes 1.." + std::to_string((left + 3) / 4) + " hex digits here";
    int col = filled_[r];
    for (char c : hex) {
        const int v = hex_value(c);
        if (v < 0) return "bad hex digit in simMapRow";
        for (int bit = 3; bit >= 0 && col < map_->width(); --bit, ++col)
            map_->set_blocked(col, static_cast<int>(r), (v >> bit) & 1);
    }
    filled_[r] = col;
    return {};
}

std::unique_ptr<WorldMap> MapUpload::finish(std::string& error) {
    if (!map_) {
        error = "no map upload: send simMapBegin first";
        return nullptr;
    }
    for (std::size_t r = 0; r < filled_.size(); ++r) {
        if (filled_[r] != map_->width()) {
            error = "incomplete map: row " + std::to_string(r) + " has " + std::to_string(filled_[r]) +
                    " of " + std::to_string(map_->width()) + " cells";
            return nullptr;
        }
    }
    filled_.clear();
    return std::move(map_);
}

}  // namespace sim
