#include "core/sweep.hpp"

#include <cmath>
#include <utility>

namespace phugoid {

double range_count(double start, double stop, double step) {
    if (stop < start) return 0.0;
    // The decimal inputs and the division are off by a few units in the last place of the quotient
    // (1e-13 for 1000 steps); the tolerance is far above that and far below a step, so a stop that
    // truly falls short of the grid point by more than a billionth of a step is not included.
    const double steps = (stop - start) / step;
    return std::floor(steps + 1e-9 + 1e-13 * steps) + 1.0;
}

Grid::Grid(std::vector<std::size_t> sizes) : sizes_(std::move(sizes)) {
    for (const std::size_t n : sizes_) size_ *= n;
}

void Grid::indices(std::size_t point, std::vector<std::size_t>& indices) const {
    indices.resize(sizes_.size());
    for (std::size_t k = sizes_.size(); k-- > 0;) {
        indices[k] = point % sizes_[k];
        point /= sizes_[k];
    }
}

bool Grid::next(std::vector<std::size_t>& indices) const {
    for (std::size_t k = sizes_.size(); k-- > 0;) {
        if (++indices[k] < sizes_[k]) return true;
        indices[k] = 0;
    }
    return false;
}

}  // namespace phugoid
