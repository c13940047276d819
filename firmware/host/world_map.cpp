#include "world_map.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sim {

namespace {

constexpr std::size_t kMaxBytes = 64u << 20;
constexpr long kMaxCells = 25'000'000;

std::vector<std::string> read_lines(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw std::runtime_error(path + ": cannot open");
    std::string text(kMaxBytes + 1, '\0');
    f.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(f.gcount()));
    if (text.size() > kMaxBytes) throw std::runtime_error(path + ": larger than 64 MiB");
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        lines.push_back(line);
    }
    while (!lines.empty() && lines.back().empty()) lines.pop_back();
    return lines;
}

}  // namespace

WorldMap::WorldMap(int width, int height, double cell_size)
    : w_(width), h_(height), cell_(cell_size), cells_(static_cast<std::size_t>(width) * height, 0) {}

WorldMap WorldMap::load(const std::string& path, double cell_size) {
    if (!(cell_size > 0 && cell_size < 1000)) throw std::runtime_error("--cell-size must be in (0, 1000) m");
    std::vector<std::string> lines = read_lines(path);
    std::size_t first = 0;
    if (!lines.empty() && lines[0].rfind("type", 0) == 0) {  // MovingAI header
        while (first < lines.size() && lines[first] != "map") ++first;
        if (first == lines.size()) throw std::runtime_error(path + ": MovingAI header without a 'map' line");
        ++first;
    }
    if (first >= lines.size()) throw std::runtime_error(path + ": no grid rows");
    const std::size_t width = lines[first].size();
    const std::size_t height = lines.size() - first;
    if (width == 0 || static_cast<long>(width * height) > kMaxCells)
        throw std::runtime_error(path + ": bad grid size");
    WorldMap m(static_cast<int>(width), static_cast<int>(height), cell_size);
    for (std::size_t r = 0; r < height; ++r) {
        const std::string& row = lines[first + r];
        if (row.size() != width)
            throw std::runtime_error(path + ":" + std::to_string(first + r + 1) + ": rows differ in length");
        for (std::size_t c = 0; c < width; ++c) {
            const char ch = row[c];
            const bool wall = ch == '@' || ch == 'O' || ch == 'T' || ch == 'W' || ch == '#';
            if (!wall && ch != '.' && ch != 'G' && ch != 'S')
                throw std::runtime_error(path + ":" + std::to_string(first + r + 1) + ": unknown cell character");
            m.cells_[r * width + c] = wall ? 1 : 0;
        }
    }
    return m;
}

bool WorldMap::blocked(int col, int row) const {
    if (col < 0 || row < 0 || col >= w_ || row >= h_) return true;
    return cells_[static_cast<std::size_t>(row) * w_ + col] != 0;
}

void WorldMap::set_blocked(int col, int row, bool b) {
    if (col < 0 || row < 0 || col >= w_ || row >= h_) return;
    cells_[static_cast<std::size_t>(row) * w_ + col] = b ? 1 : 0;
}

bool WorldMap::disc_hits(double x, double y, double r) const {
    const double cx = x / cell_, cy = y / cell_, rc = r / cell_;
    const int c0 = static_cast<int>(std::floor(cx - rc)), c1 = static_cast<int>(std::floor(cx + rc));
    const int r0 = static_cast<int>(std::floor(cy - rc)), r1 = static_cast<int>(std::floor(cy + rc));
    for (int row = r0; row <= r1; ++row)
        for (int col = c0; col <= c1; ++col) {
            if (!blocked(col, row)) continue;
            const double nx = std::clamp(cx, static_cast<double>(col), col + 1.0);
            const double ny = std::clamp(cy, static_cast<double>(row), row + 1.0);
            if ((nx - cx) * (nx - cx) + (ny - cy) * (ny - cy) < rc * rc) return true;
        }
    return false;
}

// Amanatides & Woo's traversal, in cell units.
double WorldMap::cast(double x, double y, double angle, double max_range) const {
    const double px = x / cell_, py = y / cell_, reach = max_range / cell_;
    const double dx = std::cos(angle), dy = std::sin(angle);
    int col = static_cast<int>(std::floor(px)), row = static_cast<int>(std::floor(py));
    if (blocked(col, row)) return 0.0;
    const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
    const double tdx = std::fabs(dx) > 1e-12 ? std::fabs(1.0 / dx) : INFINITY;
    const double tdy = std::fabs(dy) > 1e-12 ? std::fabs(1.0 / dy) : INFINITY;
    double tx = std::isinf(tdx) ? INFINITY : (dx > 0 ? col + 1 - px : px - col) * tdx;
    double ty = std::isinf(tdy) ? INFINITY : (dy > 0 ? row + 1 - py : py - row) * tdy;
    while (true) {
        const double t = std::min(tx, ty);
        if (t > reach) return max_range;
        if (tx < ty) {
            col += sx;
            tx += tdx;
        } else {
            row += sy;
            ty += tdy;
        }
        if (blocked(col, row)) return t * cell_;
    }
}

}  // namespace sim
