// robot-sim's true world: an occupancy grid in the map frame of docs/PROTOCOL.md (cell
// (col, row) spans [col, col+1) x [row, row+1) times the cell size; x right, y down). The
// robot is a disc that stops when it would touch a wall; a range scan casts rays on it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sim {

class WorldMap {
public:
    // A MovingAI .map (@ O T W blocked) or pathbot's grid text (# blocked); throws
    // std::runtime_error with a one-line reason.
    static WorldMap load(const std::string& path, double cell_size);
    WorldMap(int width, int height, double cell_size);

    int width() const { return w_; }
    int height() const { return h_; }
    double cell_size() const { return cell_; }
    bool blocked(int col, int row) const;  // off the map counts as blocked
    void set_blocked(int col, int row, bool b);
    // True if a disc of radius r (metres) centred at (x, y) overlaps a blocked cell.
    bool disc_hits(double x, double y, double r) const;
    // Distance (metres) from (x, y) along angle to the first blocked cell, at most max_range.
    double cast(double x, double y, double angle, double max_range) const;
    // The same, and the cosine of the angle between the ray and the face it hit (1 head on,
    // 0 grazing; 1 when nothing was hit).
    double cast(double x, double y, double angle, double max_range, double& incidence) const;

private:
    int w_, h_;
    double cell_;
    std::vector<uint8_t> cells_;  // 1 blocked
};

}  // namespace sim
