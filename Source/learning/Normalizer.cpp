#include "learning/Normalizer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace arco {

Normalizer::Normalizer(Eigen::RowVectorXd mean, Eigen::RowVectorXd stdDev) : mean_(std::move(mean)), std_(std::move(stdDev))
{
    if (mean_.size() != std_.size())
        throw std::invalid_argument("normalizer: mean and std differ in length");
    for (Eigen::Index c = 0; c < std_.size(); ++c)
        if (!(std_[c] > 0.0) || !std::isfinite(std_[c]) || !std::isfinite(mean_[c]))
            throw std::invalid_argument("normalizer: std must be positive and finite, mean finite");
}

Normalizer Normalizer::fit(const std::vector<const Eigen::MatrixXd*>& blocks, double stdFloor)
{
    if (blocks.empty())
        throw std::invalid_argument("normalizer: nothing to fit");
    const Eigen::Index columns = blocks.front()->cols();
    Eigen::Index rows = 0;
    for (const Eigen::MatrixXd* b : blocks) {
        if (b->cols() != columns)
            throw std::invalid_argument("normalizer: blocks differ in column count");
        rows += b->rows();
    }
    if (rows == 0)
        throw std::invalid_argument("normalizer: no rows to fit");

    // Plain loops: Eigen's vectorised column sums trip a false -Wmaybe-uninitialized in GCC 12.
    Eigen::RowVectorXd mean = Eigen::RowVectorXd::Zero(columns);
    for (const Eigen::MatrixXd* b : blocks)
        for (Eigen::Index c = 0; c < columns; ++c)
            for (Eigen::Index r = 0; r < b->rows(); ++r)
                mean[c] += (*b)(r, c);
    mean /= static_cast<double>(rows);
    Eigen::RowVectorXd variance = Eigen::RowVectorXd::Zero(columns);
    for (const Eigen::MatrixXd* b : blocks)
        for (Eigen::Index c = 0; c < columns; ++c)
            for (Eigen::Index r = 0; r < b->rows(); ++r) {
                const double d = (*b)(r, c) - mean[c];
                variance[c] += d * d;
            }
    variance /= static_cast<double>(rows);

    Eigen::RowVectorXd stdDev(columns);
    for (Eigen::Index c = 0; c < columns; ++c)
        stdDev[c] = std::max(std::sqrt(variance[c]), stdFloor);
    return Normalizer(std::move(mean), std::move(stdDev));
}

Normalizer Normalizer::fit(const Eigen::MatrixXd& rows, double stdFloor) { return fit(std::vector{&rows}, stdFloor); }

Eigen::MatrixXd Normalizer::apply(const Eigen::MatrixXd& x) const
{
    if (x.cols() != mean_.size())
        throw std::invalid_argument("normalizer: column count mismatch");
    return ((x.rowwise() - mean_).array().rowwise() / std_.array()).matrix();
}

Eigen::MatrixXd Normalizer::invert(const Eigen::MatrixXd& z) const
{
    if (z.cols() != mean_.size())
        throw std::invalid_argument("normalizer: column count mismatch");
    return ((z.array().rowwise() * std_.array()).matrix().rowwise() + mean_);
}

void Normalizer::apply(const double* in, double* out) const
{
    for (Eigen::Index c = 0; c < mean_.size(); ++c)
        out[c] = (in[c] - mean_[c]) / std_[c];
}

void Normalizer::invert(const double* in, double* out) const
{
    for (Eigen::Index c = 0; c < mean_.size(); ++c)
        out[c] = in[c] * std_[c] + mean_[c];
}

} // namespace arco
