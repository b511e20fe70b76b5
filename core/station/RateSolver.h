#pragma once
// The multi-position rate estimators of conventions §3: the paper's closed form (eq. 4 as printed),
// the corrected closed form, and weighted least squares at the measured angles and times.

#include <Eigen/Core>
#include <span>
#include <string_view>

#include "core/base/Result.h"
#include "core/station/PositionMean.h"

namespace apsida::core {

enum class RateEstimator { Paper, Corrected, LeastSquares };

std::string_view toString(RateEstimator estimator);
Result<RateEstimator> rateEstimatorFromString(std::string_view name);

struct RateSolution {
    double omega1 = 0.0;     ///< ω1 = ω_x(ψ1) [rad/s]
    double omega2 = 0.0;     ///< ω2 = ω_y(ψ1) = ω_x(ψ1 + 90°) [rad/s]
    double bias = 0.0;       ///< g-independent drift b at t_1 [rad/s]
    double biasTrend = 0.0;  ///< its trend ḃ [rad/s²]
    /// Covariance of (ω1, ω2) [(rad/s)²] propagated from the variances of the position means.
    Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
    /// Covariance of (ω1, ω2, b, ḃ) [(rad/s)², rad²/s³, rad²/s⁴]; its top-left block is the above.
    Eigen::Matrix4d parameterCovariance = Eigen::Matrix4d::Zero();
    double referenceTime = 0.0;  ///< t_1, where b is given [s]

    /// The g-independent drift b + ḃ (t − t_1) at time t [rad/s] and its variance.
    [[nodiscard]] double driftAt(double time) const {
        return bias + biasTrend * (time - referenceTime);
    }
    [[nodiscard]] double driftVarianceAt(double time) const;
    Eigen::VectorXd residuals;  ///< observed minus modelled rate per position [rad/s]
    int degreesOfFreedom = 0;   ///< K − 4
    /// The closed forms: the largest distance of a position's measured angle from its nominal
    /// 0°, 90°, 180°, 270°, 0° [rad] (the closed form uses the nominal ones; the error that costs
    /// is in the covariance). 0 for least squares, which takes the measured angles.
    double maxAngleOffNominal = 0.0;
};

/// Solves the rate model for (ω1, ω2, b, ḃ).
/// Paper and Corrected need five positions at 0°, 90°, 180°, 270° and back to 0° (±10°, the last
/// taken modulo 360°); they use the nominal angles, and the error the measured angles' distance
/// from them causes (computed from the solution itself) is added to the covariance. LeastSquares
/// takes any K ≥ 4 positions whose angles and times make the model solvable, at their measured
/// angles.
/// `correlated` (K × K, or empty) is added to the observations' own variances: the covariance of
/// the position means that the data of one dwell cannot show (the bias instability,
/// gaussMarkovMeanCovariance). Least squares is then generalised (weighted by the inverse of the
/// whole covariance), the closed forms' covariance W Σ Wᵀ.
Result<RateSolution> solveRates(std::span<const RateObservation> observations,
                                RateEstimator estimator,
                                const Eigen::MatrixXd& correlated = Eigen::MatrixXd());

}  // namespace apsida::core
