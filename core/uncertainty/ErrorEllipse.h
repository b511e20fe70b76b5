#pragma once
// Error ellipses of a position covariance (north, east, vertical down): the horizontal (plan)
// ellipse, the vertical one in the plane that holds the hole's direction and the vertical, and the
// perpendicular one in the plane normal to the hole, at a chosen confidence. Used by the views and
// by the passport's accuracy statement.

#include <Eigen/Core>
#include <vector>

namespace apsida::core {

/// Scale of a 1σ ellipse to a confidence: k = 1 (1σ, 39.3 % in 2D) or k = √χ²₂(p).
inline constexpr double kEllipseScale1Sigma = 1.0;
inline constexpr double kEllipseScale95 = 2.4477468306808166;  ///< √(−2 ln 0.05)

/// k = √(−2 ln(1 − p)) for a 2D normal, 0 < p < 1 (NaN outside).
double ellipseScale(double probability);

struct Ellipse {
    double semiMajor = 0.0;  ///< [m], scaled by k
    double semiMinor = 0.0;  ///< [m], scaled by k
    /// Direction of the major axis [rad, 0…π), from the plane's first axis toward its second (in
    /// plan north toward east: the azimuth of the major axis; in a planeCovariance u toward v).
    double orientation = 0.0;
};

/// The ellipse k·√λ of a 2×2 covariance (symmetrised; negative eigenvalues from round-off are
/// taken as 0). A circle has orientation 0.
Ellipse ellipseOf(const Eigen::Matrix2d& covariance, double k = kEllipseScale1Sigma);

/// The 2×2 covariance of a NEV covariance in the plane spanned by the unit vectors u and v (NEV
/// components): [u v]ᵀ C [u v], symmetrised. The planes the views draw: plan (the top-left 2×2
/// block: north, east); the vertical plane through the hole (the horizontal along its azimuth,
/// then down); normal to the hole (highSideNev, then rightSideNev: an orientation from the high
/// side toward the right, as a gravity toolface).
Eigen::Matrix2d planeCovariance(const Eigen::Matrix3d& nev, const Eigen::Vector3d& u,
                                const Eigen::Vector3d& v);

/// The unit vectors, in NEV, of the high side and of the right of it at inclination θ and azimuth
/// A [rad] (the axes of the plane normal to the hole). Near vertical the high side is taken along A
/// (the limit θ → 0).
Eigen::Vector3d highSideNev(double inclination, double azimuth);
Eigen::Vector3d rightSideNev(double azimuth);

/// `count` points of the k-scaled ellipse of a 2×2 covariance in the plane's axes: k·C^½·(cos ψ,
/// sin ψ), ψ = 2πj/count, C^½ the symmetric square root. C^½ is continuous in C, so the outlines of
/// neighbouring points along a hole correspond point by point (a tube can join them); a circle's
/// point j lies at ψ_j from the first axis.
std::vector<Eigen::Vector2d> ellipseOutline(const Eigen::Matrix2d& covariance, double k, int count);

/// ± of a 1D normal at 95 % (the vertical's statement; the ellipses use kEllipseScale95, 2D).
inline constexpr double kNormalScale95 = 1.959963984540054;

/// The accuracy of one survey point as the CLI, the exports and the passport state it.
struct PointAccuracy {
    Ellipse horizontal;  ///< 95 % 2D; orientation = azimuth of the major axis
    /// False for a circle or no error at all (the reference point): there is no major axis, and
    /// its azimuth is written as "not defined", never as 0.
    bool orientationDefined = false;
    /// Half-widths of the perpendicular 95 % 2D ellipse along the high side and across it (to the
    /// right looking down-hole): k·√(uᵀCu) along each axis [m].
    double highSide = 0.0;
    double lateral = 0.0;
    double sigmaVertical = 0.0;  ///< 1σ of TVD [m]
    double vertical95 = 0.0;     ///< kNormalScale95 · sigmaVertical [m]
};

/// Of a 1σ NEV covariance [m²] at inclination θ and azimuth A [rad].
PointAccuracy pointAccuracy(const Eigen::Matrix3d& nev, double inclination, double azimuth);

/// The display enlargement of ellipses on a plot: the largest of 1, 2, 5, 10, 20, 50, … that keeps
/// the largest semi-major axis [m] within `share` of the plot's extent [m]; 1 when it already
/// exceeds it, or without an extent. True-size ellipses of a few metres vanish on a kilometre-long
/// plot; whoever draws them states the factor (the views' legends, the passport's caption).
double ellipseDisplayScale(double largestSemiMajor, double extent, double share);

}  // namespace apsida::core
