// robot-sim's simMap commands: a client (the simulator, `pathbot send`) gives robot-sim the
// map it plans on, row by row, so that the robot hits the walls the user sees. Rows come as
// hex digits, four cells a digit (bit 3 the leftmost cell, 1 a wall), in chunks that start
// where the row's last chunk ended; the map is only used once every row is complete.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "world_map.hpp"

namespace sim {

class MapUpload {
public:
    static constexpr int kMaxSide = 4096;
    static constexpr std::size_t kMaxCells = 4u << 20;  // 4 Mi cells: 4 MiB

    // Each returns an empty string on success, else the error reply's text.
    std::string begin(double width, double height, double cell_size, double radius);
    std::string row(double y, double x, std::string_view hex);
    // The finished map and the radius it was sent with; nullptr and the reason if not whole.
    std::unique_ptr<WorldMap> finish(std::string& error);
    double radius() const { return radius_; }
    // The upload's owner: the client whose simMapBegin started it, until its simMapEnd or
    // its disconnect; meanwhile another client's simMap commands are refused (error busy).
    bool may(int client) const { return owner_ < 0 || owner_ == client; }
    void own(int client) { owner_ = client; }
    void release(int client) {
        if (owner_ == client) owner_ = -1;
    }

private:
    int owner_ = -1;
    std::unique_ptr<WorldMap> map_;
    std::vector<int> filled_;  // cells received per row
    double radius_ = 0.0;
};

}  // namespace sim
