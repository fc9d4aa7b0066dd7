#pragma once
// Per-column z-scoring (paper section "Training": "inputs and outputs are z-scored"): fitted on the
// training rows only, then applied to everything the model sees (training, validation, inference)
// and inverted on the model's outputs. Used for the 7 features and the 2 increments.

#include <vector>

#include <Eigen/Core>

namespace arco {

class Normalizer {
public:
    // The floor of the standard deviation: a column that is constant over the training rows (e.g. a
    // regime label that never changes in a small data set) would otherwise divide by zero. In the
    // column's own units; the smallest real spread (the bow-speed increments, ~1e-3 m/s) is far above.
    static constexpr double kStdFloor = 1e-9;

    Normalizer() = default;
    Normalizer(Eigen::RowVectorXd mean, Eigen::RowVectorXd stdDev);

    // Mean and (population) standard deviation of each column over all rows of all blocks, which must
    // share their column count. Two passes, so a large mean does not eat the variance's precision.
    static Normalizer fit(const std::vector<const Eigen::MatrixXd*>& blocks, double stdFloor = kStdFloor);
    static Normalizer fit(const Eigen::MatrixXd& rows, double stdFloor = kStdFloor);

    int columns() const { return static_cast<int>(mean_.size()); }
    const Eigen::RowVectorXd& mean() const { return mean_; }
    const Eigen::RowVectorXd& stdDev() const { return std_; }  // already floored

    // Row-wise (x - mean) / std, and its inverse.
    Eigen::MatrixXd apply(const Eigen::MatrixXd& x) const;
    Eigen::MatrixXd invert(const Eigen::MatrixXd& z) const;
    // One row, allocation-free (for inference on the audio thread): `in` and `out` hold columns()
    // values and may alias.
    void apply(const double* in, double* out) const;
    void invert(const double* in, double* out) const;

private:
    Eigen::RowVectorXd mean_;
    Eigen::RowVectorXd std_;
};

} // namespace arco
