#include "core/station/RateSolver.h"

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <string>

#include "core/base/Units.h"

namespace apsida::core {

namespace {

// Unknowns of the rate model, by name.
enum Unknown : Eigen::Index { kOmega1 = 0, kOmega2 = 1, kBias = 2, kTrend = 3, kUnknowns = 4 };

constexpr double kNominalTolerance = 10.0 * units::kDegree;

Eigen::Matrix<double, Eigen::Dynamic, kUnknowns> designMatrix(
    std::span<const RateObservation> obs) {
    Eigen::Matrix<double, Eigen::Dynamic, kUnknowns> h(static_cast<Eigen::Index>(obs.size()),
                                                       kUnknowns);
    for (std::size_t k = 0; k < obs.size(); ++k) {
        const auto row = static_cast<Eigen::Index>(k);
        h(row, kOmega1) = std::cos(obs[k].angleIncrement);
        h(row, kOmega2) = std::sin(obs[k].angleIncrement);
        h(row, kBias) = 1.0;
        h(row, kTrend) = obs[k].time - obs.front().time;
    }
    return h;
}

void fillResiduals(std::span<const RateObservation> obs, RateSolution& s) {
    const auto h = designMatrix(obs);
    Eigen::Vector4d x(s.omega1, s.omega2, s.bias, s.biasTrend);
    s.residuals.resize(h.rows());
    for (Eigen::Index k = 0; k < h.rows(); ++k) {
        s.residuals(k) = obs[static_cast<std::size_t>(k)].rate - h.row(k).dot(x);
    }
    s.degreesOfFreedom = static_cast<int>(obs.size()) - static_cast<int>(kUnknowns);
}

/// The observations' whole covariance: their own variances on the diagonal plus `correlated`.
Eigen::MatrixXd observationCovariance(std::span<const RateObservation> obs,
                                      const Eigen::MatrixXd& correlated) {
    const auto k = static_cast<Eigen::Index>(obs.size());
    Eigen::MatrixXd c = Eigen::MatrixXd::Zero(k, k);
    for (Eigen::Index i = 0; i < k; ++i)
        c(i, i) = obs[static_cast<std::size_t>(i)].variance;
    if (correlated.rows() == k && correlated.cols() == k)
        c += correlated;
    return c;
}

Result<RateSolution> closedForm(std::span<const RateObservation> obs, bool paperAsPrinted,
                                const Eigen::MatrixXd& correlated) {
    if (obs.size() != 5) {
        return Error{
            "the closed form needs exactly five positions, got " + std::to_string(obs.size()),
            {MessageKind::ClosedFormPositionCount, {static_cast<double>(obs.size())}}};
    }
    for (std::size_t k = 0; k < 5; ++k) {
        const double nominal = static_cast<double>(k % 4) * units::kPi / 2.0;
        if (std::abs(units::wrapPi(obs[k].angleIncrement - nominal)) > kNominalTolerance) {
            return Error{"the closed form needs positions 90 degrees apart; position " +
                             std::to_string(k + 1) + " is at " +
                             std::to_string(units::radToDeg(obs[k].angleIncrement)) + " degrees",
                         {MessageKind::ClosedFormNot90Apart,
                          {static_cast<double>(k + 1), units::radToDeg(obs[k].angleIncrement)}}};
        }
    }
    // Weights of ω1 and ω2 on (ω0₁, ω90, ω180, ω270, ω0₂).
    // ω1 = ((ω0₁ + ω0₂)/2 − ω180)/2 in both forms. The paper prints the trend term of ω2 as
    // (ω0₂ − ω0₁)/2; its own drift model (a trend step per position) needs /4 (conventions §3).
    const double trendWeight = paperAsPrinted ? 0.5 : 0.25;
    const std::array<double, 5> w1{0.25, 0.0, -0.5, 0.0, 0.25};
    const std::array<double, 5> w2{-trendWeight, 0.5, 0.0, -0.5, trendWeight};
    // b = (ω90 + ω270)/2 − (ω0₂ − ω0₁)/2 and ḃ = (ω0₂ − ω0₁)/span, as weights likewise.
    const double span = obs[4].time - obs[0].time;
    const double inv = span > 0.0 ? 1.0 / span : 0.0;
    const std::array<double, 5> wb{0.5, 0.5, 0.0, 0.5, -0.5};
    const std::array<double, 5> wt{-inv, 0.0, 0.0, 0.0, inv};
    RateSolution s;
    Eigen::Matrix<double, 4, 5> weights;
    for (std::size_t k = 0; k < 5; ++k) {
        const auto c = static_cast<Eigen::Index>(k);
        weights.col(c) << w1[k], w2[k], wb[k], wt[k];
        s.omega1 += w1[k] * obs[k].rate;
        s.omega2 += w2[k] * obs[k].rate;
        s.bias += wb[k] * obs[k].rate;
        s.biasTrend += wt[k] * obs[k].rate;
    }
    const Eigen::MatrixXd cov = observationCovariance(obs, correlated);
    s.parameterCovariance = weights * cov * weights.transpose();
    // The form takes the positions at their nominal angles; the readings follow the measured
    // ones. On the model's own rates that costs W (H_measured − H_nominal) x, a known error
    // (conventions §3) stated in the covariance rather than hidden.
    const Eigen::Vector4d x(s.omega1, s.omega2, s.bias, s.biasTrend);
    Eigen::Matrix<double, 5, 1> mismatch;
    for (std::size_t k = 0; k < 5; ++k) {
        const double nominal = static_cast<double>(k % 4) * units::kPi / 2.0;
        const double measured = obs[k].angleIncrement;
        s.maxAngleOffNominal =
            std::max(s.maxAngleOffNominal, std::abs(units::wrapPi(measured - nominal)));
        mismatch(static_cast<Eigen::Index>(k)) = (std::cos(measured) - std::cos(nominal)) * x(0) +
                                                 (std::sin(measured) - std::sin(nominal)) * x(1);
    }
    const Eigen::Vector4d bias = weights * mismatch;
    s.parameterCovariance += bias * bias.transpose();
    s.covariance = s.parameterCovariance.topLeftCorner<2, 2>();
    s.referenceTime = obs[0].time;
    fillResiduals(obs, s);
    return s;
}

Result<RateSolution> leastSquares(std::span<const RateObservation> obs,
                                  const Eigen::MatrixXd& correlated) {
    if (obs.size() < static_cast<std::size_t>(kUnknowns)) {
        return Error{
            "least squares needs at least four positions, got " + std::to_string(obs.size()),
            {MessageKind::LeastSquaresPositionCount, {static_cast<double>(obs.size())}}};
    }
    const auto h = designMatrix(obs);
    Eigen::VectorXd sqrtWeight(h.rows());
    Eigen::VectorXd y(h.rows());
    for (Eigen::Index k = 0; k < h.rows(); ++k) {
        const auto& o = obs[static_cast<std::size_t>(k)];
        if (!(o.variance > 0.0) || !std::isfinite(o.variance) || !std::isfinite(o.rate)) {
            return Error{
                "position " + std::to_string(k + 1) + " has no usable rate or no positive variance",
                {MessageKind::PositionRateUnusable, {static_cast<double>(k + 1)}}};
        }
        sqrtWeight(k) = 1.0 / std::sqrt(o.variance);
        y(k) = o.rate * sqrtWeight(k);
    }
    Eigen::MatrixXd hw = sqrtWeight.asDiagonal() * h;
    if (correlated.rows() == h.rows() && correlated.cols() == h.rows() && correlated.any()) {
        // Generalised: whitened by the Cholesky factor of the whole covariance.
        const Eigen::LLT<Eigen::MatrixXd> llt(observationCovariance(obs, correlated));
        if (llt.info() != Eigen::Success)
            return Error{"the positions' covariance is not positive definite"};
        Eigen::VectorXd raw(h.rows());
        for (Eigen::Index k = 0; k < h.rows(); ++k)
            raw(k) = obs[static_cast<std::size_t>(k)].rate;
        hw = llt.matrixL().solve(Eigen::MatrixXd(h));
        y = llt.matrixL().solve(raw);
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(hw);
    if (qr.rank() < kUnknowns) {
        return Error{"the positions' angles and times do not determine the rate model",
                     {MessageKind::RateModelUndetermined}};
    }
    const Eigen::Vector4d x = qr.solve(y);
    const Eigen::Matrix4d normal = hw.transpose() * hw;
    const Eigen::Matrix4d cov = normal.ldlt().solve(Eigen::Matrix4d::Identity());
    RateSolution s;
    s.omega1 = x(kOmega1);
    s.omega2 = x(kOmega2);
    s.bias = x(kBias);
    s.biasTrend = x(kTrend);
    s.parameterCovariance = cov;
    s.covariance = cov.topLeftCorner<2, 2>();
    s.referenceTime = obs[0].time;
    fillResiduals(obs, s);
    return s;
}

}  // namespace

double RateSolution::driftVarianceAt(double time) const {
    const Eigen::Vector2d j(1.0, time - referenceTime);
    return j.dot(parameterCovariance.bottomRightCorner<2, 2>() * j);
}

std::string_view toString(RateEstimator estimator) {
    switch (estimator) {
        case RateEstimator::Paper:
            return "paper";
        case RateEstimator::Corrected:
            return "corrected";
        case RateEstimator::LeastSquares:
            return "lsq";
    }
    return "lsq";
}

Result<RateEstimator> rateEstimatorFromString(std::string_view name) {
    if (name == "paper")
        return RateEstimator::Paper;
    if (name == "corrected")
        return RateEstimator::Corrected;
    if (name == "lsq")
        return RateEstimator::LeastSquares;
    return Error{"unknown estimator '" + std::string(name) + "' (paper, corrected or lsq)"};
}

Result<RateSolution> solveRates(std::span<const RateObservation> observations,
                                RateEstimator estimator, const Eigen::MatrixXd& correlated) {
    switch (estimator) {
        case RateEstimator::Paper:
            return closedForm(observations, true, correlated);
        case RateEstimator::Corrected:
            return closedForm(observations, false, correlated);
        case RateEstimator::LeastSquares:
            return leastSquares(observations, correlated);
    }
    return Error{"unknown estimator"};
}

}  // namespace apsida::core
