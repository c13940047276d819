// A plain compiled A*, the reference every planner speed is a ratio to (benchmarks/).
//
// 8-connected, diagonal steps sqrt(2), corners never cut (a diagonal needs both sides
// free, as pathbot's and MovingAI's rule), the octile heuristic, a binary heap
// (std::priority_queue) with lazy deletion, ties broken towards the larger g.
//
//   astar-ref MAP.map < QUERIES      one "sx sy gx gy" a line
//
// prints one line a query, "COST MICROSECONDS" (COST -1 when there is no path), timed
// around the search only: the map is read and its arrays allocated once, untimed, as
// the Python planners' grids are.

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <queue>
#include <string>
#include <vector>

namespace {

struct Map {
    int w = 0, h = 0;
    std::vector<uint8_t> free;  // row-major, 1 = passable
    bool open(int x, int y) const { return x >= 0 && y >= 0 && x < w && y < h && free[y * w + x]; }
};

bool passable(char c) { return c == '.' || c == 'G' || c == 'S'; }

bool read_map(const char* path, Map& m) {
    std::ifstream in(path);
    std::string word;
    while (in >> word && word != "map") {
        if (word == "height") in >> m.h;
        else if (word == "width") in >> m.w;
    }
    if (word != "map" || m.w <= 0 || m.h <= 0 || m.w > 1 << 14 || m.h > 1 << 14) return false;
    m.free.assign(static_cast<size_t>(m.w) * m.h, 0);
    std::string row;
    std::getline(in, row);
    for (int y = 0; y < m.h && std::getline(in, row); ++y)
        for (int x = 0; x < m.w && x < static_cast<int>(row.size()); ++x) m.free[y * m.w + x] = passable(row[x]);
    return true;
}

constexpr double kSqrt2 = 1.4142135623730951;

double octile(int ax, int ay, int bx, int by) {
    const int dx = std::abs(ax - bx), dy = std::abs(ay - by);
    return dx > dy ? dx + (kSqrt2 - 1) * dy : dy + (kSqrt2 - 1) * dx;
}

struct Entry {
    double f, g;
    int cell;
    bool operator<(const Entry& o) const { return f > o.f || (f == o.f && g < o.g); }  // min-heap
};

class Search {
public:
    explicit Search(const Map& m) : m_(m), g_(m.free.size()), seen_(m.free.size(), 0) {}

    double run(int sx, int sy, int gx, int gy) {
        ++stamp_;
        std::priority_queue<Entry> open;
        const int start = sy * m_.w + sx, goal = gy * m_.w + gx;
        if (!m_.open(sx, sy) || !m_.open(gx, gy)) return -1;
        set_g(start, 0.0);
        open.push({octile(sx, sy, gx, gy), 0.0, start});
        static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
        while (!open.empty()) {
            const Entry e = open.top();
            open.pop();
            if (e.g > g(e.cell)) continue;  // a stale entry
            if (e.cell == goal) return e.g;
            const int x = e.cell % m_.w, y = e.cell / m_.w;
            for (int i = 0; i < 8; ++i) {
                const int nx = x + kDx[i], ny = y + kDy[i];
                if (!m_.open(nx, ny)) continue;
                const bool diagonal = i >= 4;
                if (diagonal && !(m_.open(nx, y) && m_.open(x, ny))) continue;  // no corner cut
                const int n = ny * m_.w + nx;
                const double ng = e.g + (diagonal ? kSqrt2 : 1.0);
                if (ng < g(n)) {
                    set_g(n, ng);
                    open.push({ng + octile(nx, ny, gx, gy), ng, n});
                }
            }
        }
        return -1;
    }

private:
    double g(int c) const { return seen_[c] == stamp_ ? g_[c] : INFINITY; }
    void set_g(int c, double v) {
        seen_[c] = stamp_;
        g_[c] = v;
    }

    const Map& m_;
    std::vector<double> g_;
    std::vector<uint32_t> seen_;
    uint32_t stamp_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
    Map m;
    if (argc != 2 || !read_map(argv[1], m)) {
        std::fprintf(stderr, "usage: astar-ref MAP.map < QUERIES (sx sy gx gy a line)\n");
        return 2;
    }
    Search s(m);
    int sx, sy, gx, gy;
    while (std::cin >> sx >> sy >> gx >> gy) {
        const auto t0 = std::chrono::steady_clock::now();
        const double cost = s.run(sx, sy, gx, gy);
        const auto us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
        std::printf("%.9f %.3f\n", cost, us);
    }
    return 0;
}
