#include "world_map.hpp"

#include <string_view>

#include "input_file.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <stdexcept>

namespace sim {

namespace {

constexpr std::size_t kMaxBytes = 64u << 20;
constexpr long kMaxCells = 25'000'000;

// The lines of `text` one at a time, as views into it ('\r' dropped): nothing is kept per
// line, so a 64 MiB file of empty lines costs no more than its bytes.
struct Lines {
    const std::string& text;
    std::size_t at = 0;
    std::size_t number = 0;  // of the line last returned, from 1
    bool next(std::string_view& out) {
        if (at >= text.size()) return false;
        std::size_t end = text.find('\n', at);
        if (end == std::string::npos) end = text.size();
        out = std::string_view(text.data() + at, end - at);
        if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
        at = end + 1;
        ++number;
        return true;
    }
    bool rest_blank() const {
        return at >= text.size() || text.find_first_not_of("\r\n", at) == std::string::npos;
    }
};

}  // namespace

WorldMap::WorldMap(int width, int height, double cell_size)
    : w_(width), h_(height), cell_(cell_size), cells_(static_cast<std::size_t>(width) * height, 0) {}

WorldMap WorldMap::load(const std::string& path, double cell_size) {
    if (!(cell_size > 0 && cell_size < 1000)) throw std::runtime_error("--cell-size must be in (0, 1000) m");
    const std::string text = read_input_file(path, kMaxBytes);
    auto where = [&](std::size_t line) { return path + ":" + std::to_string(line) + ": "; };
    Lines lines{text};
    std::string_view row;
    bool have = lines.next(row);
    if (have && row.rfind("type", 0) == 0) {  // MovingAI header
        while (have && row != "map") have = lines.next(row);
        if (!have) throw std::runtime_error(path + ": MovingAI header without a 'map' line");
        have = lines.next(row);
    }
    if (!have || (row.empty() && lines.rest_blank())) throw std::runtime_error(path + ": no grid rows");
    const std::size_t width = row.size();
    if (width == 0 || static_cast<long>(width) > kMaxCells) throw std::runtime_error(path + ": bad grid size");
    std::vector<std::uint8_t> cells;
    std::size_t height = 0;
    for (; have; have = lines.next(row)) {
        if (row.empty() && lines.rest_blank()) break;  // blank lines at the end
        if (row.size() != width) throw std::runtime_error(where(lines.number) + "rows differ in length");
        if (static_cast<long>((height + 1) * width) > kMaxCells) throw std::runtime_error(path + ": bad grid size");
        for (const char ch : row) {
            const bool wall = ch == '@' || ch == 'O' || ch == 'T' || ch == 'W' || ch == '#';
            if (!wall && ch != '.' && ch != 'G' && ch != 'S')
                throw std::runtime_error(where(lines.number) + "unknown cell character");
            cells.push_back(wall ? 1 : 0);
        }
        ++height;
    }
    WorldMap m(static_cast<int>(width), static_cast<int>(height), cell_size);
    m.cells_ = std::move(cells);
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
    double incidence;
    return cast(x, y, angle, max_range, incidence);
}

double WorldMap::cast(double x, double y, double angle, double max_range, double& incidence) const {
    incidence = 1.0;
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
        const bool across_x = tx < ty;  // the ray enters the next cell through a vertical face
        if (across_x) {
            col += sx;
            tx += tdx;
        } else {
            row += sy;
            ty += tdy;
        }
        if (blocked(col, row)) {
            incidence = std::fabs(across_x ? dx : dy);
            return t * cell_;
        }
    }
}

}  // namespace sim
